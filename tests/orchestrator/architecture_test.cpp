// The orchestrator's layering (issue 23): every file of orchestrator/ lies in a folder that is its
// own CMake library, and includes only its own folder's headers, those of the folders its library
// links (orchestrator/CMakeLists.txt, transitively), and of the solver only its public entry
// points (solver/run/, solver/scene/). No header includes itself back through a cycle. The graph
// drawn in docs/architecture.md is the one the CMake lines state.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = TWINMIX_SOURCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// folder -> the orchestrator folders and the other libraries its library links, in order.
struct Layer {
  std::vector<std::string> folders, others;
};

std::map<std::string, Layer> layers_from_cmake() {
  const std::string text = read(kSource / "orchestrator/CMakeLists.txt");
  const std::regex call(R"(\ntwinmix_orchestrator_library\(\s*(\w+)\s+(\w+)([^)]*)\))");
  std::map<std::string, Layer> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), call); it != std::sregex_iterator(); ++it) {
    Layer layer;
    std::istringstream deps((*it)[3].str());
    for (std::string d; deps >> d;) {
      if (d.rfind("twinmix_orchestrator_", 0) == 0) {
        layer.folders.push_back(d.substr(std::string("twinmix_orchestrator_").size()));
      } else {
        layer.others.push_back(d);
      }
    }
    EXPECT_EQ((*it)[1].str(), "twinmix_orchestrator_" + (*it)[2].str()) << "a library named after its folder";
    out[(*it)[2].str()] = layer;
  }
  return out;
}

std::set<std::string> reachable(const std::map<std::string, Layer>& layers, const std::string& from) {
  std::set<std::string> seen{from};
  std::vector<std::string> todo{from};
  while (!todo.empty()) {
    const std::string f = todo.back();
    todo.pop_back();
    if (!layers.count(f)) continue;
    for (const auto& d : layers.at(f).folders)
      if (seen.insert(d).second) todo.push_back(d);
  }
  return seen;
}

std::vector<std::string> includes_of(const fs::path& file) {
  static const std::regex include(R"re(#include "([^"]+)")re");
  const std::string text = read(file);
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(Architecture, EveryOrchestratorFileIsInALayerAndIncludesNothingAboveIt) {
  const auto layers = layers_from_cmake();
  ASSERT_GE(layers.size(), 5u);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "orchestrator")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file()) {
      EXPECT_EQ(name, "CMakeLists.txt") << "orchestrator/" << name << " lies in no layer's folder";
      continue;
    }
    ASSERT_TRUE(layers.count(name)) << "orchestrator/" << name << "/ is no library of orchestrator/CMakeLists.txt";
    const std::set<std::string> allowed = reachable(layers, name);
    for (const auto& file : fs::directory_iterator(entry.path())) {
      ++files;
      for (const std::string& inc : includes_of(file.path())) {
        const std::string where = "orchestrator/" + name + "/" + file.path().filename().string() + " includes " + inc;
        if (inc.rfind("orchestrator/", 0) == 0) {
          const std::string folder = inc.substr(13, inc.find('/', 13) - 13);
          EXPECT_TRUE(allowed.count(folder)) << where << ": " << folder << " is not below " << name;
        } else if (inc.rfind("solver/", 0) == 0) {
          EXPECT_TRUE(inc.rfind("solver/run/", 0) == 0 || inc.rfind("solver/scene/", 0) == 0)
              << where << ": the orchestrator asks the solver only through solver/run and solver/scene";
        }
      }
    }
  }
  EXPECT_GT(files, 80u);
}

TEST(Architecture, NoOrchestratorHeaderIncludesItselfThroughACycle) {
  std::map<std::string, std::vector<std::string>> graph;  // header -> the orchestrator headers it includes
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "orchestrator")) {
    if (entry.path().extension() != ".h") continue;
    const std::string name = fs::relative(entry.path(), kSource).string();
    for (const std::string& inc : includes_of(entry.path()))
      if (inc.rfind("orchestrator/", 0) == 0) graph[name].push_back(inc);
  }
  std::map<std::string, int> state;  // 1: on the path, 2: done
  std::vector<std::string> path;
  std::function<void(const std::string&)> visit = [&](const std::string& h) {
    state[h] = 1;
    path.push_back(h);
    for (const std::string& next : graph[h]) {
      if (state[next] == 1) {
        std::string cycle;
        for (auto it = std::find(path.begin(), path.end(), next); it != path.end(); ++it) cycle += *it + " -> ";
        ADD_FAILURE() << "include cycle: " << cycle << next;
      } else if (state[next] == 0) {
        visit(next);
      }
    }
    path.pop_back();
    state[h] = 2;
  };
  for (const auto& [h, _] : graph)
    if (state[h] == 0) visit(h);
}

// docs/architecture.md draws the layers between two marker lines; the drawing is generated here
// from the CMake lines, so that it cannot go stale.
TEST(Architecture, TheDocumentedLayersAreTheCMakeOnes) {
  const auto layers = layers_from_cmake();
  std::string expected;
  for (const auto& [folder, layer] : layers) {
    expected += "orchestrator/" + folder + "/ ->";
    for (const auto& d : layer.folders) expected += " " + d;
    for (const auto& d : layer.others) expected += " " + d;
    expected += "\n";
  }
  const std::string doc = read(kSource / "docs/architecture.md");
  const std::string begin = "<!-- layers: generated from orchestrator/CMakeLists.txt -->\n```text\n";
  const std::size_t start = doc.find(begin);
  ASSERT_NE(start, std::string::npos) << "docs/architecture.md lacks the block that begins\n" << begin;
  const std::size_t end = doc.find("```", start + begin.size());
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(doc.substr(start + begin.size(), end - start - begin.size()), expected)
      << "docs/architecture.md's layers differ from orchestrator/CMakeLists.txt; they should read:\n"
      << expected;
}

}  // namespace
