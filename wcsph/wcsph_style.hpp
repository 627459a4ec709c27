#pragma once
// The weakly compressible scheme as a style of numerics.scheme: its [wcsph] section of the case file
// and the scheme a case asks for.
#include "sim/styles.hpp"

namespace gs::wcsph {

SchemeStyle style();

}  // namespace gs::wcsph
