#include "cli/script_path.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <system_error>

namespace gs::cli {

namespace fs = std::filesystem;

fs::path script_path(std::string_view name) {
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  const fs::path installed =
      error ? fs::path() : program.parent_path().parent_path() / "share" / "gravelsph" / "scripts" / name;
  if (!installed.empty() && fs::is_regular_file(installed)) return installed;
  const fs::path source = fs::path(GRAVELSPH_SOURCE_DIR) / "scripts" / name;
  if (fs::is_regular_file(source)) return source;
  throw std::runtime_error(
      fmt::format("cannot find the script {}: it is neither in {} nor in {}", name,
                  installed.empty() ? "the program's share/gravelsph/scripts" : installed.parent_path().string(),
                  source.parent_path().string()));
}

}  // namespace gs::cli
