#pragma once
// The sub-particle-scale stress field every scheme carries from sweep to sweep (Section 3.3): a sweep
// reads the stress of the previous one and sums the velocity gradient that gives the next.
#include <cstdint>
#include <vector>

#include "closures/turbulence.hpp"
#include "io/checkpoint.hpp"
#include "io/snapshot_writer.hpp"
#include "particles/particle_set.hpp"

namespace gs {

class TurbulentStressField {
 public:
  // Before a sweep: the gradient zeroed, the stress sized (zero for new particles).
  void begin_sweep(std::size_t n);
  // After it: the stress of every fluid particle from its gradient (zero on the others).
  void finish_sweep(const ParticleSet& ps, const TurbulenceClosure& closure);
  // Carries the stress along when the neighbour list reorders the particles, one component at a time
  // through scratch (one double a particle; NeighbourList::scratch).
  void permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch);
  // "modelled_shear_stress", rho nu_t (du/dz + dw/dx) = -tau_xz (Pa), from the last sweep.
  void add_snapshot_field(std::size_t n, std::vector<io::ScalarField>& fields);
  // Points a group with the stress term at this field: it reads the stress and sums the gradient.
  template <class Group>
  void attach(Group& group) {
    group.tau = tau_.data();
    group.grad = grad_.data();
  }
  [[nodiscard]] std::size_t bytes() const;
  // The stress of the last sweep, which the next one reads (the gradient is summed afresh each sweep).
  void save(io::CheckpointWriter& w) const;
  void load(const io::CheckpointReader& r);

 private:
  std::vector<Stress> tau_;  // paper's sign (sph_terms.hpp)
  std::vector<VelocityGradient> grad_;
  std::vector<double> column_;  // the snapshot's shear stress
};

}  // namespace gs
