#include "io/log.hpp"

#include <cstdio>
#include <string>

namespace gs::io {

void Log::open(const std::filesystem::path& file) { file_.emplace(file, OutputFile::Mode::Append); }

void Log::line(std::string_view text) {
  if (quiet_) return;
  std::fprintf(stderr, "%.*s\n", static_cast<int>(text.size()), text.data());
  record(text);
}

void Log::record(std::string_view text) {
  if (!quiet_ && file_) file_->write(std::string(text) + '\n');
}

}  // namespace gs::io
