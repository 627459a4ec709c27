#pragma once
// Where the program finds the scripts it runs (the reports): in <prefix>/share/gravelsph/scripts for a
// program installed as <prefix>/bin/gravelsph (cmake/install.cmake), found from the program's own path
// so that it runs from any folder and the prefix can move; otherwise in the source tree the program was
// built from (a program in its build folder).
#include <filesystem>
#include <string_view>

namespace gs::cli {

// The path of scripts/<name>; throws std::runtime_error naming both places when neither holds it.
std::filesystem::path script_path(std::string_view name);

}  // namespace gs::cli
