// JSON responses, and the JSON body every error of the HTTP API carries:
// {"error": {"status": 404, "message": "no study abc"}} with an optional "details" list (the
// validation errors of a refused study). Handlers report errors as values through these.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include <httplib.h>

namespace twinmix::orchestrator {

void send_json(httplib::Response& res, int status, const nlohmann::json& body);
void send_error(httplib::Response& res, int status, const std::string& message,
                const nlohmann::json& details = nullptr);
// The error body for a status with no message of its own (413, 404 of an unknown path, ...).
std::string default_error_message(int status);

}  // namespace twinmix::orchestrator
