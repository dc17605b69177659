#include "orchestrator/http/http_service.h"

#include <limits>

#include <sys/socket.h>

#include <cctype>
#include <chrono>
#include <stdexcept>

#include "orchestrator/http/http_errors.h"
#include "orchestrator/http/http_json.h"
#include "orchestrator/http/http_security.h"
#include "orchestrator/http/http_static.h"
#include "orchestrator/store/study_export.h"
#include "orchestrator/study/study.h"
#include "solver/run/scene_picture.h"
#include "solver/scene/json_text.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

// cpp-httplib listens with a backlog of 5, which drops connections when many clients connect at
// once; the socket is listened on again with this backlog once bound.
constexpr int kListenBacklog = 512;
// A client address may hold this share of the server threads (1 / 4) unless configured.
constexpr std::size_t kThreadsPerClientShare = 4;
constexpr std::size_t kMaxIdLength = 128;

bool is_hex_id(const std::string& id) {
  return !id.empty() && id.size() <= 64 && id.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// Only application/json: a browser sends text/plain or a form to any site without asking (no
// CORS preflight), so accepting those would let any web page submit studies to a loopback
// service that has no token.
bool is_json_content_type(const std::string& value) {
  std::string type = value.substr(0, value.find(';'));
  const auto first = type.find_first_not_of(" \t"), last = type.find_last_not_of(" \t");
  type = first == std::string::npos ? "" : type.substr(first, last - first + 1);
  for (char& c : type) c = char(std::tolower(static_cast<unsigned char>(c)));
  return type == "application/json";
}

// Parses a request body as JSON with bounded nesting; syntax errors are values.
scene::JsonText parse_body(const std::string& body) {
  if (body.empty()) return {nullptr, "the request body is empty; send a JSON study"};
  return scene::parse_json_text(body);
}

json submit_json(const SubmitOutcome& o) {
  return {{"existed", o.existed}, {"runs", o.runs},         {"queued", o.queued},
          {"requeued", o.requeued}, {"reused", o.reused}, {"active", o.active}};
}

}  // namespace

HttpService::HttpService(Store& store, Scheduler& scheduler, HttpOptions options)
    : store_(store),
      scheduler_(scheduler),
      options_(std::move(options)),
      server_(options_.max_connections_per_client
                  ? options_.max_connections_per_client
                  : std::max<std::size_t>(1, options_.threads / kThreadsPerClientShare)) {
  if (!is_loopback_host(options_.host) && options_.token.empty())
    throw std::invalid_argument("binding to " + options_.host +
                                " (not loopback) requires --token: every mutating request must "
                                "then carry Authorization: Bearer <token>");
  if (options_.threads == 0) throw std::invalid_argument("the server needs at least one thread");
  for (std::size_t i = 0; i < options_.read_connections; ++i)
    readers_.push_back({std::make_unique<StoreReader>(store_.path()),
                        std::make_unique<AnswerCache>()});
  routes();
}

HttpService::~HttpService() { stop(); }

const StoreReader& HttpService::reader() const {
  if (readers_.empty()) return store_;
  return *readers_[next_reader_.fetch_add(1, std::memory_order_relaxed) % readers_.size()].store;
}

namespace {

// ?limit=N&offset=K of a list (studies, a study's runs): N in [1, kMaxPage], K >= 0; without
// limit the whole list. `error` names the parameter and the reason.
struct Page {
  std::size_t offset = 0, limit = 0;  // limit 0: all
  std::string error;
};

Page page_of(const httplib::Request& req) {
  constexpr long kMaxPage = 10000;
  Page p;
  auto read = [&](const char* name, long low, long high, std::size_t& into) {
    if (!req.has_param(name)) return;
    const std::string text = req.get_param_value(name);
    std::size_t used = 0;
    long value = -1;
    try {
      value = std::stol(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || text.empty() || value < low || value > high) {
      p.error = std::string(name) + " must be an integer in [" + std::to_string(low) + ", " +
                std::to_string(high) + "], got \"" + text.substr(0, 32) + "\"";
      return;
    }
    into = std::size_t(value);
  };
  read("limit", 1, kMaxPage, p.limit);
  read("offset", 0, std::numeric_limits<int>::max(), p.offset);
  return p;
}

// The page's slice of `all`, with the total beside it.
json paged(const json& all, const Page& page) {
  json out = json::array();
  const std::size_t end = page.limit ? std::min(all.size(), page.offset + page.limit) : all.size();
  for (std::size_t i = page.offset; i < end; ++i) out.push_back(all[i]);
  return out;
}

}  // namespace

void HttpService::answer_from(const Request& req, Response& res,
                              const std::function<void(const StoreReader&, Response&)>& compute) const {
  if (readers_.empty()) return compute(store_, res);
  const Reader& r =
      readers_[next_reader_.fetch_add(1, std::memory_order_relaxed) % readers_.size()];
  const std::int64_t version = r.store->data_version();  // read before the answer is computed
  // The page asked for is part of the answer's key.
  const std::string key = req.path + "?limit=" + req.get_param_value("limit") +
                          "&offset=" + req.get_param_value("offset");
  if (auto body = r.cache->find(key, version)) {
    res.status = 200;
    return res.set_content(std::move(*body), "application/json");
  }
  compute(*r.store, res);
  if (res.status == 200) r.cache->keep(key, version, res.body);
}

void HttpService::routes() {
  const std::size_t threads = options_.threads;
  server_.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_.set_payload_max_length(options_.max_body_bytes);
  server_.set_keep_alive_max_count(options_.keep_alive_max_requests);
  server_.set_socket_options([this](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    listen_fd_ = sock;
  });

  server_.set_pre_routing_handler([this](const Request& req, Response& res) {
    server_.request_started();  // its connection is no longer idle: never evicted now
    apply_cors(req, res, options_.cors_origin);
    res.set_header("X-Content-Type-Options", "nosniff");
    // A body must declare its length: cpp-httplib 0.11 applies the body limit to Content-Length
    // only, and reads a chunked body whole. Refused before any of it is read (issue 22).
    if (is_mutating(req.method) && req.has_header("Transfer-Encoding")) {
      res.set_header("Connection", "close");
      send_error(res, 411,
                 "request bodies need a Content-Length (chunked transfer encoding is refused); "
                 "the limit is " + std::to_string(options_.max_body_bytes) + " bytes");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (is_mutating(req.method) && !has_bearer_token(req, options_.token)) {
      res.set_header("WWW-Authenticate", "Bearer");
      send_error(res, 401, default_error_message(401));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  const httplib::Server::HandlerWithResponse json_errors = [](const Request&, Response& res) {
    if (res.body.empty()) send_error(res, res.status, default_error_message(res.status));
    return httplib::Server::HandlerResponse::Handled;
  };
  server_.set_error_handler(json_errors);
  server_.set_exception_handler([](const Request&, Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const StoreError& e) {
      what = std::string("database: ") + e.what();
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    send_error(res, 500, what);
  });

  server_.Get("/api/health", [this](const Request&, Response& res) {
    send_json(res, 200, {{"status", "ok"}, {"schema_version", reader().schema_version()}});
  });
  server_.Get("/api/studies", [this](const Request& req, Response& res) {
    answer_from(req, res, [&req](const StoreReader& db, Response& out) {
      const Page page = page_of(req);
      if (!page.error.empty()) return send_error(out, 400, page.error);
      json list = json::array();
      const auto studies = db.studies();  // in the order of submission
      for (auto s = studies.rbegin(); s != studies.rend(); ++s) list.push_back(study_status_json(*s));
      send_json(out, 200, {{"studies", paged(list, page)}, {"total", list.size()},
                           {"offset", page.offset}});
    });
  });
  server_.Post("/api/studies",
               [this](const Request& req, Response& res) { submit_study(req, res); });
  server_.Get(R"(/api/studies/([^/]+))", [this](const Request& req, Response& res) {
    answer_from(req, res, [&](const StoreReader& db, Response& out) { study(db, req, out); });
  });
  server_.Get(R"(/api/studies/([^/]+)/runs)", [this](const Request& req, Response& res) {
    answer_from(req, res, [&](const StoreReader& db, Response& out) { study_runs(db, req, out); });
  });
  server_.Post(R"(/api/studies/([^/]+)/cancel)",
               [this](const Request& req, Response& res) { cancel_study(req, res); });
  server_.Get(R"(/api/studies/([^/]+)/trends)",
              [this](const Request& req, Response& res) { trends(req, res); });
  server_.Get(R"(/api/runs/([^/]+))", [this](const Request& req, Response& res) { run(req, res); });
  server_.Get(R"(/api/runs/([^/]+)/section\.svg)",
              [this](const Request& req, Response& res) { section_picture(req, res); });
  server_.Get(R"(/api/runs/([^/]+)/curves)",
              [this](const Request& req, Response& res) { curves(req, res); });
  server_.Get("/api/events", [this](const Request& req, Response& res) {
    // A stream has its own cap, and leaves its client's connection count.
    if (serve_events(reader(), events_, req, res,
                     options_.max_event_streams ? options_.max_event_streams
                                                : std::max<std::size_t>(1, options_.threads / 2)))
      server_.became_event_stream();
  });
  server_.Options(R"(/api/.*)", [this](const Request&, Response& res) {
    res.status = options_.cors_origin.empty() ? 404 : 204;
  });
  server_.Get(R"(/.*)", [this](const Request& req, Response& res) {
    if (req.path.rfind("/api/", 0) == 0 || req.path == "/api")
      return send_error(res, 404, "no endpoint " + req.path);
    if (options_.web_root.empty()) return send_error(res, 404, "no dashboard is served (--web)");
    serve_static(options_.web_root, req, res);
  });
  // Unknown mutating paths: a JSON 404 rather than cpp-httplib's bare one.
  server_.Post(R"(/.*)", [](const Request& req, Response& res) {
    send_error(res, 404, "no endpoint " + req.path);
  });
}

void HttpService::start() {
  if (thread_.joinable()) return;
  if (options_.port == 0) {
    port_ = server_.bind_to_any_port(options_.host);
  } else {
    port_ = server_.bind_to_port(options_.host, options_.port) ? options_.port : -1;
  }
  if (port_ <= 0)
    throw std::runtime_error("cannot listen on " + options_.host + ":" +
                             std::to_string(options_.port) + " (in use, or not an address here)");
  if (listen_fd_ >= 0) ::listen(listen_fd_, kListenBacklog);
  thread_ = std::thread([this] { server_.listen_after_bind(); });
}

void HttpService::stop() {
  events_.close();
  server_.stop();
  if (thread_.joinable()) thread_.join();
}

std::optional<StudyRecord> HttpService::find_study(const StoreReader& db,
                                                   const std::string& id_or_name) const {
  if (id_or_name.empty() || id_or_name.size() > kMaxIdLength) return std::nullopt;
  return db.find_study(id_or_name);
}

void HttpService::submit_study(const Request& req, Response& res) {
  if (!is_json_content_type(req.get_header_value("Content-Type")))
    return send_error(res, 415,
                      "Content-Type must be application/json, got \"" +
                          req.get_header_value("Content-Type").substr(0, kMaxIdLength) + "\"");
  const scene::JsonText body = parse_body(req.body);
  if (!body.error.empty())
    return send_error(res, 400, body.error,
                      json::array({{{"path", ""}, {"reason", body.error}}}));
  if (!body.value.is_object())
    return send_error(res, 400, "the body must be a JSON object: a study, or {\"study\", \"tier\"}");
  json spec = body.value;
  std::string tier = req.has_param("tier") ? req.get_param_value("tier") : "";
  if (body.value.contains("study")) {
    for (const auto& [key, value] : body.value.items()) {
      if (key != "study" && key != "tier" && key != "allow_large")
        return send_error(res, 400,
                          "unknown key " + key + " beside \"study\" (only \"tier\", \"allow_large\")");
    }
    spec = body.value["study"];
    if (body.value.contains("tier")) {
      if (!body.value["tier"].is_string())
        return send_error(res, 400, "\"tier\" must be a string");
      tier = body.value["tier"].get<std::string>();
    }
  }
  ExpandedStudy study = expand_study(spec, tier);
  if (study.ok()) {
    AdmissionLimits limits = options_.admission;
    limits.allow_large = req.get_param_value("allow_large") == "true" ||
                         body.value.value("allow_large", json(false)) == json(true);
    study.errors = admit(study, limits);
  }
  if (!study.ok()) {
    return send_error(res, 400,
                      "the study is refused (" + std::to_string(study.errors.size()) +
                          (study.errors.size() == 1 ? " error" : " errors") +
                          "); nothing was stored or run",
                      study_errors_json(study.errors));
  }
  const SubmitOutcome outcome = scheduler_.submit(study);
  json out = {{"study_id", outcome.study_id}, {"submitted", submit_json(outcome)},
              {"warnings", study_errors_json(study.warnings)}};
  if (const auto status = store_.study_status(outcome.study_id))
    out["study"] = study_status_json(*status);
  json runs = json::array();
  for (const auto& row : store_.study_runs(outcome.study_id)) runs.push_back(study_run_json(row));
  out["runs"] = runs;
  res.set_header("Location", "/api/studies/" + outcome.study_id);
  send_json(res, outcome.existed ? 200 : 201, out);
}

void HttpService::study(const StoreReader& db, const Request& req, Response& res) const {
  const auto record = find_study(db, req.matches[1]);
  if (!record) return send_error(res, 404, "no study " + std::string(req.matches[1]));
  const auto status = db.study_status(record->study_id);
  if (!status) return send_error(res, 404, "no study " + record->study_id);
  json out = study_status_json(*status);
  out["spec"] = record->spec;
  send_json(res, 200, out);
}

void HttpService::study_runs(const StoreReader& db, const Request& req, Response& res) const {
  const auto record = find_study(db, req.matches[1]);
  if (!record) return send_error(res, 404, "no study " + std::string(req.matches[1]));
  const Page page = page_of(req);
  if (!page.error.empty()) return send_error(res, 400, page.error);
  json runs = json::array();
  for (const auto& row : db.study_runs(record->study_id, page.offset, page.limit))
    runs.push_back(study_run_json(row));
  send_json(res, 200,
            {{"study_id", record->study_id},
             {"parameter_names", record->parameter_names},
             {"runs", runs},
             {"total", db.study_run_count(record->study_id)},
             {"offset", page.offset}});
}

void HttpService::cancel_study(const Request& req, Response& res) {
  const auto record = find_study(reader(), req.matches[1]);
  if (!record) return send_error(res, 404, "no study " + std::string(req.matches[1]));
  const CancelOutcome out = scheduler_.cancel(record->study_id);
  json running = json::array();
  for (const auto& [run_id, attempt] : out.cancelled_running) running.push_back(run_id);
  send_json(res, 200,
            {{"study_id", record->study_id},
             {"cancelled_queued", out.cancelled_queued},
             {"cancelled_running", running}});
}

// The hook for the trend checker (orchestrator/trends/trends.h, issue 8): serve_command fills
// HttpOptions::trends once the checker exists; until then the endpoint says so.
void HttpService::trends(const Request& req, Response& res) {
  const auto record = find_study(reader(), req.matches[1]);
  if (!record) return send_error(res, 404, "no study " + std::string(req.matches[1]));
  if (!options_.trends)
    return send_error(res, 501, "the trend checker is not built into this service yet");
  send_json(res, 200, options_.trends(reader(), *record));
}

void HttpService::run(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const auto record = is_hex_id(id) ? reader().run(id) : std::nullopt;
  if (!record) return send_error(res, 404, "no run " + id.substr(0, kMaxIdLength));
  send_json(res, 200, run_detail_json(reader(), *record));
}

// The run's cross-section (run::cross_section_svg): 404 for the validation elements.
void HttpService::section_picture(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const auto record = is_hex_id(id) ? reader().run(id) : std::nullopt;
  if (!record) return send_error(res, 404, "no run " + id.substr(0, kMaxIdLength));
  const scene::Resolution scene = scene::resolve(record->scene);  // stored resolved: its checks pass
  if (!scene.ok()) return send_error(res, 500, "the stored scene does not resolve: " + scene::format_errors(scene.errors));
  std::string svg;
  try {
    svg = run::cross_section_svg(scene.scene);
  } catch (const std::exception& e) {
    return send_error(res, 404, std::string("no cross-section: ") + e.what());
  }
  if (svg.empty())
    return send_error(res, 404, "a " + scene::word(scene.scene.geometry.element) +
                                    " has no extruder cross-section");
  res.status = 200;
  res.set_header("Cache-Control", "max-age=3600");  // a run's scene never changes
  res.set_content(std::move(svg), "image/svg+xml");
}

void HttpService::curves(const Request& req, Response& res) {
  const std::string id = req.matches[1];
  const std::optional<ExportFormat> format =
      parse_export_format(req.has_param("format") ? req.get_param_value("format") : "json");
  if (!format) return send_error(res, 400, "format must be json or csv");
  if (!is_hex_id(id) || !reader().run(id))
    return send_error(res, 404, "no run " + id.substr(0, kMaxIdLength));
  const auto curves = reader().curves(id);
  if (format == ExportFormat::Csv) {
    res.status = 200;
    return res.set_content(curves_csv(curves), "text/csv; charset=utf-8");
  }
  json out = curves_json(curves);
  out["run_id"] = id;
  send_json(res, 200, out);
}

}  // namespace twinmix::orchestrator
