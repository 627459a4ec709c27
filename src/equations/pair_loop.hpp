#pragma once
// The one loop over particle pairs that every equation group runs through.
//
// An equation group is a small struct with
//   struct Acc;                              what it sums for particle a (kept in registers)
//   Acc  begin(std::uint32_t a) const;       loads a's fields once
//   void interact(Acc&, const Pair&);        adds the pair's share to a (in Acc) and to b (in memory)
//   void finish(std::uint32_t a, const Acc&);adds Acc to a's outputs (outputs must be zeroed before)
//   static constexpr bool needs_W;           whether Pair::W must be evaluated
// Kernels and groups are template parameters: the compiler fuses them into one loop with
// no virtual call per pair. Blocks of the neighbour list are processed even first, odd next,
// so the writes to b never race (see neighbours/neighbour_list.hpp).
#include <cmath>
#include <cstdint>
#include <limits>

#include "neighbours/domain.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particle_set.hpp"

namespace gs {

struct Pair {
  std::uint32_t a, b;
  double dx, dz;  // r_ab = r_a - r_b (minimum image)
  double r2;
  double F;  // grad_a W_ab = F * r_ab
  double W;  // W_ab (only when the group needs it)
};

namespace detail {

// Scaled: per-particle smoothing lengths (NeighbourList::smoothing_scale); a pair's kernel has the
// mean of its two, h_ab = h (s_a + s_b) / 2.
template <bool Periodic, bool Scaled, class Kernel, class Group>
void for_each_pair(const NeighbourList& nl, const ParticleSet& ps, const Domain& domain, const Kernel& kernel,
                   Group& group) {
  const auto& offsets = nl.offsets();
  const auto& partners = nl.partners();
  const auto& blocks = nl.block_begin();
  const double support2 = kernel.support() * kernel.support();
  const double* x = ps.x.data();
  const double* z = ps.z.data();
  const int nblocks = static_cast<int>(blocks.size()) - 1;
  const double period = domain.period(), half_period = 0.5 * period;
  // z wraps only in a domain periodic in both directions (Periodic holds then).
  const double period_z = domain.periodic_z ? domain.period_z() : 0.0,
               half_period_z = domain.periodic_z ? 0.5 * period_z : std::numeric_limits<double>::infinity();
  const double* scale = nl.smoothing_scale().data();

  auto run_block = [&](int k) {
    for (std::uint32_t a = blocks[k]; a < blocks[k + 1]; ++a) {
      auto acc = group.begin(a);
      const double xa = x[a], za = z[a];
      for (std::uint32_t n = offsets[a]; n < offsets[a + 1]; ++n) {
        const std::uint32_t b = partners[n];
        double dx = xa - x[b];
        if constexpr (Periodic) dx = dx > half_period ? dx - period : (dx < -half_period ? dx + period : dx);
        double dz = za - z[b];
        if constexpr (Periodic) dz = dz > half_period_z ? dz - period_z : (dz < -half_period_z ? dz + period_z : dz);
        const double r2 = dx * dx + dz * dz;
        auto interact = [&](const Kernel& k) {
          const double r = std::sqrt(r2);
          Pair pr{a, b, dx, dz, r2, k.F(r), 0.0};
          if constexpr (Group::needs_W) pr.W = k.W(r);
          group.interact(acc, pr);
        };
        if constexpr (Scaled) {
          const double sab = 0.5 * (scale[a] + scale[b]);
          if (r2 >= support2 * sab * sab) continue;  // pairs within the skin only
          interact(Kernel(kernel.h * sab, kernel.inv_h / sab));
        } else {
          if (r2 >= support2) continue;
          interact(kernel);
        }
      }
      group.finish(a, acc);
    }
  };
  if (nblocks == 1) {
    run_block(0);
    return;
  }
  for (int parity = 0; parity < 2; ++parity) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = parity; k < nblocks; k += 2) run_block(k);
  }
}

}  // namespace detail

template <class Kernel, class Group>
void for_each_pair(const NeighbourList& nl, const ParticleSet& ps, const Domain& domain, const Kernel& kernel,
                   Group& group) {
  const bool scaled = !nl.smoothing_scale().empty();
  if (domain.periodic_x && scaled)
    detail::for_each_pair<true, true>(nl, ps, domain, kernel, group);
  else if (domain.periodic_x)
    detail::for_each_pair<true, false>(nl, ps, domain, kernel, group);
  else if (scaled)
    detail::for_each_pair<false, true>(nl, ps, domain, kernel, group);
  else
    detail::for_each_pair<false, false>(nl, ps, domain, kernel, group);
}

}  // namespace gs
