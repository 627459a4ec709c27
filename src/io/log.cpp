#include "io/log.hpp"

#include <cstdio>

namespace gs::io {

void Log::open(const std::filesystem::path& file) { file_.open(file, std::ios::app); }

void Log::line(std::string_view text) {
  if (quiet_) return;
  std::fprintf(stderr, "%.*s\n", static_cast<int>(text.size()), text.data());
  if (file_) file_ << text << '\n' << std::flush;
}

}  // namespace gs::io
