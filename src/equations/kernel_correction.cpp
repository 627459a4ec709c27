#include "equations/kernel_correction.hpp"

#include <algorithm>
#include <cmath>

namespace gs {

void KernelCorrection::resize_and_zero(std::size_t n) {
  for (auto* v : {&xx_, &xz_, &zz_, &consistent_, &sx_, &sz_}) {
    if (n > v->capacity()) v->reserve(n + n / 16);
    v->resize(n);
    std::fill(v->begin(), v->end(), 0.0);
  }
}

void KernelCorrection::invert(const ParticleSet& ps, double h, const std::vector<double>& scale) {
  const std::size_t n = ps.size();
  std::size_t fallbacks = 0, symmetric = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks, symmetric)
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid = ps.kind[i] == Kind::Fluid;
    const std::optional<CorrectionMatrix> L =
        fluid ? invert_moments(xx_[i], xz_[i], zz_[i], min_det_) : std::optional<CorrectionMatrix>();
    const double trunc = (scale.empty() ? h : h * scale[i]) * std::hypot(sx_[i], sz_[i]);
    consistent_[i] = L ? std::max(0.0, 1.0 - trunc / max_trunc_) : 0.0;
    fallbacks += fluid && !L;
    symmetric += fluid && consistent_[i] == 0.0;
    const CorrectionMatrix m = L.value_or(CorrectionMatrix{1.0, 0.0, 1.0});
    xx_[i] = m.xx;
    xz_[i] = m.xz;
    zz_[i] = m.zz;
  }
  fallbacks_ = fallbacks;
  symmetric_pressure_ = symmetric;
}

std::size_t KernelCorrection::bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&xx_, &xz_, &zz_, &consistent_, &sx_, &sz_}) b += v->capacity() * sizeof(double);
  return b;
}

}  // namespace gs
