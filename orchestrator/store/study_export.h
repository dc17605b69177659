// A study's runs and results as one file: CSV (one row per point, the study's parameters as
// columns, then state, size, cost and mixing figures) or JSON (the same plus every run's scene,
// curves, metrics and provenance). Numbers are written so that they read back to the same double.
#pragma once

#include <optional>
#include <string>

#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

enum class ExportFormat { Csv, Json };

// "csv" or "json" (the CLI's --format, the API's ?format=), or nullopt.
std::optional<ExportFormat> parse_export_format(const std::string& word);

std::string export_study(const StoreReader& store, const StudyRecord& study, ExportFormat format);

}  // namespace twinmix::orchestrator
