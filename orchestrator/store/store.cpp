// Opening the store, its schema and the writes shared by the rest of the Store (events,
// provenance, the per-study views). The run lifecycle is in store_runs.cpp, reads in
// store_queries.cpp.
#include "orchestrator/store/store.h"

#include "orchestrator/store/clock.h"
#include "orchestrator/store/schema.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

// Identifiers cannot be bound parameters; quote them for the one place they are spliced (views).
std::string quote_identifier(const std::string& name) {
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string quote_literal(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::optional<std::string> text_field(const json& doc, const char* key) {
  if (!doc.contains(key) || doc[key].is_null()) return std::nullopt;
  return doc[key].is_string() ? doc[key].get<std::string>() : doc[key].dump();
}

std::optional<std::string> version_field(const json& doc, const char* key) {
  if (!doc.contains("versions") || !doc["versions"].is_object()) return std::nullopt;
  return text_field(doc["versions"], key);
}

}  // namespace

std::string study_view_name(const std::string& study_id) { return "study_" + study_id; }

StoreReader::StoreReader(std::string path, std::chrono::milliseconds busy_timeout)
    : path_(std::move(path)) {
  db_ = std::make_unique<Database>(path_, Database::Access::ReadOnly);
  sqlite3_busy_timeout(db_->handle(), int(busy_timeout.count()));
  db_->exec("PRAGMA foreign_keys = ON");
  check_schema();
}

StoreReader::StoreReader(std::string path, std::chrono::milliseconds busy_timeout, Writer)
    : path_(std::move(path)) {
  db_ = std::make_unique<Database>(path_, Database::Access::ReadWrite);
  sqlite3_busy_timeout(db_->handle(), int(busy_timeout.count()));
  db_->exec("PRAGMA foreign_keys = ON");
  {
    auto mode = db_->prepare("PRAGMA journal_mode = WAL");
    if (!mode.step() || mode.text(0) != "wal") {
      throw StoreError(path_ + ": cannot switch to WAL mode (a network filesystem?)", SQLITE_ERROR);
    }
  }
  // NORMAL in WAL mode: a killed process loses nothing committed; a power cut may lose the last
  // transactions but never corrupts the database.
  db_->exec("PRAGMA synchronous = NORMAL");
}

StoreReader::~StoreReader() = default;

Store::Store(std::string path, std::chrono::milliseconds busy_timeout)
    : StoreReader(std::move(path), busy_timeout, Writer{}) {
  migrate();
}

void Store::migrate() {
  Transaction tx(*db_);  // another process may be migrating the same file: BEGIN IMMEDIATE
  int version = 0;
  {
    auto s = db_->prepare("PRAGMA user_version");
    if (s.step()) version = int(s.integer(0));
  }
  if (version > latest_schema_version()) {
    throw StoreError(path_ + ": schema version " + std::to_string(version) +
                         " is newer than this twinmix understands (" +
                         std::to_string(latest_schema_version()) + ")",
                     SQLITE_ERROR);
  }
  for (const auto& m : migrations()) {
    if (m.version <= version) continue;
    db_->exec(m.sql);
    db_->exec("PRAGMA user_version = " + std::to_string(m.version));
  }
  tx.commit();
}

void StoreReader::check_schema() const {
  const int version = schema_version();
  if (version != latest_schema_version()) {
    throw StoreError(path_ + ": schema version " + std::to_string(version) + ", expected " +
                         std::to_string(latest_schema_version()) +
                         " (open it read-write once, e.g. with twinmix study, to migrate)",
                     SQLITE_ERROR);
  }
}

int StoreReader::schema_version() const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("PRAGMA user_version");
  return s.step() ? int(s.integer(0)) : 0;
}

std::int64_t StoreReader::data_version() const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("PRAGMA data_version");
  return s.step() ? s.integer(0) : -1;
}

std::string StoreReader::integrity_check() const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("PRAGMA integrity_check");
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "\n") + s.text(0);
  return out;
}

void Store::add_event(const std::string& kind, const std::string& message,
                      const std::optional<std::string>& study_id,
                      const std::optional<std::string>& run_id, std::optional<int> attempt,
                      const json& detail) {
  std::lock_guard lock(mutex_);
  insert_event(kind, message, study_id, run_id, attempt, detail);
}

void Store::insert_event(const std::string& kind, const std::string& message,
                         const std::optional<std::string>& study_id,
                         const std::optional<std::string>& run_id, std::optional<int> attempt,
                         const json& detail) {
  auto s = db_->prepare(
      "INSERT INTO events (at, study_id, run_id, attempt, kind, message, detail_json) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  s.bind(1, iso_now()).bind(2, study_id).bind(3, run_id).bind(4, attempt).bind(5, kind);
  s.bind(6, message);
  if (detail.is_null()) {
    s.bind_null(7);
  } else {
    s.bind(7, detail.dump(-1, ' ', false, json::error_handler_t::replace));
  }
  s.run();
}

void Store::insert_provenance(const std::string& run_id, int attempt, const json& p) {
  auto s = db_->prepare(
      "INSERT OR REPLACE INTO provenance (run_id, attempt, git_commit, git_dirty, build_type, "
      "build_flags, compiler, eigen_version, hdf5_version, sqlite_version, httplib_version, "
      "json_version, host, cpu_model, threads, started_at, finished_at, wall_seconds, command, "
      "backend, job, detail_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?, ?, ?)");
  s.bind(1, run_id).bind(2, attempt).bind(3, text_field(p, "git_commit"));
  if (p.contains("git_dirty") && p["git_dirty"].is_boolean()) {
    s.bind(4, p["git_dirty"].get<bool>());
  } else {
    s.bind_null(4);
  }
  s.bind(5, text_field(p, "build_type")).bind(6, text_field(p, "build_flags"));
  s.bind(7, text_field(p, "compiler")).bind(8, version_field(p, "eigen"));
  s.bind(9, version_field(p, "hdf5")).bind(10, version_field(p, "sqlite"));
  s.bind(11, version_field(p, "cpp_httplib")).bind(12, version_field(p, "nlohmann_json"));
  s.bind(13, text_field(p, "host")).bind(14, text_field(p, "cpu_model"));
  if (p.contains("threads") && p["threads"].is_number()) {
    s.bind(15, p["threads"].get<std::int64_t>());
  } else {
    s.bind_null(15);
  }
  s.bind(16, text_field(p, "started_at")).bind(17, text_field(p, "finished_at"));
  if (p.contains("wall_seconds") && p["wall_seconds"].is_number()) {
    s.bind(18, p["wall_seconds"].get<double>());
  } else {
    s.bind_null(18);
  }
  s.bind(19, text_field(p, "command")).bind(20, text_field(p, "backend"));
  s.bind(21, text_field(p, "job"));
  s.bind(22, p.dump(-1, ' ', false, json::error_handler_t::replace));
  s.run();
}

// Views take no bound parameters. The only text spliced in is the study id (hex digits this
// program computed) and the study's parameter paths (declared scene parameters), both quoted.
void Store::create_study_view(const ExpandedStudy& study) {
  std::string columns;
  for (const auto& name : study.parameter_names) {
    columns += "json_extract(sr.parameters_json, " + quote_literal("$.\"" + name + "\"") + ") AS " +
               quote_identifier(name) + ", ";
  }
  db_->exec("CREATE VIEW IF NOT EXISTS " + quote_identifier(study_view_name(study.study_id)) +
            " AS SELECT sr.point, sr.run_id, " + columns +
            "s.status, s.attempt, s.progress, s.particles_fluid, s.particles_wall, s.steps, "
            "s.wall_seconds, s.final_m_one, s.final_m_two, s.t_m08_one_s, s.t_m09_one_s, "
            "s.t_m08_two_s, s.t_m09_two_s, s.error FROM study_runs sr JOIN run_summary s ON "
            "s.run_id = sr.run_id WHERE sr.study_id = " +
            quote_literal(study.study_id));
}

}  // namespace twinmix::orchestrator
