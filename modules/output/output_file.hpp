// Writing output files so that a failure stops the run with one clear line and an
// interrupted write never destroys what was there.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>

#include "periporo/base/error.hpp"

namespace periporo {

// "could not write PATH: No space left on device" (the reason from errno when it has one).
[[noreturn]] inline void throw_write_error(const std::filesystem::path& path, int error = errno) {
  throw RunError("could not write " + path.string() + (error != 0 ? std::string(": ") + std::strerror(error) : ""));
}

// Writes `path` through a temporary beside it that is renamed over it only once complete:
// readers (ParaView, a restart) see the old file or the new one, never a part.
inline void write_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw_write_error(tmp);
    fill(out);
    out.close();
    if (out.fail()) {
      const int error = errno;
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw_write_error(path, error);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw RunError("could not replace " + path.string() + ": " + ec.message());
}

}  // namespace periporo
