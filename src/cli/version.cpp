// The program's version and the commit it was built from (GRAVELSPH_GIT_COMMIT, set for this file only
// when the build is configured, so that a new commit recompiles nothing else).
#include <fmt/format.h>

#include "cli/commands.hpp"

#ifndef GRAVELSPH_GIT_COMMIT
#define GRAVELSPH_GIT_COMMIT "unknown"
#endif

namespace gs::cli {

std::string version_text() { return fmt::format("gravelsph {} (commit {})", GRAVELSPH_VERSION, GRAVELSPH_GIT_COMMIT); }

}  // namespace gs::cli
