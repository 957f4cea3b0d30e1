#pragma once
// Writes small input scripts into a fresh temporary folder for the paint tests.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "temp_folder.h"
#include "test_meshes.h"

namespace overcoat::test {

// A valid script on the unit sphere: a level-set stroke, a sculpt, a hair.
inline nlohmann::json validScript() {
  return {
      {"format", "overcoat-input"},
      {"version", 1},
      {"proxies", {{{"name", "ball"}, {"file", dataPath("meshes/sphere.obj")}}}},
      {"cameras",
       {{{"name", "front"}, {"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}, {"projection", "perspective"},
         {"fov_y_deg", 40}, {"width", 640}, {"height", 480}}}},
      {"actions",
       {{{"type", "stroke"}, {"camera", "front"}, {"proxy", "ball"}, {"tool", "level_set"}, {"level", 0.0},
         {"jitter", {{"amount", 0.01}, {"per", "point"}, {"seed", 3}}},
         {"brush", {{"color", {1, 0, 0, 1}}, {"width_px", 8}, {"shape", "round"}}},
         {"points", {{280, 240, 1.0}, {300, 235, 0.9}, {320, 232, 0.8}, {340, 235, 0.9}, {360, 240, 1.0}}}},
        {{"type", "sculpt"}, {"camera", "front"}, {"proxy", "ball"}, {"level", 0.0}, {"height", 0.05}, {"radius", 0.2},
         {"points", {{300, 200, 1.0}, {320, 200, 1.0}, {340, 200}}}},
        {{"type", "stroke"}, {"camera", "front"}, {"proxy", "ball"}, {"tool", "hair"}, {"levels", {0.0, 0.3}},
         {"brush", {{"color", {0, 0, 0, 0.5}}, {"width_px", 3}}},
         {"points", {{430, 240, 1}, {440, 240, 1}, {450, 240, 1}, {460, 240, 1}, {470, 240, 1}, {480, 240, 1}}}}}}};
}

inline void writeJson(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(1); }

}  // namespace overcoat::test
