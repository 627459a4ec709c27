// The program's version and the commit it was built from (cmake/commit.cmake), as the snapshots name them.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/program_version.hpp"

namespace gs::cli {

std::string version_text() {
  const std::string_view commit = io::program_commit();
  return fmt::format("gravelsph {} (commit {})", io::program_version(), commit.empty() ? "unknown" : commit);
}

}  // namespace gs::cli
