#include "apps/periporo/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <set>

namespace periporo::app {

namespace fs = std::filesystem;

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  std::error_code ignored;
  fs::remove(file_, ignored);  // before the unlock: a waiting run then creates a fresh file
  ::close(fd_);
}

bool FolderLock::acquire(const fs::path& dir, std::string& problem) {
  file_ = dir / kLockFile;
  fd_ = ::open(file_.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    problem = "cannot create the lock file " + file_.string();
    return false;
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(file_);
    std::string pid;
    std::getline(in, pid);
    ::close(fd_);
    fd_ = -1;
    problem = "output folder " + dir.string() + " is in use by another periporo run" +
              (pid.empty() ? "" : " (process " + pid + ")") + ": wait for it, or choose another folder with -o";
    return false;
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) < 0) {
  }  // the pid is only for the message above
  return true;
}

namespace {

std::set<std::string> recorded_files(const fs::path& dir) {
  std::set<std::string> names;
  std::ifstream in(dir / kManifestFile);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.find('/') == std::string::npos && line != "." && line != "..") names.insert(line);
  return names;
}

bool holds_other_than_lock(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != kLockFile) return true;
  return false;
}

}  // namespace

bool prepare_output_directory(const fs::path& dir, bool overwrite, const std::vector<std::string>& files,
                              FolderLock& lock, std::string& problem) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    problem = "output path " + dir.string() + " exists and is not a folder";
    return false;
  }
  const bool existed = fs::exists(dir, ec);
  if (existed && holds_other_than_lock(dir)) {
    if (!overwrite) {
      problem = "output folder " + dir.string() +
                " already holds files (of an earlier run?); choose another with -o, or pass "
                "--overwrite to delete the earlier run's files first";
      return false;
    }
    // --overwrite deletes only what is recognisably an earlier run's folder, never, say,
    // a home directory named by mistake.
    if (!fs::exists(dir / "run_info.txt")) {
      problem = "output folder " + dir.string() +
                " holds files but is not a periporo output folder (no run_info.txt): refusing to "
                "delete its contents; choose another folder with -o";
      return false;
    }
  }
  fs::create_directories(dir, ec);
  if (ec) {
    problem = "cannot create output folder " + dir.string() + ": " + ec.message();
    return false;
  }
  if (!lock.acquire(dir, problem)) return false;  // before anything is removed
  if (!existed || !overwrite) return true;
  std::set<std::string> names = recorded_files(dir);
  names.insert(files.begin(), files.end());
  names.insert(kManifestFile);
  for (const auto& name : names) {
    fs::remove_all(dir / name, ec);
    fs::remove(dir / (name + ".tmp"), ec);
  }
  std::vector<std::string> kept;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != kLockFile) kept.push_back(entry.path().filename().string());
  if (!kept.empty()) {
    std::sort(kept.begin(), kept.end());
    std::string list;
    for (const auto& k : kept) list += (list.empty() ? "" : ", ") + k;
    std::cerr << "periporo: note: --overwrite kept " << kept.size() << " file(s) that no run wrote in "
              << dir.string() << ": " << list << "\n";
  }
  return true;
}

void write_manifest(const fs::path& dir, const std::vector<std::string>& files) {
  std::ofstream out(dir / kManifestFile);
  for (const auto& f : files) out << f << "\n";
}

}  // namespace periporo::app
