#include "io/program_version.hpp"

// Defines GRAVELSPH_COMMIT; generated into the build folder at every build (cmake/commit.cmake).
#include "gravelsph_commit.hpp"

namespace gs::io {

std::string_view program_version() { return GRAVELSPH_VERSION; }

std::string_view program_commit() { return GRAVELSPH_COMMIT; }

}  // namespace gs::io
