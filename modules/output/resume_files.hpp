// Helpers for outputs that continue the files of an interrupted run.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "modules/output/output_file.hpp"
#include "periporo/base/error.hpp"

namespace periporo {

// Whether a data row is whole: it ended with a newline, has the header's number of
// fields, and starts with a step number (a killed run can leave a part of its last row).
inline bool whole_row(const std::string& line, bool ended, std::size_t fields) {
  if (!ended || line.empty() || static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1 != fields)
    return false;
  const std::string step = line.substr(0, line.find(','));
  return !step.empty() && step.find_first_not_of("0123456789") == std::string::npos;
}

// Rewrites a CSV file whose first column is the step, keeping the header and the whole
// rows up to `step`; returns the number of data rows kept. The header is `header` when
// given (the file may have lost it), else the file's own.
inline std::size_t truncate_csv_after_step(const std::filesystem::path& file, long step,
                                           const std::string& header = "") {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RunError("restart: cannot read " + file.string() + " of the interrupted run");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> lines;
  std::size_t begin = 0;
  bool last_ended = true;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    last_ended = end != std::string::npos;
    lines.push_back(text.substr(begin, (last_ended ? end : text.size()) - begin));
    begin = last_ended ? end + 1 : text.size();
  }
  std::vector<std::string> kept{header.empty() && !lines.empty() ? lines.front() : header};
  const std::size_t fields = static_cast<std::size_t>(std::count(kept[0].begin(), kept[0].end(), ',')) + 1;
  for (std::size_t k = header.empty() ? 1 : 0; k < lines.size(); ++k) {
    if (lines[k] == kept[0]) continue;  // the header itself (when given)
    if (!whole_row(lines[k], k + 1 < lines.size() || last_ended, fields)) break;
    if (std::stol(lines[k].substr(0, lines[k].find(','))) > step) break;
    kept.push_back(lines[k]);
  }
  write_atomically(file, [&](std::ostream& out) {
    for (const auto& l : kept) out << l << "\n";
  });
  return kept.size() - 1;
}

// One more than the largest NNNNNN of the files PREFIX_NNNNNN.EXTENSION in `folder` (0 if
// none): a restarted series numbers its pieces after everything already there, so that no
// piece of the run before the checkpoint is overwritten, whatever its index file says.
inline int next_piece_index(const std::filesystem::path& folder, const std::string& prefix,
                            const std::string& extension) {
  int next = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t digits = name.size() - prefix.size() - 1 - extension.size();
    if (name.size() <= prefix.size() + 1 + extension.size() || name.compare(0, prefix.size() + 1, prefix + "_") != 0 ||
        name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    std::string number = name.substr(prefix.size() + 1, digits);
    // A piece of a distributed snapshot, PREFIX_NNNNNN_pR.EXTENSION, counts as NNNNNN.
    const std::size_t piece = number.find("_p");
    if (piece != std::string::npos && piece + 2 < number.size() &&
        number.find_first_not_of("0123456789", piece + 2) == std::string::npos)
      number.resize(piece);
    if (number.empty() || number.size() > 9 || number.find_first_not_of("0123456789") != std::string::npos) continue;
    next = std::max(next, std::stoi(number) + 1);
  }
  return next;
}

}  // namespace periporo
