#pragma once
// Log lines to standard error and, once a run folder exists, to its log.txt as well. A line that
// cannot be written to the file (a full disk) throws std::runtime_error naming it and the reason.
#include <filesystem>
#include <optional>
#include <string_view>

#include "io/output_file.hpp"

namespace gs::io {

class Log {
 public:
  void open(const std::filesystem::path& file);
  void line(std::string_view text);
  // A line for log.txt alone (what standard error has been told otherwise).
  void record(std::string_view text);
  // Drops every line from now on (the ranks of an MPI run other than the first).
  void silence() { quiet_ = true; }

 private:
  std::optional<OutputFile> file_;
  bool quiet_ = false;
};

}  // namespace gs::io
