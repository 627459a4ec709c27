#pragma once
// A CSV table (time series, profiles) written row by row, each row handed to the system at once, so a
// crash loses nothing. A row that cannot be written (a full disk) throws std::runtime_error naming the
// file and the reason, and leaves the table ending with its last whole row.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "io/output_file.hpp"

namespace gs::io {

class CsvWriter {
 public:
  // header: column names, each with its unit in brackets, e.g. "time [s]".
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header, const std::string& comment = "");
  // Continues a table that an interrupted run wrote: keeps its comment and header lines (the header
  // must be this one) and its first `rows` rows, drops what follows (rows written after the
  // checkpoint the run resumes from, or a row cut short by a kill) and appends from there.
  static CsvWriter continued(const std::filesystem::path& file, const std::vector<std::string>& header,
                             std::size_t rows);
  void row(std::initializer_list<double> values);
  void row(const std::vector<double>& values);
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  CsvWriter(const std::filesystem::path& file, std::size_t columns, OutputFile::Mode mode);
  std::filesystem::path path_;
  OutputFile out_;
  std::size_t columns_;
  std::string line_;  // the row being written, reused
};

}  // namespace gs::io
