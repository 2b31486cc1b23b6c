// The subcommands of the periporo program. Each returns the process exit code:
// 0 success, 1 failed run, 2 bad input.
#pragma once

#include <string>
#include <vector>

namespace periporo::app {

struct RunOptions {
  std::string scene;
  std::string output_directory;  // empty: ./<scene stem>_results
  int threads = 0;               // 0: all cores
  std::vector<std::string> overrides;
  bool no_plugin_path = false;  // --no-plugin-path
  bool quiet = false;
  bool overwrite = false;
  std::string restart;  // checkpoint file to continue from
};

int run_command(const RunOptions& options);
int check_command(const RunOptions& options);
int list_command(bool markdown);
int drive_command(const RunOptions& options);  // scene = material-point file, -o = CSV file

}  // namespace periporo::app
