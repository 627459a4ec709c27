#include "config/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gs::config {

namespace {

bool is_bare_key(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// "section.name" with both parts TOML bare keys, so resolved output needs no quoting.
void check_key(std::string_view key) {
  const auto dot = key.find('.');
  if (dot == std::string_view::npos || !is_bare_key(key.substr(0, dot)) || !is_bare_key(key.substr(dot + 1))) {
    throw std::logic_error(fmt::format("schema key '{}' must have the form 'section.name'", key));
  }
}

bool contains(const std::vector<std::string>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string escape_toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// A TOML float literal: format_number() plus ".0" where it would read as an integer.
std::string toml_real(double x) {
  std::string s = format_number(x);
  if (s.find_first_not_of("-0123456789") == std::string::npos) s += ".0";
  return s;
}

std::string markdown_cell(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string code_list(const std::vector<std::string>& values, std::string_view separator) {
  std::string out;
  for (const auto& v : values) {
    if (!out.empty()) out += separator;
    out += fmt::format("`{}`", v);
  }
  return out;
}

std::string allowed_cell(const ParamSpec& p) {
  if (p.type == Type::String) return code_list(p.allowed, ", ");
  const std::string range = describe(p.range);
  if (range.empty()) return "";
  return p.type == Type::RealArray ? fmt::format("each `{}`", range) : fmt::format("`{}`", range);
}

std::string condition_cell(const ParamSpec& p) {
  if (!p.condition) return "";
  return fmt::format("`{}` = {}", p.condition->key, code_list(p.condition->values, " or "));
}

std::string default_cell(const ParamSpec& p) {
  if (p.type == Type::Tables) return "none";
  return p.default_value ? fmt::format("`{}`", toml_literal(*p.default_value)) : "*required*";
}

void verify_default(const ParamSpec& p) {
  if (!p.default_value) return;
  const auto fail = [&p](std::string_view why) {
    throw std::logic_error(fmt::format("schema key '{}': default {}", p.key, why));
  };
  const Value& v = *p.default_value;
  if (const auto* x = std::get_if<double>(&v); x && (std::isnan(*x) || !in_range(p.range, *x))) {
    fail("is out of range");
  }
  if (const auto* i = std::get_if<std::int64_t>(&v); i && !in_range(p.range, static_cast<double>(*i))) {
    fail("is out of range");
  }
  if (const auto* a = std::get_if<std::vector<double>>(&v)) {
    for (const double x : *a) {
      if (std::isnan(x) || !in_range(p.range, x)) fail("has an element out of range");
    }
  }
  if (const auto* s = std::get_if<std::string>(&v); s && !p.allowed.empty() && !contains(p.allowed, *s)) {
    fail("is not an allowed value");
  }
}

}  // namespace

// A Tables parameter's fields: their defaults, and conditions on a string field declared before.
void verify_fields(const ParamSpec& p) {
  for (std::size_t i = 0; i < p.fields.size(); ++i) {
    const ParamSpec& f = p.fields[i];
    if (f.type == Type::Tables) throw std::logic_error(fmt::format("schema key '{}': tables do not nest", p.key));
    verify_default(f);
    if (!f.condition) continue;
    const auto fail = [&](std::string_view why) {
      throw std::logic_error(
          fmt::format("schema key '{}', field '{}': condition on '{}' {}", p.key, f.key, f.condition->key, why));
    };
    std::size_t j = 0;
    while (j < i && p.fields[j].key != f.condition->key) ++j;
    if (j == i) fail("must name a field declared earlier");
    if (p.fields[j].type != Type::String) fail("must name a string field");
    for (const auto& v : f.condition->values)
      if (!p.fields[j].allowed.empty() && !contains(p.fields[j].allowed, v)) fail(fmt::format("uses '{}'", v));
  }
}

// ---------------------------------------------------------------- ParamSpec

ParamSpec& ParamSpec::when(std::string cond_key, std::vector<std::string> values) {
  condition = Condition{std::move(cond_key), std::move(values)};
  return *this;
}

std::string_view ParamSpec::section() const { return std::string_view(key).substr(0, key.find('.')); }

std::string_view ParamSpec::name() const { return std::string_view(key).substr(key.find('.') + 1); }

// ---------------------------------------------------------------- Schema builders

ParamSpec& Schema::add(std::string key, Type type, std::string unit, std::string doc) {
  check_key(key);
  if (index_.contains(key)) throw std::logic_error(fmt::format("schema key '{}' declared twice", key));
  ParamSpec& p = params_.emplace_back();
  p.key = std::move(key);
  p.type = type;
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  index_.emplace(p.key, params_.size() - 1);
  note_section(p.section());
  return p;
}

void Schema::note_section(std::string_view section) {
  if (!contains(sections_, section)) sections_.emplace_back(section);
}

ParamSpec& Schema::real(std::string key, std::optional<double> def, std::string unit, std::string doc, Range r) {
  ParamSpec& p = add(std::move(key), Type::Real, std::move(unit), std::move(doc));
  if (def) p.default_value = *def;
  p.range = r;
  return p;
}

ParamSpec& Schema::integer(std::string key, std::optional<std::int64_t> def, std::string unit, std::string doc,
                           Range r) {
  ParamSpec& p = add(std::move(key), Type::Integer, std::move(unit), std::move(doc));
  if (def) p.default_value = *def;
  p.range = r;
  return p;
}

ParamSpec& Schema::boolean(std::string key, bool def, std::string doc) {
  ParamSpec& p = add(std::move(key), Type::Boolean, "", std::move(doc));
  p.default_value = def;
  return p;
}

ParamSpec& Schema::string(std::string key, std::optional<std::string> def, std::vector<std::string> allowed,
                          std::string doc) {
  ParamSpec& p = add(std::move(key), Type::String, "", std::move(doc));
  if (def) p.default_value = std::move(*def);
  p.allowed = std::move(allowed);
  return p;
}

ParamSpec& Schema::points(std::string key, std::string unit, std::string doc) {
  ParamSpec& p = add(std::move(key), Type::Points, std::move(unit), std::move(doc));
  p.default_value = std::vector<Point>{};
  return p;
}

ParamSpec& Schema::real_array(std::string key, std::optional<std::vector<double>> def, std::string unit,
                              std::string doc, Range r) {
  ParamSpec& p = add(std::move(key), Type::RealArray, std::move(unit), std::move(doc));
  if (def) p.default_value = std::move(*def);
  p.range = r;
  return p;
}

ParamSpec& Schema::tables(std::string key, std::string doc, std::vector<ParamSpec> fields) {
  ParamSpec& p = add(std::move(key), Type::Tables, "", std::move(doc));
  for (const ParamSpec& f : fields)
    if (!is_bare_key(f.key)) throw std::logic_error(fmt::format("field '{}' of '{}' is not a bare key", f.key, p.key));
  p.fields = std::move(fields);
  return p;
}

ParamSpec field(std::string name, Type type, std::optional<Value> def, std::string unit, std::string doc, Range r,
                std::vector<std::string> allowed) {
  ParamSpec f;
  f.key = std::move(name);
  f.type = type;
  f.default_value = std::move(def);
  f.unit = std::move(unit);
  f.doc = std::move(doc);
  f.range = r;
  f.allowed = std::move(allowed);
  return f;
}

const ParamSpec* find_field(const ParamSpec& tables, std::string_view name) {
  for (const ParamSpec& f : tables.fields)
    if (f.key == name) return &f;
  return nullptr;
}

void Schema::section_doc(std::string section, std::string doc) {
  if (!is_bare_key(section)) throw std::logic_error(fmt::format("schema section '{}' is not a bare key", section));
  note_section(section);
  section_docs_[std::move(section)] = std::move(doc);
}

// ---------------------------------------------------------------- Schema queries

const ParamSpec* Schema::find(std::string_view key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &params_[it->second];
}

bool Schema::has_section(std::string_view section) const { return contains(sections_, section); }

void Schema::absent_section(std::string section) {
  if (has_section(section)) throw std::logic_error(fmt::format("schema section '{}' is not absent", section));
  absent_sections_.push_back(std::move(section));
}

bool Schema::is_absent_section(std::string_view section) const { return contains(absent_sections_, section); }

void Schema::verify() const {
  for (std::size_t i = 0; i < params_.size(); ++i) {
    const ParamSpec& p = params_[i];
    verify_default(p);
    verify_fields(p);
    if (!p.condition) continue;
    const auto fail = [&p](std::string_view why) {
      throw std::logic_error(fmt::format("schema key '{}': condition on '{}' {}", p.key, p.condition->key, why));
    };
    const auto it = index_.find(p.condition->key);
    if (it == index_.end()) fail("names an unknown key");
    if (it->second >= i) fail("must name a key declared earlier");
    const ParamSpec& on = params_[it->second];
    if (on.type != Type::String) fail("must name a string key");
    if (p.condition->values.empty()) fail("lists no values");
    for (const auto& v : p.condition->values) {
      if (!on.allowed.empty() && !contains(on.allowed, v)) fail(fmt::format("uses '{}', which is not allowed", v));
    }
  }
}

std::string Schema::markdown() const {
  std::string out;
  for (const auto& section : sections_) {
    out += fmt::format("## [{}]\n\n", section);
    if (const auto it = section_docs_.find(section); it != section_docs_.end()) out += it->second + "\n\n";
    out += "| key | type | default | unit | allowed / range | applies when | description |\n";
    out += "|---|---|---|---|---|---|---|\n";
    for (const auto& p : params_) {
      if (p.section() != section) continue;
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", p.key, type_name(p.type),
                         markdown_cell(default_cell(p)), markdown_cell(p.unit), markdown_cell(allowed_cell(p)),
                         markdown_cell(condition_cell(p)), markdown_cell(p.doc));
    }
    out += "\n";
    for (const auto& p : params_) {
      if (p.section() != section || p.type != Type::Tables) continue;
      out += fmt::format("Each table of `{}` holds:\n\n", p.key);
      out += "| key | type | default | unit | allowed / range | applies when | description |\n";
      out += "|---|---|---|---|---|---|---|\n";
      for (const auto& f : p.fields)
        out += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", f.key, type_name(f.type),
                           markdown_cell(default_cell(f)), markdown_cell(f.unit), markdown_cell(allowed_cell(f)),
                           markdown_cell(condition_cell(f)), markdown_cell(f.doc));
      out += "\n";
    }
  }
  return out;
}

// ---------------------------------------------------------------- shared helpers

std::string_view type_name(Type type) {
  switch (type) {
    case Type::Real:
      return "real";
    case Type::Integer:
      return "integer";
    case Type::Boolean:
      return "boolean";
    case Type::String:
      return "string";
    case Type::Points:
      return "points [[x, z], ...]";
    case Type::RealArray:
      return "real array";
    case Type::Tables:
      return "array of tables";
  }
  return "?";
}

std::string format_number(double x) { return fmt::format("{}", x); }

std::string toml_literal(const Value& value) {
  struct Visitor {
    std::string operator()(double x) const { return toml_real(x); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return escape_toml_string(s); }
    std::string operator()(const std::vector<Point>& pts) const {
      std::vector<std::string> items;
      for (const auto& [x, z] : pts) items.push_back(fmt::format("[{}, {}]", toml_real(x), toml_real(z)));
      return fmt::format("[{}]", fmt::join(items, ", "));
    }
    std::string operator()(const std::vector<double>& xs) const {
      std::vector<std::string> items;
      for (const double x : xs) items.push_back(toml_real(x));
      return fmt::format("[{}]", fmt::join(items, ", "));
    }
  };
  return std::visit(Visitor{}, value);
}

bool in_range(const Range& range, double x) {
  if (range.min && !(range.min_inclusive ? x >= *range.min : x > *range.min)) return false;
  if (range.max && !(range.max_inclusive ? x <= *range.max : x < *range.max)) return false;
  return true;
}

std::string describe(const Range& range) {
  const char* lo = range.min_inclusive ? "<=" : "<";
  const char* hi = range.max_inclusive ? "<=" : "<";
  if (range.min && range.max) {
    return fmt::format("{} {} value {} {}", format_number(*range.min), lo, hi, format_number(*range.max));
  }
  if (range.min) return fmt::format("value {} {}", range.min_inclusive ? ">=" : ">", format_number(*range.min));
  if (range.max) return fmt::format("value {} {}", hi, format_number(*range.max));
  return "";
}

std::string quoted_list(const std::vector<std::string>& values) {
  std::string out;
  for (const auto& v : values) {
    if (!out.empty()) out += ", ";
    out += fmt::format("'{}'", v);
  }
  return out;
}

}  // namespace gs::config
