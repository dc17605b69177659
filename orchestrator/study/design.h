// Designs: how the axes of a study combine into points. grid = every combination (the first axis,
// in alphabetical order of the paths, varies slowest); zip = the i-th value of every axis
// together (all axes of one length); list = the points as written.
#pragma once

#include <vector>

#include "orchestrator/study/study_spec.h"

namespace twinmix::orchestrator {

struct DesignPoints {
  std::vector<std::vector<Assignment>> points;
  std::vector<StudyError> errors;
};

DesignPoints expand_design(const StudySpec& spec);

}  // namespace twinmix::orchestrator
