#pragma once
// The state's part of a checkpoint: the particles in their current order with their ids and the next
// id, time and step, the neighbour list as of its last build, and the fixes' own state. Fluid
// properties, domain, discretisation and closures are the case's and come from set-up.
#include "io/checkpoint.hpp"
#include "sim/state.hpp"

namespace gs {

void save_state(io::CheckpointWriter& w, const SimState& state);
// Overwrites a state that set-up built from the same case. Throws std::runtime_error naming the file
// when the checkpoint does not fit it.
void load_state(const io::CheckpointReader& r, SimState& state);

}  // namespace gs
