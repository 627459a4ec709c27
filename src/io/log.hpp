#pragma once
// Log lines to standard error and, once a run folder exists, to its log.txt as well.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace gs::io {

class Log {
 public:
  void open(const std::filesystem::path& file);
  void line(std::string_view text);
  // Drops every line from now on (the ranks of an MPI run other than the first).
  void silence() { quiet_ = true; }

 private:
  std::ofstream file_;
  bool quiet_ = false;
};

}  // namespace gs::io
