// The declaration of one scene parameter. Every scene key is declared exactly once, in
// parameters.def; validation, defaults, error messages and docs/scene.md come from it.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::scene {

enum class ValueKind { Number, Integer, Boolean, Choice, NumberList, Sections };

struct Parameter {
  std::string path;  // "group.key_unit"
  ValueKind kind;
  nlohmann::json default_value;
  double min = 0, max = 0;           // Number and Integer, inclusive
  std::vector<std::string> choices;  // Choice
  std::string unit;
  std::string description;
  std::function<void(Scene&, const nlohmann::json&)> assign;  // stores the checked value
};

// All declared parameters, in documentation order.
const std::vector<Parameter>& parameters();

// Finds a declaration by path; nullptr if the path is not a declared parameter.
const Parameter* find_parameter(const std::string& path);

// Checks one value against its declaration; returns "" when it is valid, else the reason.
std::string check_value(const Parameter& parameter, const nlohmann::json& value);

// The whole table as Markdown (docs/scene.md is generated from it: `twinmix scene --doc`).
std::string parameters_markdown();

}  // namespace twinmix::scene
