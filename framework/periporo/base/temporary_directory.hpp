// A fresh, uniquely named directory under the system temporary folder, removed with its
// contents when the object goes out of scope. Concurrent processes never share one.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "periporo/base/error.hpp"

namespace periporo {

class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) throw RunError("cannot create a temporary directory " + pattern);
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace periporo
