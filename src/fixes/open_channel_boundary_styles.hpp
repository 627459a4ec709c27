#pragma once
// The open boundaries of Section 4 as fix styles: the porous inflow and the imaginary-wall outflow,
// placed at the lines of the paper's flume (geometry.type = "open_channel"); the [outflow] section.
#include "sim/styles.hpp"

namespace gs {

FixStyle porous_inflow_style();
FixStyle imaginary_wall_outflow_style();

}  // namespace gs
