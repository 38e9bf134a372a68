#pragma once
// The sites a prediction stands on, in soilfe's format (docs/soil-run-format.md), with the
// description the report gives: the named ones of --site, or a scenario file's own.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace bumpwave::driver {

struct Site {
  nlohmann::ordered_json json;  // {"layers": [...], "halfspace": {...}}
  std::string text;
};

// --site reference (the site of tools/scenarios/reference.json) or layered; throws
// std::invalid_argument naming the valid ones.
Site named_site(const std::string& name, const std::filesystem::path& source);

// A scenario's site described as "2 m of c_s 140 m/s (nu 0.35, rho 1750, damping 4 %) over a
// half-space of c_s 260 m/s (...)"; throws std::invalid_argument naming `file` when the
// half-space or a layer lacks a number.
std::string describe_site(const nlohmann::ordered_json& site, const std::string& file);

}  // namespace bumpwave::driver
