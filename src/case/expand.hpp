#pragma once
// `gravelsph check CASE --expand`: a case whose layout is a preset of the shapes (geometry/presets.hpp)
// written with that layout as the shapes it is built from, so that a user can copy it and change it.
#include <string>

#include "config/case_file.hpp"

namespace gs {

// The case as resolved (every applicable parameter), its [geometry] written as geometry.type = "shapes"
// with the preset's tank and regions; a shapes case comes back as it is. Throws config::CaseError at
// geometry.type for a layout that has no shapes form (a periodic domain, the open channel with its open
// boundaries, the standing wave's fitted columns), saying why.
std::string expanded_case(const config::CaseFile& c);

}  // namespace gs
