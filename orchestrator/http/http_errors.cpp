#include "orchestrator/http/http_errors.h"

namespace twinmix::orchestrator {

void send_json(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  // Replacement of invalid UTF-8 keeps a run's odd log text from turning into an exception.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                  "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message,
                const nlohmann::json& details) {
  nlohmann::json error = {{"status", status}, {"message", message}};
  if (!details.is_null()) error["details"] = details;
  send_json(res, status, {{"error", error}});
}

std::string error_body(int status, const std::string& message) {
  return nlohmann::json{{"error", {{"status", status}, {"message", message}}}}.dump();
}

std::string default_error_message(int status) {
  switch (status) {
    case 400:
      return "bad request";
    case 401:
      return "unauthorized: send Authorization: Bearer <token>";
    case 404:
      return "not found";
    case 405:
      return "method not allowed";
    case 413:
      return "request body too large";
    case 414:
      return "request URI too long";
    case 415:
      return "unsupported media type: send Content-Type: application/json";
    case 500:
      return "internal error";
    case 501:
      return "not implemented";
    default:
      return "error " + std::to_string(status);
  }
}

}  // namespace twinmix::orchestrator
