// A real HTTP service on a loopback port for the API tests: a Store in a temporary directory, a
// Scheduler whose local backend runs the fake `twinmix run` of support.h (or the real one), and a
// client.
#pragma once

#include <httplib.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "orchestrator/http/http_service.h"
#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator::testing {

struct ServiceFixture {
  TempDir dir;
  std::unique_ptr<Store> store;
  std::unique_ptr<Scheduler> scheduler;
  std::unique_ptr<HttpService> service;

  // `child`: the program the workers run; empty for the fake child writing awkward_result().
  explicit ServiceFixture(HttpOptions options = {}, std::string child = "") {
    if (child.empty()) {
      write_text(dir / "result.json", awkward_result().dump());
      ::setenv("FAKE_RESULT", (dir / "result.json").c_str(), 1);
      child = write_fake_child(dir);
    }
    store = std::make_unique<Store>(dir / "service.db");
    LocalBackendOptions local;
    local.executable = child;
    local.slots = 2;
    SchedulerOptions so;
    so.tick = std::chrono::milliseconds(50);
    so.progress_flush = std::chrono::milliseconds(50);
    scheduler = std::make_unique<Scheduler>(*store, std::make_unique<LocalBackend>(local), so);
    options.host = options.host.empty() ? "127.0.0.1" : options.host;
    options.port = 0;
    if (options.web_root.empty()) options.web_root = std::string(TWINMIX_SOURCE_DIR) + "/web";
    service = std::make_unique<HttpService>(*store, *scheduler, options);
    scheduler->set_listener([this](const SchedulerEvent& e) { service->events().publish(e); });
    scheduler->start();
    service->start();
  }
  ~ServiceFixture() {
    service->stop();
    scheduler->stop();
  }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", service->port());
    c.set_read_timeout(10, 0);
    return c;
  }
};

inline nlohmann::json body_json(const httplib::Result& r) {
  if (!r) return nullptr;
  return nlohmann::json::parse(r->body, nullptr, false);
}

}  // namespace twinmix::orchestrator::testing
