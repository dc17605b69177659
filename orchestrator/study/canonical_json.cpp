#include "orchestrator/study/canonical_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace twinmix::orchestrator {
namespace {

// Below 2^53 every integer is exactly a double, so integral doubles print as integers.
constexpr double kExactIntegerLimit = 9007199254740992.0;

void append(const nlohmann::json& v, std::string& out) {
  using nlohmann::json;
  switch (v.type()) {
    case json::value_t::object: {
      out += '{';
      bool first = true;
      for (const auto& [key, item] : v.items()) {  // nlohmann::json keeps keys sorted (std::map)
        if (!first) out += ',';
        first = false;
        out += json(key).dump(-1, ' ', true, json::error_handler_t::replace);
        out += ':';
        append(item, out);
      }
      out += '}';
      return;
    }
    case json::value_t::array: {
      out += '[';
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) out += ',';
        append(v[i], out);
      }
      out += ']';
      return;
    }
    case json::value_t::number_integer: {
      const auto i = v.get<std::int64_t>();
      if (std::abs(double(i)) < kExactIntegerLimit) {
        out += std::to_string(i);
      } else {
        out += canonical_number(double(i));
      }
      return;
    }
    case json::value_t::number_unsigned: {
      const auto u = v.get<std::uint64_t>();
      out += double(u) < kExactIntegerLimit ? std::to_string(u) : canonical_number(double(u));
      return;
    }
    case json::value_t::number_float:
      out += canonical_number(v.get<double>());
      return;
    default:
      out += v.dump(-1, ' ', true, json::error_handler_t::replace);
      return;
  }
}

}  // namespace

std::string canonical_number(double value) {
  if (!std::isfinite(value)) return "null";  // JSON has no NaN or infinity
  if (value == 0) return "0";
  if (value == std::trunc(value) && std::abs(value) < kExactIntegerLimit) {
    return std::to_string(std::int64_t(value));
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string canonical_json(const nlohmann::json& value) {
  std::string out;
  append(value, out);
  return out;
}

}  // namespace twinmix::orchestrator
