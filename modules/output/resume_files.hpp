// Helpers for outputs that continue the files of an interrupted run.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "periporo/base/error.hpp"

namespace periporo {

// Rewrites a CSV file whose first column is the step, keeping the header and the rows up
// to `step`; returns the number of data rows kept.
inline std::size_t truncate_csv_after_step(const std::filesystem::path& file, long step) {
  std::ifstream in(file);
  if (!in) throw RunError("restart: cannot read " + file.string() + " of the interrupted run");
  std::vector<std::string> kept;
  std::string line;
  if (std::getline(in, line)) kept.push_back(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (std::stol(line.substr(0, line.find(','))) > step) break;
    kept.push_back(line);
  }
  in.close();
  std::ofstream out(file, std::ios::trunc);
  for (const auto& l : kept) out << l << "\n";
  if (!out) throw RunError("restart: cannot rewrite " + file.string());
  return kept.empty() ? 0 : kept.size() - 1;
}

}  // namespace periporo
