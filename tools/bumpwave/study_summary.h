#pragma once
// A study's results gathered from its cases' soil/ppv.csv (columns by name): OUT/ppv.csv (one
// row per case and receiver, PPV in mm/s), OUT/summary.md (a table by distance) and
// OUT/ppv_distance.png (PPV against distance per case, like the reference study's Fig. 6).
#include <filesystem>
#include <string>
#include <vector>

#include "check.h"

namespace bumpwave::driver {

struct StudyCase {
  std::string name, shape, height, speed;  // name: SHAPE_hHEIGHT_vSPEED, its folder
  Prediction prediction;
};

void write_summary(const std::vector<StudyCase>& cases, const std::filesystem::path& out,
                   long seconds);

}  // namespace bumpwave::driver
