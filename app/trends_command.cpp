// twinmix trends: the paper's published trends checked claim by claim on a store's results
// (orchestrator/trends/trends.h, docs/trends.md).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "orchestrator/store/store.h"
#include "orchestrator/trends/trends.h"

namespace twinmix::app {

namespace {

// "0.44 %, 12" for the runs a verdict rests on; "-" where they recorded nothing.
std::string density_cell(const nlohmann::json& row) {
  std::ostringstream cell;
  cell << std::defaultfloat << std::setprecision(3);
  if (row["max_density_deviation"].is_number()) {
    cell << 100 * row["max_density_deviation"].get<double>() << " %";
  } else {
    cell << "-";
  }
  cell << ", ";
  if (row["max_particles_inside_solid"].is_number()) {
    cell << row["max_particles_inside_solid"].get<double>();
  } else {
    cell << "-";
  }
  return cell.str();
}

void print_table(const nlohmann::json& report, const nlohmann::json& convergence) {
  std::cout << "trends at tier " << report["tier"].get<std::string>() << "\n\n";
  std::cout << "| claim | figure | paper | tolerance | min window s | measured | largest density "
               "deviation, fluid inside solids | verdict |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : report["claims"]) {
    std::string measured = row["summary"].get<std::string>();
    const std::string note = row["note"].get<std::string>();
    if (!note.empty()) measured += (measured.empty() ? "" : " ") + ("(" + note + ")");
    std::cout << "| " << row["claim"].get<std::string>() << " | " << row["figure"].get<std::string>()
              << " | " << row["paper"].get<std::string>() << " | "
              << row["tolerance"].get<std::string>() << " | " << std::defaultfloat
              << std::setprecision(3) << row["min_window_s"].get<double>() << " | " << measured
              << " | " << density_cell(row) << " | " << row["verdict"].get<std::string>() << " |\n";
  }
  const auto& c = report["counts"];
  std::cout << "\n" << c["holds"] << " hold, " << c["fails"] << " fail, " << c["inconclusive"]
            << " inconclusive, " << c["not run"] << " not run\n";
  if (!report["study_wall_seconds"].empty()) {
    std::cout << "\nrun time per study (sum of its runs' wall seconds):";
    for (const auto& [name, seconds] : report["study_wall_seconds"].items()) {
      std::cout << " " << name << " " << std::fixed << std::setprecision(0)
                << seconds.get<double>() << " s;";
    }
    std::cout << "\n";
  }
  if (!convergence["rows"].empty()) {
    std::cout << "\nconvergence (largest difference from the finest dp, "
              << convergence["reference_dp_mm"].dump()
              << " mm, of <M>(t) and of its gain <M>(t) - <M>(0)):\n"
              << "| dp mm | status | particles | wall s | V1 | V2 | V1 gain | V2 gain |\n"
              << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : convergence["rows"]) {
      std::cout << "| " << row["dp_mm"].dump() << " | " << row["status"].get<std::string>();
      std::cout << " | " << row["particles"].dump();
      for (const char* key : {"wall_seconds", "max_abs_diff_one", "max_abs_diff_two",
                              "max_abs_gain_diff_one", "max_abs_gain_diff_two"}) {
        std::cout << " | ";
        if (row[key].is_number()) {
          std::cout << std::defaultfloat << std::setprecision(3) << row[key].get<double>();
        } else {
          std::cout << "-";
        }
      }
      std::cout << " |\n";
    }
  }
}

}  // namespace

int trends_command(const Args& args) {
  namespace orc = twinmix::orchestrator;
  refuse_unknown_options(args, "twinmix trends", {{"--db", "--tier"}, {"--json"}});
  const std::string db = flag_value(args, "--db", "");
  const std::string tier = flag_value(args, "--tier", "smoke");
  if (db.empty()) {
    std::cerr << "usage: twinmix trends --db FILE [--tier T] [--json]\n";
    return 2;
  }
  const orc::StoreReader store(db);
  nlohmann::json report = orc::evaluate_trends(store, tier);
  const nlohmann::json convergence = orc::evaluate_convergence(store, tier);
  if (has_flag(args, "--json")) {
    report["convergence"] = convergence;
    std::cout << report.dump(2) << "\n";
  } else {
    print_table(report, convergence);
  }
  return 0;
}

}  // namespace twinmix::app
