#include "orchestrator/trends/trends_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>


namespace twinmix::orchestrator::trends {

using nlohmann::json;


std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string fmt(const std::optional<double>& v) { return v ? fmt(*v) : std::string("-"); }

json num(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

Outcome with_verdict(Verdict verdict, std::string note) {
  Outcome out;
  out.verdict = verdict;
  out.note = std::move(note);
  return out;
}


std::string describe(const json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

Lookup lookup(const Studies& studies, const std::string& name, const std::string& path,
              const std::vector<json>& values) {
  Lookup out;
  const auto it = studies.find(name);
  if (it == studies.end() || !it->second.found) {
    out.missing = name + " was not run at this tier";
    return out;
  }
  for (const auto& value : values) {
    const RunData* run = find_run(it->second, path, value);
    if (!run) {
      out.missing = name + ": no run with " + path + " = " + describe(value);
      return out;
    }
    if (!run->completed()) {
      out.missing = name + ": " + path + " = " + describe(value) + " is " +
                    to_string(run->status) + (run->error.empty() ? "" : " (" + run->error + ")");
      return out;
    }
    out.runs.push_back(run);
  }
  return out;
}

std::vector<SectionSpan> section_spans(const RunData& run) {
  std::vector<SectionSpan> out;
  double z = 0;
  for (const auto& section : scene_value(run.scene, "geometry.sections")) {
    const double length = section.value("length_mm", 0.0);
    out.push_back({section.value("element", ""), z, z + length});
    z += length;
  }
  return out;
}

std::optional<double> rate(const RunData& run, Volume volume) {
  const Curve* c = curve_of(run, volume);
  return c ? fitted_rate(*c) : std::nullopt;
}

std::optional<double> gain_at(const RunData& run, Volume volume, double t_s) {
  const Curve* c = curve_of(run, volume);
  if (!c) return std::nullopt;
  const auto m0 = initial_m(*c), m = m_at(*c, t_s);
  if (!m0 || !m) return std::nullopt;
  return *m - *m0;
}

std::optional<double> final_gain(const RunData& run, Volume volume) {
  const Curve* c = curve_of(run, volume);
  if (!c) return std::nullopt;
  const auto m0 = initial_m(*c), m1 = final_m(*c);
  if (!m0 || !m1) return std::nullopt;
  return *m1 - *m0;
}

std::optional<double> end_time(const RunData& run) {
  const Curve* c = curve_of(run, Volume::One);
  return c ? final_t_s(*c) : std::nullopt;
}

std::optional<double> time_to(const RunData& run, Volume volume, double level) {
  const auto it = run.figures.find(word(volume));
  if (it == run.figures.end()) return std::nullopt;
  return level >= 0.85 ? it->second.t_m09_s : it->second.t_m08_s;
}


Rates rates_of(const std::vector<const RunData*>& runs) {
  Rates r;
  for (const RunData* run : runs) {
    const Curve *c1 = curve_of(*run, Volume::One), *c2 = curve_of(*run, Volume::Two);
    const std::string name = "run " + run->run_id.substr(0, 12);
    if (!c1 || !c2 || !initial_m(*c1) || !initial_m(*c2)) {
      r.missing = name + " has no <M>(t) curves";
      return r;
    }
    const auto k1 = fitted_rate(*c1), k2 = fitted_rate(*c2);
    if (!k1 || !k2) {
      r.saturated = name + ": <M> passes " + fmt(kRateCeiling) + " before its second sample";
      return r;
    }
    r.one.push_back(*k1);
    r.two.push_back(*k2);
  }
  return r;
}

Outcome Rates::failure() const {
  return missing.empty() ? with_verdict(Verdict::Inconclusive, saturated)
                         : with_verdict(Verdict::NotRun, missing);
}

Verdict ordered(double a, double b, double slack) {
  if (a > b + slack) return Verdict::Holds;
  if (a < b - slack) return Verdict::Fails;
  return Verdict::Inconclusive;
}

Verdict worse(Verdict a, Verdict b) {
  auto rank = [](Verdict v) {
    return v == Verdict::NotRun ? 3 : v == Verdict::Fails ? 2 : v == Verdict::Inconclusive ? 1 : 0;
  };
  return rank(a) >= rank(b) ? a : b;
}

std::optional<std::string> length_mismatch(const RunData& run) {
  if (!run.mixing_length_mm) return "the run does not record its mixing length L";
  if (std::abs(*run.mixing_length_mm / kPaperMixingLength_mm - 1) <= kLengthTolerance) {
    return std::nullopt;
  }
  return "L = " + fmt(*run.mixing_length_mm) + " mm, not the paper's " +
         fmt(kPaperMixingLength_mm) + " mm: a level of <M> depends on L";
}

// Non-decreasing within the slack, and a real increase from the first to the last.
bool increases(const std::vector<double>& v) {
  double largest = 0;
  for (double x : v) largest = std::max(largest, std::abs(x));
  const double slack = kRelativeSlack * largest;
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i] < v[i - 1] - slack) return false;
  }
  return !v.empty() && v.back() > v.front() + slack;
}

std::string series(const std::string& label, const std::vector<json>& keys,
                   const std::vector<double>& values) {
  std::string s = label + ":";
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) {
    s += " " + describe(keys[i]) + "->" + fmt(values[i]);
  }
  return s;
}

json keyed(const std::vector<json>& keys, const std::vector<double>& values) {
  json out = json::object();
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) out[describe(keys[i])] = values[i];
  return out;
}

// "Mixing increases with `path`" on the mean gains of the chosen volumes.
Outcome increases_with(const Studies& studies, const std::string& study, const std::string& path,
                       const std::vector<json>& values, bool volume_one, bool volume_two) {
  const Lookup l = lookup(studies, study, path, values);
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const Rates g = rates_of(l.runs);
  if (!g.ok()) return g.failure();
  bool holds = true;
  Outcome out;
  if (volume_one) {
    out.measured["rate_one_1_s"] = keyed(values, g.one);
    out.summary += series("V1 k", values, g.one);
    holds = holds && increases(g.one);
  }
  if (volume_two) {
    out.measured["rate_two_1_s"] = keyed(values, g.two);
    out.summary += std::string(out.summary.empty() ? "" : "; ") + series("V2 k", values, g.two);
    holds = holds && increases(g.two);
  }
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

double relative_change(const std::vector<double>& v) {
  return v.front() != 0 ? (v.back() - v.front()) / std::abs(v.front()) : 0.0;
}

}  // namespace twinmix::orchestrator::trends
