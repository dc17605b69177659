#include "orchestrator/store/study_export.h"

#include <sstream>

#include "orchestrator/store/volume.h"
#include "orchestrator/study/canonical_json.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_value(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csv_field(v.get<std::string>());
  if (v.is_number()) return canonical_number(v.get<double>());
  return csv_field(v.dump());
}

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? json(*v) : json();
}

json mixing_json(const std::map<std::string, MixingFigures>& figures) {
  json out = json::object();
  for (const auto& [volume, f] : figures) {
    out[volume] = {{"final_t_s", optional_json(f.final_t_s)},
                   {"final_m", optional_json(f.final_m)},
                   {"t_m08_s", optional_json(f.t_m08_s)},
                   {"t_m09_s", optional_json(f.t_m09_s)}};
  }
  return out;
}

std::string csv(const StoreReader& store, const StudyRecord& study) {
  std::ostringstream out;
  out << "point,run_id";
  for (const auto& name : study.parameter_names) out << "," << csv_field(name);
  out << ",status,attempt,particles_fluid,particles_wall,steps,time_s,wall_seconds";
  for (Volume volume : kVolumes) {
    const std::string v = word(volume);
    out << ",final_m_" << v << ",t_m08_" << v << "_s,t_m09_" << v << "_s";
  }
  out << ",error\n";
  for (const auto& row : store.study_runs(study.study_id)) {
    const RunRecord& r = row.run;
    out << row.point << "," << r.run_id;
    for (const auto& name : study.parameter_names) {
      out << "," << csv_value(row.parameters.contains(name) ? row.parameters[name] : json());
    }
    out << "," << to_string(r.status) << "," << r.attempt << ","
        << csv_value(optional_json(r.particles_fluid)) << ","
        << csv_value(optional_json(r.particles_wall)) << "," << csv_value(optional_json(r.steps))
        << "," << csv_value(optional_json(r.time_s)) << ","
        << csv_value(optional_json(r.wall_seconds));
    const auto figures = store.mixing_figures(r.run_id);
    for (Volume v : kVolumes) {
      const auto it = figures.find(word(v));
      const MixingFigures f = it == figures.end() ? MixingFigures{} : it->second;
      out << "," << csv_value(optional_json(f.final_m)) << ","
          << csv_value(optional_json(f.t_m08_s)) << "," << csv_value(optional_json(f.t_m09_s));
    }
    out << "," << csv_field(r.error) << "\n";
  }
  return out.str();
}

std::string json_export(const StoreReader& store, const StudyRecord& study) {
  json runs = json::array();
  for (const auto& row : store.study_runs(study.study_id)) {
    const RunRecord& r = row.run;
    json curves = json::object();
    for (const auto& [volume, curve] : store.curves(r.run_id)) {
      if (!curves.contains("t_s")) curves["t_s"] = curve.t_s;
      json m = json::array();
      for (const auto& value : curve.m) m.push_back(optional_json(value));
      curves["volume_" + volume] = m;
    }
    json metrics = json::object();
    for (const auto& [name, value] : store.metrics(r.run_id)) metrics[name] = optional_json(value);
    const auto provenance = store.provenance(r.run_id);
    runs.push_back(
        {{"point", row.point},
         {"run_id", r.run_id},
         {"parameters", row.parameters},
         {"status", to_string(r.status)},
         {"attempt", r.attempt},
         {"particles",
          {{"fluid", optional_json(r.particles_fluid)}, {"wall", optional_json(r.particles_wall)}}},
         {"steps", optional_json(r.steps)},
         {"time_s", optional_json(r.time_s)},
         {"wall_seconds", optional_json(r.wall_seconds)},
         {"error", r.error},
         {"warnings", r.warnings},
         {"mixing", mixing_json(store.mixing_figures(r.run_id))},
         {"metrics", metrics},
         {"curves", curves},
         {"scene", r.scene},
         {"provenance", provenance.empty() ? json() : provenance.back()}});
  }
  const json out = {{"study",
                     {{"study_id", study.study_id},
                      {"name", study.name},
                      {"description", study.description},
                      {"tier", study.tier},
                      {"model_version", study.model_version},
                      {"submitted_at", study.submitted_at},
                      {"parameters", study.parameter_names},
                      {"spec", study.spec}}},
                    {"runs", runs}};
  return out.dump(2) + "\n";
}

}  // namespace

std::optional<ExportFormat> parse_export_format(const std::string& word) {
  if (word == "csv") return ExportFormat::Csv;
  if (word == "json") return ExportFormat::Json;
  return std::nullopt;
}

std::string export_study(const StoreReader& store, const StudyRecord& study, ExportFormat format) {
  return format == ExportFormat::Csv ? csv(store, study) : json_export(store, study);
}

}  // namespace twinmix::orchestrator
