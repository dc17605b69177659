// twinmix export: a study's runs and results from the store as CSV or JSON on stdout.
#include <iostream>

#include "app/commands.h"
#include "orchestrator/store/store.h"
#include "orchestrator/store/study_export.h"

namespace twinmix::app {

int export_command(const Args& args) {
  namespace orc = twinmix::orchestrator;
  refuse_unknown_options(args, "twinmix export", {{"--db", "--study", "--format"}, {}});
  const std::string db = flag_value(args, "--db", "");
  const std::string study_id = flag_value(args, "--study", "");
  const std::optional<orc::ExportFormat> format =
      orc::parse_export_format(flag_value(args, "--format", "csv"));
  if (db.empty() || study_id.empty() || !format) {
    std::cerr << "usage: twinmix export --db FILE --study ID|NAME --format csv|json\n";
    return 2;
  }
  const orc::StoreReader store(db);
  const auto study = store.find_study(study_id);
  if (!study) {
    std::cerr << "twinmix export: no study " << study_id << " in " << db << "\n";
    return 1;
  }
  std::cout << orc::export_study(store, *study, *format);
  return 0;
}

}  // namespace twinmix::app
