#pragma once
// One sweep of an equation group over all pairs of a state, with the case's kernel at its smoothing
// length (both schemes' sweeps go through here).
#include "equations/pair_loop.hpp"
#include "sim/state.hpp"

namespace gs {

template <class Group>
void sweep_pairs(const SimState& state, Group& group) {
  with_kernel(state.discretisation.kernel, state.discretisation.h, [&](const auto& kernel) {
    for_each_pair(state.neighbours, state.particles, state.domain, kernel, group);
  });
}

}  // namespace gs
