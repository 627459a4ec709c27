#include "config/case_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "config/suggest.hpp"

namespace gs::config {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

bool contains(const std::vector<std::string>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// Reads a case file into text; returns why it cannot when it is not a regular file (a device such as
// /dev/zero, a pipe, a folder) of at most max_case_file_bytes, or cannot be read.
std::optional<std::string> read_case_text(const std::filesystem::path& path, std::string& text) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) return "no such file";
  switch (status.type()) {
    case fs::file_type::regular:
      break;
    case fs::file_type::directory:
      return "it is a folder, not a file";
    case fs::file_type::fifo:
      return "it is a pipe, not a regular file";
    case fs::file_type::character:
    case fs::file_type::block:
      return "it is a device, not a regular file";
    default:
      return "it is not a regular file";
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return error.message();
  if (size > max_case_file_bytes)
    return fmt::format("it has {} bytes, more than the {} a case file may have", size, max_case_file_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) return "it cannot be opened";
  std::ostringstream all;
  all << in.rdbuf();
  text = all.str();
  if (text.size() > max_case_file_bytes)  // grown since it was looked at
    return fmt::format("it has more than the {} bytes a case file may have", max_case_file_bytes);
  return std::nullopt;
}

std::string_view node_kind(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a real number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string_view expected_kind(Type type) {
  switch (type) {
    case Type::Real:
      return "a real number";
    case Type::Integer:
      return "an integer";
    case Type::Boolean:
      return "a boolean";
    case Type::String:
      return "a string";
    case Type::Points:
      return "a list of [x, z] points";
    case Type::RealArray:
      return "an array of real numbers";
    case Type::Tables:
      return "an array of tables";
  }
  return "?";
}

std::optional<double> as_number(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::string condition_text(const Condition& c) {
  if (c.values.size() == 1) return fmt::format("{} is '{}'", c.key, c.values.front());
  return fmt::format("{} is one of {}", c.key, quoted_list(c.values));
}

// ---------------------------------------------------------------- value conversion

// Where values come from: the case file (diagnostics carry node positions) or
// one override (diagnostics carry no position).
struct Origin {
  std::string source;
  bool has_positions = true;
};

Diagnostic diagnostic_at(const Origin& origin, const toml::source_region& where, std::string key, std::string message) {
  Diagnostic d{origin.source, 0, 0, std::move(key), std::move(message)};
  if (origin.has_positions) {
    d.line = static_cast<int>(where.begin.line);
    d.column = static_cast<int>(where.begin.column);
  }
  return d;
}

// Checks one TOML node against one ParamSpec and converts it to a Value,
// reporting every problem found in it.
class Converter {
 public:
  Converter(const ParamSpec& spec, const Origin& origin, std::vector<Diagnostic>& diags)
      : spec_(spec), origin_(origin), diags_(diags) {}

  std::optional<Value> convert(const toml::node& node) {
    switch (spec_.type) {
      case Type::Real:
        return to_real(node);
      case Type::Integer:
        return to_integer(node);
      case Type::Boolean:
        return to_boolean(node);
      case Type::String:
        return to_string(node);
      case Type::Points:
        return to_points(node);
      case Type::RealArray:
        return to_real_array(node);
      case Type::Tables:
        break;  // Loader::accept_tables
    }
    return std::nullopt;
  }

 private:
  void error(const toml::node& node, std::string message) {
    diags_.push_back(diagnostic_at(origin_, node.source(), spec_.key, std::move(message)));
  }

  std::nullopt_t type_error(const toml::node& node) {
    error(node, fmt::format("expected {}, got {}", expected_kind(spec_.type), node_kind(node)));
    return std::nullopt;
  }

  // Rejects NaN, infinities and values outside the spec's range; prefix locates array elements.
  bool check_real(const toml::node& node, double x, std::string_view prefix) {
    if (!std::isfinite(x)) {
      error(node, fmt::format("{}value {} is not allowed: a finite number is needed", prefix, format_number(x)));
      return false;
    }
    return check_range(node, x, format_number(x), prefix);
  }

  bool check_range(const toml::node& node, double x, std::string_view shown, std::string_view prefix) {
    if (in_range(spec_.range, x)) return true;
    error(node, fmt::format("{}value {} is out of range; allowed: {}", prefix, shown, describe(spec_.range)));
    return false;
  }

  std::optional<Value> to_real(const toml::node& node) {
    const auto x = as_number(node);
    if (!x) return type_error(node);
    if (!check_real(node, *x, "")) return std::nullopt;
    return Value(*x);
  }

  std::optional<Value> to_integer(const toml::node& node) {
    const auto* i = node.as_integer();
    if (!i) return type_error(node);
    if (!check_range(node, static_cast<double>(i->get()), std::to_string(i->get()), "")) return std::nullopt;
    return Value(i->get());
  }

  std::optional<Value> to_boolean(const toml::node& node) {
    const auto* b = node.as_boolean();
    if (!b) return type_error(node);
    return Value(b->get());
  }

  std::optional<Value> to_string(const toml::node& node) {
    const auto* s = node.as_string();
    if (!s) return type_error(node);
    if (!spec_.allowed.empty() && !contains(spec_.allowed, s->get())) {
      error(node, fmt::format("'{}' is not allowed; allowed: {}", s->get(), quoted_list(spec_.allowed)));
      return std::nullopt;
    }
    return Value(s->get());
  }

  std::optional<Value> to_points(const toml::node& node) {
    const auto* array = node.as_array();
    if (!array) return type_error(node);
    std::vector<Point> points;
    bool ok = true;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const auto point = to_point((*array)[i], i + 1);
      ok = ok && point.has_value();
      if (point) points.push_back(*point);
    }
    if (!ok) return std::nullopt;
    return Value(std::move(points));
  }

  std::optional<Point> to_point(const toml::node& node, std::size_t number) {
    const auto* pair = node.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_number() || !(*pair)[1].is_number()) {
      error(node, fmt::format("point {} must be a pair of numbers [x, z], got {}", number, node_kind(node)));
      return std::nullopt;
    }
    const Point point{*as_number((*pair)[0]), *as_number((*pair)[1])};
    const std::string prefix = fmt::format("point {}: ", number);
    if (!check_real(node, point[0], prefix) || !check_real(node, point[1], prefix)) return std::nullopt;
    return point;
  }

  std::optional<Value> to_real_array(const toml::node& node) {
    const auto* array = node.as_array();
    if (!array) return type_error(node);
    std::vector<double> values;
    bool ok = true;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = (*array)[i];
      const std::string prefix = fmt::format("element {}: ", i + 1);
      const auto x = as_number(element);
      if (!x) error(element, fmt::format("{}expected a real number, got {}", prefix, node_kind(element)));
      ok = x && check_real(element, *x, prefix) && ok;
      if (x) values.push_back(*x);
    }
    if (!ok) return std::nullopt;
    return Value(std::move(values));
  }

  const ParamSpec& spec_;
  const Origin& origin_;
  std::vector<Diagnostic>& diags_;
};

}  // namespace

// Fills a Table from one TOML table against the fields of its parameter, reporting every problem.
struct TableBuilder {
  static std::optional<Table> build(const ParamSpec& spec, const toml::node& node, std::size_t number,
                                    const Origin& origin, std::vector<Diagnostic>& diags);
};

std::optional<Table> TableBuilder::build(const ParamSpec& spec, const toml::node& node, std::size_t number,
                                         const Origin& origin, std::vector<Diagnostic>& diags) {
  Table t;
  t.number = number;
  t.name = fmt::format("{}[{}]", spec.key, number);
  t.at_ = diagnostic_at(origin, node.source(), t.name, "");
  const auto* table = node.as_table();
  if (!table) {
    diags.push_back(
        diagnostic_at(origin, node.source(), t.name, fmt::format("expected a table, got {}", node_kind(node))));
    return std::nullopt;
  }
  const std::size_t errors = diags.size();
  std::map<std::string, Value, std::less<>> given;
  std::vector<std::string> names;
  for (const ParamSpec& f : spec.fields) names.push_back(f.key);
  for (auto&& [key, value] : *table) {
    const std::string name(key.str()), full = t.name + "." + name;
    const ParamSpec* f = find_field(spec, name);
    if (!f) {
      std::string message = "unknown key";
      if (const auto i = closest(name, names)) message += fmt::format("; did you mean '{}'?", names[*i]);
      diags.push_back(diagnostic_at(origin, key.source(), full, message + "; allowed keys: " + quoted_list(names)));
      continue;
    }
    ParamSpec named = *f;
    named.key = full;
    if (auto v = Converter(named, origin, diags).convert(value)) given.emplace(name, std::move(*v));
    t.given_.emplace(name, diagnostic_at(origin, key.source(), full, ""));
  }
  if (diags.size() > errors) return std::nullopt;
  for (const ParamSpec& f : spec.fields) {
    bool applies = true;
    if (f.condition) {
      const auto on = t.values_.find(f.condition->key);
      applies = on != t.values_.end() && contains(f.condition->values, std::get<std::string>(on->second));
      if (!applies && given.contains(f.key)) {
        Diagnostic d = t.given_.at(f.key);
        d.message = on == t.values_.end()
                        ? fmt::format("not used because {} is not given (it applies when {})", f.condition->key,
                                      condition_text(*f.condition))
                        : fmt::format("not used when {} = '{}' (it applies when {})", f.condition->key,
                                      std::get<std::string>(on->second), condition_text(*f.condition));
        diags.push_back(std::move(d));
      }
    }
    if (!applies) continue;
    if (const auto g = given.find(f.key); g != given.end()) {
      t.values_.emplace(f.key, g->second);
    } else if (f.default_value) {
      t.values_.emplace(f.key, *f.default_value);
    } else {
      Diagnostic d = t.at_;
      d.key = t.name + "." + f.key;
      d.message = "required key missing";
      if (f.condition) d.message += fmt::format(" (needed when {})", condition_text(*f.condition));
      diags.push_back(std::move(d));
    }
  }
  if (diags.size() > errors) return std::nullopt;
  return t;
}

namespace {

// ---------------------------------------------------------------- the loader

struct Resolved {
  std::map<std::string, Value, std::less<>> values;
  std::map<std::string, Diagnostic, std::less<>> given;  // where each given key was set
  std::map<std::string, std::vector<Table>, std::less<>> tables;
};

// Whether a parameter's condition holds; unknown when it hinges on a value
// that is missing or was rejected (no follow-on errors are reported then).
enum class Applicability { Applies, Inactive, Unknown };

// Collects the values given in the file and the overrides, then resolves them
// against the schema. Every problem goes into diags.
class Loader {
 public:
  Loader(const Schema& schema, std::string source) : schema_(schema), file_{std::move(source), true} {}

  void read_file(std::string_view text);
  void apply_override(const std::string& override_text);
  Resolved resolve();

  std::vector<Diagnostic> diags;
  std::vector<std::pair<std::string, std::string>> included_text;  // (file, text) of every include, in order

 private:
  struct Given {
    Value value;
    Diagnostic where;           // source and position of the key, for "not used" errors
    std::vector<Table> tables;  // of a Tables parameter
  };

  void read_top_level(const toml::key& key, const toml::node& node);
  void read_include(const toml::node& node);
  void read_entry(const std::string& section, const toml::key& key, const toml::node& node);
  void accept(const ParamSpec& spec, const toml::node& node, const Origin& origin, Diagnostic where);
  std::optional<std::vector<Table>> convert_tables(const ParamSpec& spec, const toml::node& node, const Origin& origin);
  Applicability applicability(const ParamSpec& spec, const std::map<std::string, Applicability>& state,
                              const Resolved& resolved) const;
  std::string unknown_key_message(std::string_view key) const;
  std::string unknown_section_message(std::string_view section) const;
  std::string top_level_message(std::string_view key) const;
  std::string not_used_message(const ParamSpec& spec, const Resolved& resolved) const;

  const Schema& schema_;
  Origin file_;
  bool syntax_ok_ = true;
  std::map<std::string, Given, std::less<>> given_;
  std::set<std::string, std::less<>> rejected_;  // keys whose given value had errors
  std::vector<std::string> including_;           // the files whose include is being read
};

void Loader::read_file(std::string_view text) {
  toml::table root;
  try {
    root = toml::parse(text, file_.source);
  } catch (const toml::parse_error& e) {
    diags.push_back(diagnostic_at(file_, e.source(), "", std::string(e.description())));
    syntax_ok_ = false;
    return;
  }
  if (const toml::node* inc = root.get("include")) read_include(*inc);
  for (auto&& [key, node] : root)
    if (key.str() != "include") read_top_level(key, node);
}

// `include = "FILE"` reads FILE (relative to the including file) first, so that the including file's
// values replace the included ones; includes nest, and a cycle is an error.
void Loader::read_include(const toml::node& node) {
  const auto* path_text = node.as_string();
  if (!path_text) {
    diags.push_back(diagnostic_at(file_, node.source(), "include", "expected the path of a case file, a string"));
    return;
  }
  const std::filesystem::path path = std::filesystem::path(file_.source).parent_path() / path_text->get();
  const std::string name = path.lexically_normal().string();
  if (std::find(including_.begin(), including_.end(), name) != including_.end()) {
    diags.push_back(diagnostic_at(file_, node.source(), "include", fmt::format("{} includes itself", name)));
    return;
  }
  if (including_.size() >= max_include_depth) {
    diags.push_back(diagnostic_at(file_, node.source(), "include",
                                  fmt::format("includes nest more than {} deep", max_include_depth)));
    return;
  }
  std::string text;
  if (const auto why = read_case_text(path, text)) {
    diags.push_back(diagnostic_at(
        file_, node.source(), "include",
        fmt::format("cannot read '{}', looked for as {}: {}; an include is relative to the file that includes it "
                    "({})",
                    path_text->get(), name, *why, file_.source)));
    return;
  }
  included_text.push_back({name, std::move(text)});
  const Origin outer = file_;
  file_ = {name, true};
  including_.push_back(outer.source);
  read_file(included_text.back().second);
  including_.pop_back();
  file_ = outer;
}

void Loader::read_top_level(const toml::key& key, const toml::node& node) {
  const std::string section(key.str());
  if (node.is_array_of_tables()) {
    diags.push_back(
        diagnostic_at(file_, key.source(), section, "arrays of tables are not supported; sections are one level deep"));
  } else if (!node.is_table()) {
    diags.push_back(diagnostic_at(file_, key.source(), section, top_level_message(section)));
  } else if (schema_.is_absent_section(section)) {
    return;  // the section of a part this build leaves out
  } else if (!schema_.has_section(section)) {
    diags.push_back(diagnostic_at(file_, key.source(), section, unknown_section_message(section)));
  } else {
    for (auto&& [entry_key, entry] : *node.as_table()) read_entry(section, entry_key, entry);
  }
}

void Loader::read_entry(const std::string& section, const toml::key& key, const toml::node& node) {
  const std::string full = section + "." + std::string(key.str());
  const ParamSpec* spec = schema_.find(full);
  if (spec && spec->type == Type::Tables) {
    accept(*spec, node, file_, diagnostic_at(file_, key.source(), full, ""));
  } else if (node.is_table() || node.is_array_of_tables()) {
    std::string message = "sections are one level deep";
    if (spec) {
      message = fmt::format("expected {}, got {}; {}", expected_kind(spec->type), node_kind(node), message);
    }
    diags.push_back(diagnostic_at(file_, key.source(), full, std::move(message)));
    rejected_.insert(full);
  } else if (!spec) {
    diags.push_back(diagnostic_at(file_, key.source(), full, unknown_key_message(full)));
  } else {
    accept(*spec, node, file_, diagnostic_at(file_, key.source(), full, ""));
  }
}

// Validates one given value; a valid one replaces any earlier value of the key.
void Loader::accept(const ParamSpec& spec, const toml::node& node, const Origin& origin, Diagnostic where) {
  if (spec.type == Type::Tables) {
    if (auto tables = convert_tables(spec, node, origin)) {
      given_.insert_or_assign(spec.key, Given{Value(false), std::move(where), std::move(*tables)});
      rejected_.erase(spec.key);
    } else {
      given_.erase(spec.key);
      rejected_.insert(spec.key);
    }
    return;
  }
  auto value = Converter(spec, origin, diags).convert(node);
  if (value) {
    given_.insert_or_assign(spec.key, Given{std::move(*value), std::move(where), {}});
    rejected_.erase(spec.key);
  } else {
    given_.erase(spec.key);
    rejected_.insert(spec.key);
  }
}

std::optional<std::vector<Table>> Loader::convert_tables(const ParamSpec& spec, const toml::node& node,
                                                         const Origin& origin) {
  const auto* array = node.as_array();
  if (!array) {
    diags.push_back(diagnostic_at(origin, node.source(), spec.key,
                                  fmt::format("expected an array of tables ([[{}]] headers or a list of inline "
                                              "tables), got {}",
                                              spec.key, node_kind(node))));
    return std::nullopt;
  }
  std::vector<Table> tables;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    auto t = TableBuilder::build(spec, (*array)[i], i + 1, origin, diags);
    ok = ok && t.has_value();
    if (t) tables.push_back(std::move(*t));
  }
  if (!ok) return std::nullopt;
  return tables;
}

void Loader::apply_override(const std::string& override_text) {
  const Origin origin{"--set " + override_text, false};
  const auto eq = override_text.find('=');
  if (eq == std::string::npos) {
    diags.push_back({origin.source, 0, 0, "", "expected KEY=VALUE"});
    return;
  }
  const std::string key = trim(std::string_view(override_text).substr(0, eq));
  const std::string value = trim(std::string_view(override_text).substr(eq + 1));
  const ParamSpec* spec = schema_.find(key);
  if (!spec) {
    diags.push_back({origin.source, 0, 0, key, unknown_key_message(key)});
    return;
  }
  const Diagnostic where{origin.source, 0, 0, key, ""};
  // The value in TOML syntax; anything else is taken as a bare string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed.clear();
  }
  if (parsed.size() == 1 && parsed.contains("v")) {
    accept(*spec, *parsed.get("v"), origin, where);
  } else {
    accept(*spec, toml::value<std::string>(value), origin, where);
  }
}

Applicability Loader::applicability(const ParamSpec& spec, const std::map<std::string, Applicability>& state,
                                    const Resolved& resolved) const {
  if (!spec.condition) return Applicability::Applies;
  const Condition& c = *spec.condition;
  const Applicability parent = state.at(c.key);  // declared earlier: Schema::verify()
  if (parent != Applicability::Applies) return parent;
  const auto it = resolved.values.find(c.key);
  if (it == resolved.values.end()) return Applicability::Unknown;
  return contains(c.values, std::get<std::string>(it->second)) ? Applicability::Applies : Applicability::Inactive;
}

Resolved Loader::resolve() {
  Resolved resolved;
  if (!syntax_ok_) return resolved;  // the file's contents are unknown
  std::map<std::string, Applicability> state;
  for (const ParamSpec& spec : schema_.params()) {
    const Applicability a = applicability(spec, state, resolved);
    state.emplace(spec.key, a);
    const auto given = given_.find(spec.key);
    if (a == Applicability::Inactive && given != given_.end()) {
      Diagnostic d = given->second.where;
      d.message = not_used_message(spec, resolved);
      diags.push_back(std::move(d));
    }
    if (a != Applicability::Applies || rejected_.contains(spec.key)) continue;
    if (spec.type == Type::Tables) {
      resolved.tables.emplace(spec.key, given != given_.end() ? given->second.tables : std::vector<Table>{});
      if (given != given_.end()) resolved.given.emplace(spec.key, given->second.where);
    } else if (given != given_.end()) {
      resolved.values.emplace(spec.key, given->second.value);
      resolved.given.emplace(spec.key, given->second.where);
    } else if (spec.default_value) {
      resolved.values.emplace(spec.key, *spec.default_value);
    } else {
      std::string message = "required key missing";
      if (spec.condition) message += fmt::format(" (needed when {})", condition_text(*spec.condition));
      diags.push_back({file_.source, 0, 0, spec.key, std::move(message)});
    }
  }
  return resolved;
}

// ---------------------------------------------------------------- messages

std::vector<std::string> section_keys(const Schema& schema, std::string_view section) {
  std::vector<std::string> names;
  for (const auto& p : schema.params()) {
    if (p.section() == section) names.emplace_back(p.name());
  }
  return names;
}

std::vector<std::string> all_keys(const Schema& schema) {
  std::vector<std::string> keys;
  for (const auto& p : schema.params()) keys.push_back(p.key);
  return keys;
}

std::string Loader::unknown_key_message(std::string_view key) const {
  const auto keys = all_keys(schema_);
  if (const auto i = closest(key, keys)) return fmt::format("unknown key; did you mean '{}'?", keys[*i]);
  const auto dot = key.find('.');
  if (dot == std::string_view::npos) {
    return fmt::format("unknown key; keys have the form 'section.name'; sections: {}", quoted_list(schema_.sections()));
  }
  const std::string_view section = key.substr(0, dot);
  if (schema_.has_section(section)) {
    return fmt::format("unknown key; allowed keys in [{}]: {}", section, quoted_list(section_keys(schema_, section)));
  }
  return fmt::format("unknown key; there is no section [{}]; sections: {}", section, quoted_list(schema_.sections()));
}

std::string Loader::unknown_section_message(std::string_view section) const {
  const auto& sections = schema_.sections();
  std::string message = "unknown section; ";
  if (const auto i = closest(section, sections)) message += fmt::format("did you mean [{}]? ", sections[*i]);
  return message + "sections: " + quoted_list(sections);
}

// A plain value outside any table: either a section written as a value, or a
// parameter missing its section.
std::string Loader::top_level_message(std::string_view key) const {
  if (schema_.has_section(key)) return fmt::format("'{}' is a section; write it as a [{}] table", key, key);
  std::vector<std::string> names;
  for (const auto& p : schema_.params()) names.emplace_back(p.name());
  std::string message = "unknown key; parameters belong in a [section]";
  if (const auto i = closest(key, names)) message += fmt::format("; did you mean '{}'?", schema_.params()[*i].key);
  return message;
}

std::string Loader::not_used_message(const ParamSpec& spec, const Resolved& resolved) const {
  const Condition& c = *spec.condition;
  const auto it = resolved.values.find(c.key);
  if (it == resolved.values.end()) {
    return fmt::format("not used because {} does not apply (it applies when {})", c.key, condition_text(c));
  }
  return fmt::format("not used when {} = '{}' (it applies when {})", c.key, std::get<std::string>(it->second),
                     condition_text(c));
}

// Positioned diagnostics first, in file order; then the others in the order found.
void sort_diagnostics(std::vector<Diagnostic>& diags) {
  std::stable_sort(diags.begin(), diags.end(), [](const Diagnostic& a, const Diagnostic& b) {
    const auto rank = [](const Diagnostic& d) { return std::tuple(d.line == 0, d.line, d.column); };
    return rank(a) < rank(b);
  });
}

std::string join_formatted(const std::vector<Diagnostic>& diags) {
  std::string out;
  for (const auto& d : diags) {
    if (!out.empty()) out += '\n';
    out += d.format();
  }
  return out;
}

std::string one_line(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------- Diagnostic, CaseError

std::string Diagnostic::format() const {
  std::string out = source;
  if (line > 0) out += fmt::format(":{}:{}", line, column);
  out += ": error: ";
  if (!key.empty()) out += key + ": ";
  return out + message;
}

CaseError::CaseError(std::vector<Diagnostic> diags)
    : std::runtime_error(join_formatted(diags)), diagnostics(std::move(diags)) {}

// ---------------------------------------------------------------- CaseFile

CaseFile CaseFile::load(const std::filesystem::path& path, const Schema& schema,
                        const std::vector<std::string>& overrides) {
  std::string text;
  if (const auto why = read_case_text(path, text))
    throw CaseError({Diagnostic{path.string(), 0, 0, "", "cannot read the case file: " + *why}});
  return parse(text, path.string(), schema, overrides);
}

CaseFile CaseFile::parse(std::string_view text, std::string source_name, const Schema& schema,
                         const std::vector<std::string>& overrides) {
  schema.verify();
  Loader loader(schema, source_name);
  loader.read_file(text);
  for (const auto& o : overrides) loader.apply_override(o);
  Resolved resolved = loader.resolve();
  if (!loader.diags.empty()) {
    sort_diagnostics(loader.diags);
    throw CaseError(std::move(loader.diags));
  }
  CaseFile c;
  c.schema_ = schema;
  c.source_ = std::move(source_name);
  c.text_ = std::string(text);
  // The included files, commented out, so that a stored case shows everything it was made of.
  for (const auto& [name, body] : loader.included_text) {
    if (!c.text_.empty() && c.text_.back() != '\n') c.text_ += '\n';
    c.text_ += fmt::format("\n# ---- included from {} ----\n", name);
    std::istringstream lines(body);
    for (std::string line; std::getline(lines, line);) c.text_ += "# " + line + "\n";
  }
  c.overrides_ = overrides;
  c.values_ = std::move(resolved.values);
  c.given_ = std::move(resolved.given);
  c.tables_ = std::move(resolved.tables);
  return c;
}

const ParamSpec& CaseFile::spec(std::string_view key) const {
  const ParamSpec* p = schema_.find(key);
  if (!p) throw std::logic_error(fmt::format("'{}' is not a parameter of the schema", key));
  return *p;
}

const Value& CaseFile::value(std::string_view key, Type type) const {
  const ParamSpec& p = spec(key);
  if (p.type != type) {
    throw std::logic_error(
        fmt::format("parameter '{}' is of type {}, not {}", key, type_name(p.type), type_name(type)));
  }
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error(fmt::format("parameter '{}' does not apply to this case", key));
  return it->second;
}

double CaseFile::real(std::string_view key) const { return std::get<double>(value(key, Type::Real)); }

std::int64_t CaseFile::integer(std::string_view key) const { return std::get<std::int64_t>(value(key, Type::Integer)); }

bool CaseFile::boolean(std::string_view key) const { return std::get<bool>(value(key, Type::Boolean)); }

const std::string& CaseFile::string(std::string_view key) const {
  return std::get<std::string>(value(key, Type::String));
}

const std::vector<Point>& CaseFile::points(std::string_view key) const {
  return std::get<std::vector<Point>>(value(key, Type::Points));
}

const std::vector<double>& CaseFile::real_array(std::string_view key) const {
  return std::get<std::vector<double>>(value(key, Type::RealArray));
}

const std::vector<Table>& CaseFile::tables(std::string_view key) const {
  const ParamSpec& p = spec(key);
  if (p.type != Type::Tables)
    throw std::logic_error(fmt::format("parameter '{}' is of type {}, not tables", key, type_name(p.type)));
  const auto it = tables_.find(key);
  if (it == tables_.end()) throw std::logic_error(fmt::format("parameter '{}' does not apply to this case", key));
  return it->second;
}

// ---------------------------------------------------------------- Table

const Value& Table::value(std::string_view field) const {
  const auto it = values_.find(field);
  if (it == values_.end()) throw std::logic_error(fmt::format("{}.{} does not apply to this table", name, field));
  return it->second;
}

double Table::real(std::string_view field) const { return std::get<double>(value(field)); }
const std::string& Table::string(std::string_view field) const { return std::get<std::string>(value(field)); }
const std::vector<Point>& Table::points(std::string_view field) const {
  return std::get<std::vector<Point>>(value(field));
}
const std::vector<double>& Table::real_array(std::string_view field) const {
  return std::get<std::vector<double>>(value(field));
}
bool Table::given(std::string_view field) const { return given_.contains(field); }
bool Table::applies(std::string_view field) const { return values_.contains(field); }

Diagnostic Table::locate(std::string_view field, std::string message) const {
  const auto it = given_.find(field);
  Diagnostic d = it != given_.end() ? it->second : at_;
  d.key = fmt::format("{}.{}", name, field);
  d.message = std::move(message);
  return d;
}

std::string Table::toml() const {
  std::vector<std::string> items;
  for (const auto& [field, v] : values_) items.push_back(fmt::format("{} = {}", field, toml_literal(v)));
  return fmt::format("{{ {} }}", fmt::join(items, ", "));
}

bool CaseFile::given(std::string_view key) const {
  spec(key);
  return given_.contains(key);
}

Diagnostic CaseFile::locate(std::string_view key, std::string message) const {
  spec(key);
  const auto it = given_.find(key);
  Diagnostic d = it != given_.end() ? it->second : Diagnostic{source_, 0, 0, std::string(key), ""};
  d.key = std::string(key);
  d.message = std::move(message);
  return d;
}

bool CaseFile::applies(std::string_view key) const {
  spec(key);
  return values_.contains(key) || tables_.contains(key);
}

std::string CaseFile::text() const {
  std::string out = text_;
  if (overrides_.empty()) return out;
  if (!out.empty() && out.back() != '\n') out += '\n';
  out += "\n# Command-line overrides, applied after the case file:\n";
  for (const auto& o : overrides_) out += "# --set " + one_line(o) + "\n";
  return out;
}

std::string CaseFile::resolved_toml() const {
  std::string out =
      fmt::format("# Resolved parameters of {}: every applicable parameter, defaults filled in.\n", one_line(source_));
  for (const auto& section : schema_.sections()) {
    std::string lines;
    for (const auto& p : schema_.params()) {
      if (const auto t = tables_.find(p.key); p.section() == section && t != tables_.end()) {
        std::string items;
        for (const Table& table : t->second) items += "  " + table.toml() + ",\n";
        lines += fmt::format("{} = [{}{}]\n", p.name(), items.empty() ? "" : "\n", items);
        continue;
      }
      const auto it = values_.find(p.key);
      if (p.section() != section || it == values_.end()) continue;
      if (p.derived_when_absent && !given_.contains(p.key)) {
        lines += fmt::format("# {}: not given, derived\n", p.name());
        continue;
      }
      lines +=
          fmt::format("{} = {}{}\n", p.name(), toml_literal(it->second), given_.contains(p.key) ? "" : "  # default");
    }
    if (!lines.empty()) out += fmt::format("\n[{}]\n{}", section, lines);
  }
  return out;
}

}  // namespace gs::config
