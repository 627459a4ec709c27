#pragma once
// The checks of a case that need what set-up built (the particles, the domain, the neighbour
// search), run by set_up() itself so that `check` refuses whatever `run` would refuse before its
// first step, with the same message.
#include "case/setup.hpp"
#include "config/case_file.hpp"

namespace gs {

// Throws config::CaseError, each problem placed at the parameter concerned, when
//  - case.name cannot name a run folder (a plain name: letters, digits, '_', '-' and '.');
//  - a periodic length of the domain is shorter than three neighbour-search radii;
//  - a probe of output.probes lies outside the set-up's particles (walls included), where it would
//    record no pressure.
void validate_set_up(const config::CaseFile& c, const CaseSetup& s);

}  // namespace gs
