#include "particles/particle_set.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gs {

void ParticleSet::reserve(std::size_t n) {
  for (auto* v : {&x, &z, &u, &w, &rho, &p, &m, &phi}) v->reserve(n);
  kind.reserve(n);
  id.reserve(n);
}

void ParticleSet::shrink_to_fit() {
  for (auto* v : {&x, &z, &u, &w, &rho, &p, &m, &phi}) v->shrink_to_fit();
  kind.shrink_to_fit();
  id.shrink_to_fit();
}

void ParticleSet::add(Kind k, double x0, double z0, double mass, double density, double porosity) {
  if (next_id == std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("ParticleSet: every particle id has been given");
  x.push_back(x0);
  z.push_back(z0);
  u.push_back(0.0);
  w.push_back(0.0);
  rho.push_back(density);
  p.push_back(0.0);
  m.push_back(mass);
  phi.push_back(porosity);
  kind.push_back(k);
  id.push_back(next_id++);
}

void ParticleSet::permute(std::span<const std::uint32_t> order, std::vector<double>& scratch) {
  const std::size_t n = order.size();  // may be fewer than size(): particles left out are dropped
  for (auto* v : {&x, &z, &u, &w, &rho, &p, &m, &phi}) {
    auto& a = *v;
    scratch.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) scratch[i] = a[order[i]];
    std::swap(a, scratch);
  }
  // The kinds and the ids pass through the same column: a double holds every 32-bit count exactly.
  scratch.resize(n);
  for (std::size_t i = 0; i < n; ++i) scratch[i] = static_cast<double>(kind[order[i]]);
  kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<Kind>(scratch[i]);
  for (std::size_t i = 0; i < n; ++i) scratch[i] = id[order[i]];
  id.resize(n);
  for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::uint32_t>(scratch[i]);
}

std::size_t ParticleSet::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace gs
