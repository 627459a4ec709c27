#pragma once
// The incompressible projection scheme as a style of numerics.scheme: its [isph] section of the case
// file, the strategy (mesh or particle pressure equation) and the scheme a case asks for.
#include "sim/styles.hpp"

namespace gs::isph {

SchemeStyle style();

}  // namespace gs::isph
