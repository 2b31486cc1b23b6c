// Error types. Bad input (exit code 2) and a failed run (exit code 1) are distinct, and
// an input error always knows where in the scene it comes from.
#pragma once

#include <stdexcept>
#include <string>

namespace periporo {

// Where a value came from: a scene file, line and element, or the command line.
struct SourceLocation {
  std::string file;     // scene file path, or "<command line>"
  int line = 0;         // 1-based; 0 when unknown
  std::string element;  // XML element name, e.g. "material"

  std::string describe() const;  // "scene.xml:12: <material>"
};

// The scene (or the command line) asks for something invalid. Exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& what);
  explicit InputError(const std::string& what);
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// The run itself failed (instability, I/O failure while writing results). Exit code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace periporo
