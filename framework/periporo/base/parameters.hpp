// Parameter schemas: one declaration per component serves three purposes, the
// validation of the scene (unknown, missing, mistyped or out-of-range attributes are
// errors with file and line), the `periporo list` listing, and docs/xml-reference.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "periporo/base/error.hpp"

namespace periporo {

enum class ParameterType { real, integer, boolean, string, choice, real_list, real_or_auto };

std::string to_string(ParameterType type);

class ParameterSpec {
 public:
  ParameterSpec(std::string name, ParameterType type, std::string unit, std::string doc);

  // Chainable refinements used by component schemas.
  ParameterSpec& default_value(std::string text);  // optional, with this default
  ParameterSpec& optional();                       // optional, no default (absent is allowed)
  ParameterSpec& positive();                       // > 0
  ParameterSpec& non_negative();                   // >= 0
  ParameterSpec& at_least(double lower);           // >= lower
  ParameterSpec& greater_than(double lower);       // > lower
  ParameterSpec& at_most(double upper);            // <= upper
  ParameterSpec& less_than(double upper);          // < upper
  ParameterSpec& choices(std::vector<std::string> names);
  ParameterSpec& length_is_dimension();            // a list with one entry per dimension

  const std::string& name() const { return name_; }
  ParameterType type() const { return type_; }
  const std::string& unit() const { return unit_; }
  const std::string& doc() const { return doc_; }
  bool required() const { return required_; }
  const std::optional<std::string>& default_text() const { return default_; }
  const std::vector<std::string>& choice_names() const { return choices_; }
  bool per_dimension() const { return per_dimension_; }
  std::string range_text() const;  // "> 0", "[0, 1]", "" when unbounded

  // Checks one number against the range; returns an empty string or the complaint.
  std::string check_range(double value) const;

 private:
  std::string name_;
  ParameterType type_;
  std::string unit_;
  std::string doc_;
  bool required_ = true;
  std::optional<std::string> default_;
  std::optional<double> lower_, upper_;
  bool lower_open_ = false, upper_open_ = false;
  std::vector<std::string> choices_;
  bool per_dimension_ = false;
};

class ParameterSchema {
 public:
  ParameterSpec& real(const std::string& name, const std::string& unit, const std::string& doc);
  ParameterSpec& integer(const std::string& name, const std::string& doc);
  ParameterSpec& boolean(const std::string& name, const std::string& doc);
  ParameterSpec& string(const std::string& name, const std::string& doc);
  ParameterSpec& choice(const std::string& name, std::vector<std::string> names,
                        const std::string& doc);
  ParameterSpec& real_list(const std::string& name, const std::string& unit,
                           const std::string& doc);
  ParameterSpec& real_or_auto(const std::string& name, const std::string& unit,
                              const std::string& doc);
  // Appends every spec of another schema (used for parameters common to a family).
  void merge(const ParameterSchema& other);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const ParameterSpec* find(const std::string& name) const;

 private:
  ParameterSpec& add(ParameterSpec spec);
  std::vector<ParameterSpec> specs_;
};

// The validated values of one scene element. Accessors never fall back silently: asking
// for a parameter that the schema does not declare is a programming error.
class Parameters {
 public:
  using Value = std::variant<double, long, bool, std::string, std::vector<double>>;

  Parameters() = default;
  Parameters(SourceLocation where, std::map<std::string, Value> values);

  bool has(const std::string& name) const;
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& real_list(const std::string& name) const;
  bool is_auto(const std::string& name) const;  // a real_or_auto parameter set to "auto"

  const SourceLocation& where() const { return where_; }
  // Throws an InputError located at this element, naming the attribute.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  const Value& value(const std::string& name) const;
  SourceLocation where_;
  std::map<std::string, Value> values_;
};

// Validates raw attribute text against a schema. `dimension` (2 or 3) checks the length
// of per-dimension lists; `ignored` names attributes the caller handles itself (type, name).
Parameters validate_parameters(const ParameterSchema& schema,
                               const std::map<std::string, std::string>& attributes,
                               const SourceLocation& where, int dimension,
                               const std::vector<std::string>& ignored = {});

// Closest name by edit distance, for "did you mean" hints; empty if none is close.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace periporo
