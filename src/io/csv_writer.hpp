#pragma once
// A CSV table (time series, profiles) written row by row and flushed each time, so a crash loses nothing.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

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
  CsvWriter(const std::filesystem::path& file, std::size_t columns, std::ios::openmode mode);
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t columns_;
};

}  // namespace gs::io
