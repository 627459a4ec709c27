#pragma once
// A simulation case: one TOML file plus command-line overrides, validated
// against a Schema with every problem collected before anything runs.

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/schema.hpp"

namespace gs::config {

// A case file, and every file it includes, must be a regular file of at most this many bytes.
inline constexpr std::uintmax_t max_case_file_bytes = 1 << 20;
// Files included by included files, and so on, at most this deep.
inline constexpr std::size_t max_include_depth = 8;

struct Diagnostic {
  std::string source;  // file name, or "--set KEY=VALUE" for an override
  int line = 0;        // 1-based; 0 = no position
  int column = 0;
  std::string key;  // dotted key concerned; may be empty (syntax errors)
  std::string message;

  // "FILE:LINE:COL: error: KEY: MESSAGE"; ":LINE:COL" omitted when line == 0,
  // "KEY: " omitted when key is empty.
  std::string format() const;
};

class CaseError : public std::runtime_error {
 public:
  explicit CaseError(std::vector<Diagnostic> diags);
  std::vector<Diagnostic> diagnostics;  // what() = every format() joined by '\n'
};

struct TableBuilder;

// One table of a Tables parameter (Schema::tables): the values of the fields that apply to it,
// defaults filled in, and where each given field was set.
class Table {
 public:
  std::size_t number = 0;  // 1-based position in its array
  std::string name;        // "section.key[number]", how diagnostics name it

  double real(std::string_view field) const;
  const std::string& string(std::string_view field) const;
  const std::vector<Point>& points(std::string_view field) const;
  const std::vector<double>& real_array(std::string_view field) const;
  bool given(std::string_view field) const;
  bool applies(std::string_view field) const;
  // A diagnostic keyed "section.key[number].field", placed where the field was set, or at the table.
  Diagnostic locate(std::string_view field, std::string message) const;
  std::string toml() const;  // the table inline, every field that applies with its value

 private:
  friend struct TableBuilder;
  const Value& value(std::string_view field) const;
  Diagnostic at_;  // the table's position
  std::map<std::string, Value, std::less<>> values_;
  std::map<std::string, Diagnostic, std::less<>> given_;
};

class CaseFile {
 public:
  // Parses the case, applies overrides ("section.key=value", value in TOML
  // syntax; text that is not valid TOML is taken as a string), validates it
  // against the schema and fills defaults. Throws CaseError listing every
  // problem. A schema that fails Schema::verify() is a std::logic_error.
  static CaseFile load(const std::filesystem::path& path, const Schema& schema,
                       const std::vector<std::string>& overrides = {});
  static CaseFile parse(std::string_view text, std::string source_name, const Schema& schema,
                        const std::vector<std::string>& overrides = {});

  // Typed access. A key that is not in the schema, has another type or does
  // not apply to this case is a programming error: std::logic_error naming it.
  double real(std::string_view key) const;  // Integer values given for a Real key are converted
  std::int64_t integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& string(std::string_view key) const;
  const std::vector<Point>& points(std::string_view key) const;
  const std::vector<double>& real_array(std::string_view key) const;
  const std::vector<Table>& tables(std::string_view key) const;

  bool given(std::string_view key) const;    // set in the file or an override (not just defaulted)
  bool applies(std::string_view key) const;  // its condition holds

  // A diagnostic about key, placed where the key was set (file and line, or the override), or at the
  // file when it took its default: for checks that involve several keys.
  Diagnostic locate(std::string_view key, std::string message) const;

  // The case text as given, then one "# --set key=value" comment line per
  // override, for storing in output files.
  std::string text() const;
  // Every applicable parameter with its final value, as TOML with one table
  // per section in schema order, for the run folder.
  std::string resolved_toml() const;
  const std::string& source() const { return source_; }

 private:
  CaseFile() = default;
  const Value& value(std::string_view key, Type type) const;
  const ParamSpec& spec(std::string_view key) const;

  Schema schema_;  // a copy, so the case never dangles
  std::string source_;
  std::string text_;
  std::vector<std::string> overrides_;
  std::map<std::string, Value, std::less<>> values_;               // applicable parameters only
  std::map<std::string, Diagnostic, std::less<>> given_;           // where each given key was set
  std::map<std::string, std::vector<Table>, std::less<>> tables_;  // applicable Tables parameters
};

}  // namespace gs::config
