// The one serialisation run ids are computed from. Object keys sorted bytewise, no whitespace,
// strings escaped to ASCII, and every number in one form whatever its JSON type: an integral
// value below 2^53 as plain digits (3, 3.0 and 3e0 all give "3"; -0 gives "0"), any other value
// as the shortest decimal that reads back to the same double (std::to_chars).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::orchestrator {

std::string canonical_json(const nlohmann::json& value);

// The canonical text of one number (exposed for tests and for CSV export).
std::string canonical_number(double value);

}  // namespace twinmix::orchestrator
