#include "closures/turbulent_stress_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gs {

void TurbulentStressField::begin_sweep(std::size_t n) {
  grad_.assign(n, VelocityGradient{0.0, 0.0, 0.0, 0.0});
  tau_.resize(n, Stress{0.0, 0.0, 0.0});
}

void TurbulentStressField::finish_sweep(const ParticleSet& ps, const TurbulenceClosure& closure) {
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    tau_[i] = ps.kind[i] == Kind::Fluid ? closure.stress(ps.rho[i], grad_[i], ps.z[i]) : Stress{0.0, 0.0, 0.0};
}

void TurbulentStressField::permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch) {
  if (tau_.empty()) return;
  // One component at a time: a pass reads only the component it writes.
  const std::size_t old_size = tau_.size(), m = order.size();
  if (m > scratch.capacity()) scratch.reserve(m + m / 16);
  scratch.resize(m);
  if (m > tau_.capacity()) tau_.reserve(m + m / 16);
  tau_.resize(std::max(old_size, m), Stress{0.0, 0.0, 0.0});
  for (double Stress::*c : {&Stress::xx, &Stress::xz, &Stress::zz}) {
    for (std::size_t i = 0; i < m; ++i) scratch[i] = order[i] < old_size ? tau_[order[i]].*c : 0.0;
    for (std::size_t i = 0; i < m; ++i) tau_[i].*c = scratch[i];
  }
  tau_.resize(m);
}

void TurbulentStressField::add_snapshot_field(std::size_t n, std::vector<io::ScalarField>& fields) {
  column_.assign(n, 0.0);
  for (std::size_t i = 0; i < std::min(tau_.size(), n); ++i) column_[i] = -tau_[i].xz;
  fields.push_back({"modelled_shear_stress", "Pa", column_});
}

std::size_t TurbulentStressField::bytes() const {
  return tau_.capacity() * sizeof(Stress) + grad_.capacity() * sizeof(VelocityGradient) +
         column_.capacity() * sizeof(double);
}

void TurbulentStressField::save(io::CheckpointWriter& w) const {
  std::vector<double> flat;
  flat.reserve(3 * tau_.size());
  for (const Stress& t : tau_) flat.insert(flat.end(), {t.xx, t.xz, t.zz});
  w.reals("tau", flat);
}

void TurbulentStressField::load(const io::CheckpointReader& r) {
  const std::vector<double> flat = r.reals("tau");
  if (flat.size() % 3 != 0)
    throw std::runtime_error(r.path().string() + ": the turbulent stress is not three components per particle");
  tau_.resize(flat.size() / 3);
  for (std::size_t i = 0; i < tau_.size(); ++i) tau_[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
}

}  // namespace gs
