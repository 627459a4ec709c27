#include "observers/channel_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "column/column_model.hpp"

namespace gs {

ChannelAverager::ChannelAverager(double z_min, double z_max, double bin, double rho, double trough, double length)
    : z_min_(z_min), bin_(bin), rho_(rho), trough_(trough), length_(length) {
  if (!(bin > 0.0) || !(z_max > z_min)) throw std::invalid_argument("channel profile: empty range of layers");
  const auto n = static_cast<std::size_t>(std::ceil((z_max - z_min) / bin));
  for (auto* v : {&n_, &u_, &w_, &uw_, &tau_}) v->assign(n, 0.0);
}

void ChannelAverager::add(const ParticleSet& ps, std::span<const double> modelled) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != Kind::Fluid) continue;
    if (ps.z[i] > trough_) volume_ += ps.m[i] / (ps.rho[i] * ps.phi[i]);
    const double f = std::floor((ps.z[i] - z_min_) / bin_);
    if (!(f >= 0.0) || f >= static_cast<double>(n_.size())) continue;
    const auto k = static_cast<std::size_t>(f);
    n_[k] += 1.0;
    u_[k] += ps.u[i];
    w_[k] += ps.w[i];
    uw_[k] += ps.u[i] * ps.w[i];
    if (!modelled.empty()) tau_[k] += modelled[i];
  }
  ++samples_;
}

ChannelProfile ChannelAverager::result() const {
  ChannelProfile p;
  p.samples = samples_;
  p.bin = bin_;
  p.z_ws = samples_ > 0 ? trough_ + volume_ / (samples_ * length_) : trough_;
  for (std::size_t k = 0; k < n_.size(); ++k) {
    if (n_[k] == 0.0) continue;
    const double u = u_[k] / n_[k], w = w_[k] / n_[k];
    p.z.push_back(z_min_ + (k + 0.5) * bin_);
    p.u.push_back(u);
    p.resolved.push_back(-rho_ * (uw_[k] / n_[k] - u * w));  // <(u - U)(w - W)> = <uw> - U W
    p.modelled.push_back(tau_[k] / n_[k]);
  }
  return p;
}

ColumnComparison compare_with_column(const ChannelProfile& p, const ColumnProfile& column, double rho_g_s0,
                                     double z_c) {
  ColumnComparison c;
  if (p.z.empty() || column.z.empty()) return c;
  const double surface = column.u.back(), bin = p.bin;
  double su = 0.0, ss = 0.0;
  int nu = 0, ns = 0;
  for (std::size_t k = 0; k < p.z.size(); ++k) {
    if (p.z[k] <= column.z.back()) {
      const double d = (p.u[k] - interpolate_profile(column, p.z[k])) / surface;
      su += d * d;
      ++nu;
    }
    if (p.z[k] > z_c && p.z[k] < p.z_ws - 1.5 * bin) {
      const double total = p.resolved[k] + p.modelled[k], expected = rho_g_s0 * (p.z_ws - p.z[k]);
      const double d = (total - expected) / (rho_g_s0 * (p.z_ws - z_c));
      c.stress_max = std::max(c.stress_max, std::abs(d));
      ss += d * d;
      ++ns;
    }
  }
  c.rms_u = nu > 0 ? std::sqrt(su / nu) : 0.0;
  c.stress_rms = ns > 0 ? std::sqrt(ss / ns) : 0.0;
  return c;
}

}  // namespace gs
