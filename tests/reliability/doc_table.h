// A generated Markdown table inside a document, between <!-- NAME:begin --> and <!-- NAME:end -->:
// the test that produces it compares it with the document, and rewrites the document instead
// when TWINMIX_UPDATE_DOCS=1, so that what the document says is what the program does.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace twinmix::reliability {

struct TableRow {
  std::string kind, what, input, outcome, message;
};

// Text for a table cell: one code span per line, pipes escaped, long inputs shortened.
inline std::string cell(const std::string& text, std::size_t max_chars = 0) {
  constexpr std::size_t kEllipsisAt = 160;
  std::string shown = text;
  if (max_chars > 0 && shown.size() > max_chars) shown = shown.substr(0, kEllipsisAt) + " ...";
  std::string out, line;
  std::istringstream lines(shown);
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::string escaped;
    for (char c : line) {
      const auto byte = static_cast<unsigned char>(c);
      if (c == '|') {
        escaped += "\\|";
      } else if (c == '`') {
        escaped += "'";
      } else if (byte < 0x20 || byte >= 0x80) {  // a message may quote the bytes it could not read
        static const char* kHex = "0123456789abcdef";
        escaped += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
      } else {
        escaped += c;
      }
    }
    out += (out.empty() ? "" : "<br>") + std::string("`") + escaped + "`";
  }
  return out;
}

inline std::string markdown_table(const std::vector<TableRow>& rows) {
  constexpr std::size_t kMaxInputChars = 200;
  std::string out = "| input | bad input tried | sent | outcome | exact error |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out += "| " + r.kind + " | " + r.what + " | " + cell(r.input, kMaxInputChars) + " | " +
           r.outcome + " | " + cell(r.message) + " |\n";
  }
  return out;
}

inline void expect_doc_table(const std::string& doc_path, const std::string& name,
                             const std::string& table) {
  const std::string begin = "<!-- " + name + ":begin -->\n", end = "<!-- " + name + ":end -->";
  std::ifstream in(doc_path);
  std::stringstream text;
  text << in.rdbuf();
  std::string doc = text.str();
  const auto from = doc.find(begin), to = doc.find(end);
  ASSERT_NE(from, std::string::npos) << doc_path << " has no " << begin;
  ASSERT_NE(to, std::string::npos) << doc_path << " has no " << end;
  const std::string current = doc.substr(from + begin.size(), to - from - begin.size());
  if (const char* update = std::getenv("TWINMIX_UPDATE_DOCS"); update && std::string(update) == "1") {
    doc.replace(from + begin.size(), to - from - begin.size(), table);
    std::ofstream(doc_path, std::ios::trunc) << doc;
    return;
  }
  EXPECT_EQ(current, table) << doc_path << ": the " << name
                            << " table is out of date; regenerate it with TWINMIX_UPDATE_DOCS=1";
}

}  // namespace twinmix::reliability
