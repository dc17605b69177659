// The dashboard's files, served only from the web directory: a request path is resolved against
// the directory, canonicalised, and refused unless it stays inside it (no `..`, no symlinks out).
// The npm packages the dashboard uses are not served wholesale: /vendor/ maps a few named files
// of web/node_modules (installed by scripts/setup.sh).
#pragma once

#include <vector>

#include <httplib.h>

#include <filesystem>
#include <optional>
#include <string>

namespace twinmix::orchestrator {

// The file a URL path names inside `root`, or nothing when it is outside, hidden, a package
// folder or missing. "/" is index.html.
std::optional<std::filesystem::path> resolve_static_path(const std::filesystem::path& root,
                                                         const std::string& url_path);

std::string content_type_for(const std::filesystem::path& file);

// The vendored files the dashboard loads that `root` lacks (its charts stay empty without them:
// "uPlot is not defined"); empty when all are there.
std::vector<std::string> missing_vendor_files(const std::filesystem::path& root);

// Answers GET of a static file: 200 with the file, or 404 JSON.
void serve_static(const std::filesystem::path& root, const httplib::Request& req,
                  httplib::Response& res);

}  // namespace twinmix::orchestrator
