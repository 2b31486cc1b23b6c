// The stages of retrogression as the `landslide` output lists them in
// landslide_summary.txt ("  from t = A s to B s: retrogression R0 -> R1 m"), read back
// for the tests that check the output rather than the measure.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "modules/landslide/landslide_measures.hpp"

namespace periporo::testing {

inline std::vector<RetrogressionStage> stages_in_summary(const std::filesystem::path& summary) {
  std::ifstream in(summary);
  std::vector<RetrogressionStage> stages;
  for (std::string line; std::getline(in, line);) {
    RetrogressionStage s;
    if (std::sscanf(line.c_str(), "  from t = %lf s to %lf s: retrogression %lf -> %lf m", &s.start, &s.end, &s.from,
                    &s.to) == 4)
      stages.push_back(s);
  }
  return stages;
}

}  // namespace periporo::testing
