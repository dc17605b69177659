#include "orchestrator/study/design.h"

namespace twinmix::orchestrator {
namespace {

DesignPoints grid(const std::vector<Axis>& axes) {
  DesignPoints out;
  std::size_t total = 1;
  for (const auto& axis : axes) {
    if (axis.values.empty()) return out;
    if (total > kMaxStudyRuns / axis.values.size()) {
      out.errors.push_back(
          {"axes", "", "the grid has more than " + std::to_string(kMaxStudyRuns) + " points", {}});
      return out;
    }
    total *= axis.values.size();
  }
  std::vector<std::size_t> index(axes.size(), 0);  // an odometer, last axis fastest
  for (std::size_t n = 0; n < total; ++n) {
    std::vector<Assignment> point;
    for (std::size_t a = 0; a < axes.size(); ++a) point.push_back(axes[a].values[index[a]]);
    out.points.push_back(std::move(point));
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++index[a] < axes[a].values.size()) break;
      index[a] = 0;
    }
  }
  return out;
}

DesignPoints zip(const std::vector<Axis>& axes) {
  DesignPoints out;
  if (axes.empty()) return out;
  const std::size_t n = axes.front().values.size();
  for (const auto& axis : axes) {
    if (axis.values.size() != n) {
      std::string lengths;
      for (const auto& a : axes) {
        lengths +=
            (lengths.empty() ? "" : ", ") + a.scene_path + ": " + std::to_string(a.values.size());
      }
      out.errors.push_back(
          {"axes", "", "a zip design needs axes of one length (" + lengths + ")", {}});
      return out;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Assignment> point;
    for (const auto& axis : axes) point.push_back(axis.values[i]);
    out.points.push_back(std::move(point));
  }
  return out;
}

}  // namespace

DesignPoints expand_design(const StudySpec& spec) {
  switch (spec.design) {
    case Design::Grid:
      return grid(spec.axes);
    case Design::Zip:
      return zip(spec.axes);
    case Design::List:
      return {spec.points, {}};
  }
  return {};
}

}  // namespace twinmix::orchestrator
