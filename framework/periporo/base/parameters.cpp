#include "periporo/base/parameters.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace periporo {

std::string to_string(ParameterType type) {
  switch (type) {
    case ParameterType::real: return "real";
    case ParameterType::integer: return "integer";
    case ParameterType::boolean: return "boolean";
    case ParameterType::string: return "string";
    case ParameterType::choice: return "choice";
    case ParameterType::real_list: return "real list";
    case ParameterType::real_or_auto: return "real or auto";
  }
  return "?";
}

ParameterSpec::ParameterSpec(std::string name, ParameterType type, std::string unit,
                             std::string doc)
    : name_(std::move(name)), type_(type), unit_(std::move(unit)), doc_(std::move(doc)) {}

ParameterSpec& ParameterSpec::default_value(std::string text) {
  required_ = false;
  default_ = std::move(text);
  return *this;
}
ParameterSpec& ParameterSpec::optional() {
  required_ = false;
  return *this;
}
ParameterSpec& ParameterSpec::positive() { return greater_than(0.0); }
ParameterSpec& ParameterSpec::non_negative() { return at_least(0.0); }
ParameterSpec& ParameterSpec::at_least(double lower) {
  lower_ = lower;
  lower_open_ = false;
  return *this;
}
ParameterSpec& ParameterSpec::greater_than(double lower) {
  lower_ = lower;
  lower_open_ = true;
  return *this;
}
ParameterSpec& ParameterSpec::at_most(double upper) {
  upper_ = upper;
  upper_open_ = false;
  return *this;
}
ParameterSpec& ParameterSpec::less_than(double upper) {
  upper_ = upper;
  upper_open_ = true;
  return *this;
}
ParameterSpec& ParameterSpec::choices(std::vector<std::string> names) {
  choices_ = std::move(names);
  return *this;
}
ParameterSpec& ParameterSpec::length_is_dimension() {
  per_dimension_ = true;
  return *this;
}

namespace {
std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::string ParameterSpec::range_text() const {
  if (lower_ && upper_) {
    return std::string(lower_open_ ? "(" : "[") + number_text(*lower_) + ", " +
           number_text(*upper_) + (upper_open_ ? ")" : "]");
  }
  if (lower_) return std::string(lower_open_ ? "> " : ">= ") + number_text(*lower_);
  if (upper_) return std::string(upper_open_ ? "< " : "<= ") + number_text(*upper_);
  return "";
}

std::string ParameterSpec::check_range(double value) const {
  if (!std::isfinite(value)) return "is not a finite number";
  const bool low_bad = lower_ && (lower_open_ ? !(value > *lower_) : !(value >= *lower_));
  const bool high_bad = upper_ && (upper_open_ ? !(value < *upper_) : !(value <= *upper_));
  if (low_bad || high_bad) return "is out of range: expected " + range_text();
  return "";
}

ParameterSpec& ParameterSchema::add(ParameterSpec spec) {
  specs_.push_back(std::move(spec));
  return specs_.back();
}
ParameterSpec& ParameterSchema::real(const std::string& name, const std::string& unit,
                                     const std::string& doc) {
  return add({name, ParameterType::real, unit, doc});
}
ParameterSpec& ParameterSchema::integer(const std::string& name, const std::string& doc) {
  return add({name, ParameterType::integer, "", doc});
}
ParameterSpec& ParameterSchema::boolean(const std::string& name, const std::string& doc) {
  return add({name, ParameterType::boolean, "", doc});
}
ParameterSpec& ParameterSchema::string(const std::string& name, const std::string& doc) {
  return add({name, ParameterType::string, "", doc});
}
ParameterSpec& ParameterSchema::choice(const std::string& name, std::vector<std::string> names,
                                       const std::string& doc) {
  return add({name, ParameterType::choice, "", doc}).choices(std::move(names));
}
ParameterSpec& ParameterSchema::real_list(const std::string& name, const std::string& unit,
                                          const std::string& doc) {
  return add({name, ParameterType::real_list, unit, doc});
}
ParameterSpec& ParameterSchema::real_or_auto(const std::string& name, const std::string& unit,
                                             const std::string& doc) {
  return add({name, ParameterType::real_or_auto, unit, doc});
}
// A parameter of `other` with the name of one already here replaces it (a component's own
// `region`, say, with its default, over the interface's required one).
void ParameterSchema::merge(const ParameterSchema& other) {
  for (const auto& s : other.specs_) {
    auto same = std::find_if(specs_.begin(), specs_.end(), [&](const ParameterSpec& t) { return t.name() == s.name(); });
    if (same != specs_.end()) *same = s;
    else specs_.push_back(s);
  }
}
const ParameterSpec* ParameterSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name() == name) return &s;
  return nullptr;
}

Parameters::Parameters(SourceLocation where, std::map<std::string, Value> values)
    : where_(std::move(where)), values_(std::move(values)) {}

bool Parameters::has(const std::string& name) const { return values_.count(name) > 0; }

const Parameters::Value& Parameters::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error("parameter '" + name + "' requested but not set at " +
                           where_.describe());
  return it->second;
}
double Parameters::real(const std::string& name) const { return std::get<double>(value(name)); }
long Parameters::integer(const std::string& name) const { return std::get<long>(value(name)); }
bool Parameters::boolean(const std::string& name) const { return std::get<bool>(value(name)); }
const std::string& Parameters::string(const std::string& name) const {
  return std::get<std::string>(value(name));
}
const std::vector<double>& Parameters::real_list(const std::string& name) const {
  return std::get<std::vector<double>>(value(name));
}
bool Parameters::is_auto(const std::string& name) const {
  const auto* s = std::get_if<std::string>(&value(name));
  return s != nullptr && *s == "auto";
}
void Parameters::fail(const std::string& name, const std::string& message) const {
  throw InputError(where_, "attribute '" + name + "': " + message);
}

namespace {

bool parse_real(const std::string& text, double& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(*begin))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(end[-1]))) --end;
  if (begin == end) return false;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

bool parse_integer(const std::string& text, long& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && begin != end;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ';') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

class Validator {
 public:
  Validator(const ParameterSpec& spec, const SourceLocation& where, int dimension)
      : spec_(spec), where_(where), dimension_(dimension) {}

  Parameters::Value convert(const std::string& text) const {
    switch (spec_.type()) {
      case ParameterType::real: return to_real(text);
      case ParameterType::real_or_auto:
        if (text == "auto") return std::string("auto");
        return to_real(text);
      case ParameterType::integer: return to_integer(text);
      case ParameterType::boolean: return to_boolean(text);
      case ParameterType::string:
        if (text.empty()) fail("must not be empty");
        return text;
      case ParameterType::choice: return to_choice(text);
      case ParameterType::real_list: return to_list(text);
    }
    fail("has an unsupported type");
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(where_, "attribute '" + spec_.name() + "' " + message);
  }
  double checked(double v) const {
    const std::string problem = spec_.check_range(v);
    const std::string unit = spec_.unit().empty() ? "" : " " + spec_.unit();
    if (!std::isfinite(v)) fail("= " + number_text(v) + " " + problem);  // (no unit after "number")
    if (!problem.empty()) fail("= " + number_text(v) + " " + problem + unit);
    return v;
  }
  double to_real(const std::string& text) const {
    double v = 0;
    if (!parse_real(text, v))
      fail("= \"" + text + "\" is not a number" +
           (spec_.type() == ParameterType::real_or_auto ? " or 'auto'" : ""));
    return checked(v);
  }
  long to_integer(const std::string& text) const {
    long v = 0;
    if (!parse_integer(text, v)) fail("= \"" + text + "\" is not an integer");
    checked(static_cast<double>(v));
    return v;
  }
  bool to_boolean(const std::string& text) const {
    if (text == "true" || text == "1" || text == "yes") return true;
    if (text == "false" || text == "0" || text == "no") return false;
    fail("= \"" + text + "\" is not a boolean (true or false)");
  }
  std::string to_choice(const std::string& text) const {
    const auto& names = spec_.choice_names();
    if (std::find(names.begin(), names.end(), text) != names.end()) return text;
    const std::string hint = closest_name(text, names);
    fail("= \"" + text + "\" is not one of: " + join(names) +
         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  std::vector<double> to_list(const std::string& text) const {
    std::vector<double> values;
    for (const auto& word : split_words(text)) {
      double v = 0;
      if (!parse_real(word, v)) fail("= \"" + text + "\": \"" + word + "\" is not a number");
      values.push_back(checked(v));
    }
    if (values.empty()) fail("must list at least one number");
    if (spec_.per_dimension() && static_cast<int>(values.size()) != dimension_)
      fail("= \"" + text + "\" must have " + std::to_string(dimension_) +
           " components (one per dimension)");
    return values;
  }

  const ParameterSpec& spec_;
  const SourceLocation& where_;
  int dimension_;
};

}  // namespace

Parameters validate_parameters(const ParameterSchema& schema,
                               const std::map<std::string, std::string>& attributes,
                               const SourceLocation& where, int dimension,
                               const std::vector<std::string>& ignored) {
  std::vector<std::string> known;
  for (const auto& s : schema.specs()) known.push_back(s.name());
  for (const auto& [name, text] : attributes) {
    if (std::find(ignored.begin(), ignored.end(), name) != ignored.end()) continue;
    if (schema.find(name) == nullptr) {
      const std::string hint = closest_name(name, known);
      throw InputError(where, "unknown attribute '" + name + "'" +
                                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                  "; expected one of: " + (known.empty() ? "(none)" : join(known)));
    }
  }
  std::map<std::string, Parameters::Value> values;
  for (const auto& spec : schema.specs()) {
    auto it = attributes.find(spec.name());
    const Validator validator(spec, where, dimension);
    if (it != attributes.end()) {
      values.emplace(spec.name(), validator.convert(it->second));
    } else if (spec.default_text()) {
      values.emplace(spec.name(), validator.convert(*spec.default_text()));
    } else if (spec.required()) {
      std::string what = "missing required attribute '" + spec.name() + "' (" +
                         to_string(spec.type()) +
                         (spec.unit().empty() ? "" : ", " + spec.unit()) + "): " + spec.doc();
      throw InputError(where, what);
    }
  }
  return Parameters(where, std::move(values));
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace periporo
