#include "periporo/base/error.hpp"

#include <sstream>

namespace periporo {

std::string SourceLocation::describe() const {
  std::ostringstream s;
  s << (file.empty() ? std::string("<scene>") : file);
  if (line > 0) s << ':' << line;
  if (!element.empty()) s << ": <" << element << '>';
  return s.str();
}

InputError::InputError(const SourceLocation& where, const std::string& what)
    : std::runtime_error(where.describe() + ": " + what), where_(where) {}

InputError::InputError(const std::string& what) : std::runtime_error(what) {}

}  // namespace periporo
