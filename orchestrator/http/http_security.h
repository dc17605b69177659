// Who may do what: the service binds to loopback unless a token is given; with a token every
// mutating request needs `Authorization: Bearer <token>`. Cross-origin requests get no CORS
// headers unless an origin is configured.
#pragma once

#include <httplib.h>

#include <string>

namespace twinmix::orchestrator {

// 127.0.0.0/8, ::1 and "localhost".
bool is_loopback_host(const std::string& host);

// POST, PUT, PATCH and DELETE.
bool is_mutating(const std::string& method);

// True when no token is configured, or the request carries it (compared in constant time).
bool has_bearer_token(const httplib::Request& req, const std::string& token);

// Adds Access-Control-Allow-Origin when `allowed_origin` is set and is the request's origin
// (or is "*"); does nothing otherwise.
void apply_cors(const httplib::Request& req, httplib::Response& res,
                const std::string& allowed_origin);

}  // namespace twinmix::orchestrator
