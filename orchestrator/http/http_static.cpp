#include "orchestrator/http/http_static.h"

#include <fstream>
#include <map>
#include <sstream>

#include "orchestrator/http/http_errors.h"

namespace twinmix::orchestrator {
namespace {

namespace fs = std::filesystem;

// The only files of web/node_modules the dashboard may load.
const std::map<std::string, std::string>& vendor_files() {
  static const std::map<std::string, std::string> files = {
      {"/vendor/uPlot.iife.min.js", "node_modules/uplot/dist/uPlot.iife.min.js"},
      {"/vendor/uPlot.min.css", "node_modules/uplot/dist/uPlot.min.css"},
  };
  return files;
}

bool within(const fs::path& root, const fs::path& file) {
  auto r = root.begin(), f = file.begin();
  for (; r != root.end(); ++r, ++f) {
    if (f == file.end() || *r != *f) return false;
  }
  return true;
}

}  // namespace

std::optional<fs::path> resolve_static_path(const fs::path& root, const std::string& url_path) {
  if (url_path.empty() || url_path[0] != '/' || url_path.find('\0') != std::string::npos)
    return std::nullopt;
  std::string relative;
  if (auto v = vendor_files().find(url_path); v != vendor_files().end()) {
    relative = v->second;
  } else {
    relative = url_path == "/" ? "index.html" : url_path.substr(1);
    for (const auto& part : fs::path(relative)) {
      const std::string s = part.string();
      // Hidden files, parent references and the package folders are never served directly.
      if (s.empty() || s[0] == '.' || s == "node_modules" || s.rfind("package", 0) == 0)
        return std::nullopt;
    }
  }
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return std::nullopt;
  const fs::path file = fs::canonical(base / relative, ec);
  if (ec || !within(base, file) || !fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::vector<std::string> missing_vendor_files(const std::filesystem::path& root) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (const auto& [url, relative] : vendor_files()) {
    if (!std::filesystem::is_regular_file(root / relative, ec)) missing.push_back((root / relative).string());
  }
  return missing;
}

std::string content_type_for(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".svg", "image/svg+xml"}, {".png", "image/png"}, {".json", "application/json"},
      {".ico", "image/x-icon"}};
  const auto it = types.find(file.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

void serve_static(const fs::path& root, const httplib::Request& req, httplib::Response& res) {
  const auto file = resolve_static_path(root, req.path);
  if (!file) return send_error(res, 404, "no such file: " + req.path);
  std::ifstream in(*file, std::ios::binary);
  if (!in) return send_error(res, 404, "cannot read " + req.path);
  std::ostringstream text;
  text << in.rdbuf();
  res.status = 200;
  res.set_header("Cache-Control", "no-cache");
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_content(text.str(), content_type_for(*file).c_str());
}

}  // namespace twinmix::orchestrator
