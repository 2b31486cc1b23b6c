// The output folder of a run: one run at a time (an exclusive lock), a record of the files
// the run writes, and --overwrite removing only those.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periporo::app {

// An exclusive advisory lock (flock) on DIR/.periporo.lock, held while the object lives;
// the kernel releases it when the process dies, so a crashed run never blocks the folder.
class FolderLock {
 public:
  FolderLock() = default;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();
  // False (with the reason) if another process holds the folder.
  bool acquire(const std::filesystem::path& dir, std::string& problem);

 private:
  int fd_ = -1;
  std::filesystem::path file_;
};

inline constexpr const char* kLockFile = ".periporo.lock";
inline constexpr const char* kManifestFile = ".periporo_files";

// Makes `dir` ready for a new run and locks it: absent or empty is fine; an earlier run's
// folder only with `overwrite`, which removes the files that run recorded in its manifest
// and the names in `files` (what this run will write), nothing else.
bool prepare_output_directory(const std::filesystem::path& dir, bool overwrite, const std::vector<std::string>& files,
                              FolderLock& lock, std::string& problem);

// Records the names this run writes in DIR (for a later --overwrite).
void write_manifest(const std::filesystem::path& dir, const std::vector<std::string>& files);

}  // namespace periporo::app
