#pragma once
// Declaration of every case-file parameter: key, type, default, unit, allowed
// values and documentation. The schema validates case files (see case_file.hpp),
// supplies defaults and generates the Markdown parameter reference.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gs::config {

enum class Type {
  Real,
  Integer,
  Boolean,
  String,
  Points /* array of [x, z] pairs of reals */,
  RealArray,
  Tables /* array of tables, each checked against the parameter's fields */
};

using Point = std::array<double, 2>;  // [x, z]

// Alternatives in the order of Type: Real, Integer, Boolean, String, Points, RealArray (the tables of
// a Tables parameter are held apart, as config::Table).
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<Point>, std::vector<double>>;

// Numeric bounds for Real / Integer values and RealArray elements; no bound = unbounded.
// Range{}.above(0).at_most(1) reads "0 < value <= 1" and, unlike partial
// designated initializers, does not trip -Wmissing-field-initializers.
struct Range {
  std::optional<double> min, max;
  bool min_inclusive = true, max_inclusive = true;

  constexpr Range at_least(double v) const { return with_min(v, true); }
  constexpr Range above(double v) const { return with_min(v, false); }
  constexpr Range at_most(double v) const { return with_max(v, true); }
  constexpr Range below(double v) const { return with_max(v, false); }

 private:
  constexpr Range with_min(double v, bool inclusive) const {
    Range r = *this;
    r.min = v;
    r.min_inclusive = inclusive;
    return r;
  }
  constexpr Range with_max(double v, bool inclusive) const {
    Range r = *this;
    r.max = v;
    r.max_inclusive = inclusive;
    return r;
  }
};

// The parameter applies only when the String parameter `key` has one of `values`.
struct Condition {
  std::string key;
  std::vector<std::string> values;
};

struct ParamSpec {
  std::string key;  // "section.name"; sections are one level deep
  Type type = Type::Real;
  std::optional<Value> default_value;  // none = required (when its condition holds)
  std::string unit;                    // "m", "s", "kg/m^3", "-" for dimensionless, "" for strings/bools
  std::string doc;                     // one line
  Range range;                         // numeric ranges
  std::vector<std::string> allowed;    // String: allowed values (empty = any)
  std::optional<Condition> condition;
  // Its default stands for "derived when not given" (the set-up checks CaseFile::given): a resolved
  // listing leaves it out unless given, so that reading the listing back derives it again.
  bool derived_when_absent = false;
  // Tables: the keys each table may hold, named without a section; a field's condition names another
  // field of the same table, declared before it. A Tables parameter defaults to no tables.
  std::vector<ParamSpec> fields;

  // Makes the parameter conditional; the condition key must be a String
  // parameter declared earlier. Returns *this for chaining.
  ParamSpec& when(std::string key, std::vector<std::string> values);
  ParamSpec& derived() {
    derived_when_absent = true;
    return *this;
  }

  std::string_view section() const;  // "numerics" for "numerics.cfl"
  std::string_view name() const;     // "cfl" for "numerics.cfl"
};

class Schema {
 public:
  // Builders: each declares one parameter (a duplicate or malformed key is a
  // std::logic_error) and returns it so callers can chain .when(...).
  // References stay valid while more parameters are added.
  ParamSpec& real(std::string key, std::optional<double> def, std::string unit, std::string doc, Range r = {});
  ParamSpec& integer(std::string key, std::optional<std::int64_t> def, std::string unit, std::string doc, Range r = {});
  ParamSpec& boolean(std::string key, bool def, std::string doc);
  ParamSpec& string(std::string key, std::optional<std::string> def, std::vector<std::string> allowed, std::string doc);
  ParamSpec& points(std::string key, std::string unit, std::string doc);  // default: empty list
  ParamSpec& real_array(std::string key, std::optional<std::vector<double>> def, std::string unit, std::string doc,
                        Range r = {});
  ParamSpec& tables(std::string key, std::string doc, std::vector<ParamSpec> fields);

  void section_doc(std::string section, std::string doc);  // paragraph shown above the section's table
  // A section of a part this build leaves out (a scheme not compiled in): a case file may hold it, and
  // its keys are passed over unread, so that the same case files serve every build.
  void absent_section(std::string section);
  bool is_absent_section(std::string_view section) const;

  const ParamSpec* find(std::string_view key) const;
  const std::deque<ParamSpec>& params() const { return params_; }         // in declaration order
  const std::vector<std::string>& sections() const { return sections_; }  // in order of first mention
  bool has_section(std::string_view section) const;

  // Throws std::logic_error if the declarations contradict each other: a
  // condition on an unknown, later-declared or non-String key, condition values
  // outside the key's allowed list, or a default outside its range / allowed list.
  void verify() const;

  // One "## [section]" heading per section, its paragraph, then a table:
  // key | type | default | unit | allowed / range | applies when | description
  std::string markdown() const;

 private:
  ParamSpec& add(std::string key, Type type, std::string unit, std::string doc);
  void note_section(std::string_view section);

  std::deque<ParamSpec> params_;  // deque: references survive push_back
  std::map<std::string, std::size_t, std::less<>> index_;
  std::vector<std::string> sections_, absent_sections_;
  std::map<std::string, std::string, std::less<>> section_docs_;
};

// One field of the tables of a Tables parameter (Schema::tables); no default = required when it applies.
ParamSpec field(std::string name, Type type, std::optional<Value> def, std::string unit, std::string doc, Range r = {},
                std::vector<std::string> allowed = {});
const ParamSpec* find_field(const ParamSpec& tables, std::string_view name);

// Helpers shared by the schema and the case-file validator.
std::string_view type_name(Type type);         // "real", "integer", ... as shown in the docs
std::string toml_literal(const Value& value);  // the value in TOML syntax, e.g. 0.5, "dam_break", [[0.0, 1.0]]
std::string format_number(double x);           // shortest round-trip form: 0.5, 2, 1e-06
bool in_range(const Range& range, double x);
std::string describe(const Range& range);                         // "0 < value <= 1"; "" when unbounded
std::string quoted_list(const std::vector<std::string>& values);  // "'a', 'b', 'c'"

}  // namespace gs::config
