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
// The body of an error as send_error writes it.
std::string error_body(int status, const std::string& message);
// The Retry-After of a 503 for a limit that frees up (event streams, a client's connections).
inline constexpr int kRetryAfter_s = 5;

}  // namespace twinmix::orchestrator
