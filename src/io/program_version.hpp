#pragma once
// Which program wrote an output: the version of the build (the project version in CMakeLists.txt)
// and the git commit it was built from, with "-dirty" when the checkout had uncommitted changes to
// tracked files ("" for a build outside a git checkout).
#include <string_view>

namespace gs::io {

[[nodiscard]] std::string_view program_version();
[[nodiscard]] std::string_view program_commit();

}  // namespace gs::io
