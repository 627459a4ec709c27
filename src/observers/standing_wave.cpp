#include "observers/standing_wave.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "observers/water_level.hpp"

namespace gs {

StandingWaveTheory standing_wave_theory(double L, double H, double A, double g, double nu, double rho) {
  StandingWaveTheory t;
  t.k = std::numbers::pi / L;
  t.omega = std::sqrt(g * t.k * std::tanh(t.k * H));
  t.period = 2.0 * std::numbers::pi / t.omega;
  t.bulk_energy_rate = 4.0 * nu * t.k * t.k;
  const double layer = (t.omega * t.omega / g) * std::sqrt(nu * t.omega / 8.0) / std::pow(std::sinh(t.k * H), 2);
  const double floor_rate = 2.0 * layer;
  const double ends_rate = 8.0 * layer * (std::sinh(2.0 * t.k * H) / (4.0 * t.k) - 0.5 * H) / L;
  t.no_slip_energy_rate = t.bulk_energy_rate + floor_rate + ends_rate;
  t.wave_energy = 0.25 * rho * g * A * A * L;
  return t;
}

Observer standing_wave_observer(double length) {
  const double left = gauge_fraction * length, right = (1.0 - gauge_fraction) * length;
  return {"standing_wave.csv",
          {"surface_left [m]", "surface_right [m]"},
          [=](const SimState& s) {
            return std::vector<double>{water_level(s, left, 0.0), water_level(s, right, 0.0)};
          },
          {}};
}

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Slope of the least-squares line through (x, log y); NaN with fewer than three points.
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return nan;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double ly = std::log(y[i]);
    sx += x[i];
    sy += ly;
    sxx += x[i] * x[i];
    sxy += x[i] * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

StandingWaveFit fit_standing_wave(const std::vector<double>& t, const std::vector<double>& d,
                                  const std::vector<double>& kinetic) {
  StandingWaveFit f;
  if (t.empty()) {
    f.period = f.amplitude_rate = f.kinetic_energy_rate = nan;
    return f;
  }
  f.first_extreme = std::abs(d.front());
  // Zero crossings, and the largest |d| before each (from the previous crossing, or t = 0).
  std::vector<double> crossings, peak_t{t.front()}, peak{std::abs(d.front())};
  std::vector<std::size_t> peak_index{0};
  double best = 0.0;
  std::size_t best_i = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (std::abs(d[i]) > best) {
      best = std::abs(d[i]);
      best_i = i;
    }
    // A crossing counts once |d| has risen to a third of the last extreme since the one before, so that
    // the surface's jitter about zero counts once.
    if ((d[i - 1] > 0.0) != (d[i] > 0.0) && best > peak.back() / 3.0) {
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * d[i - 1] / (d[i - 1] - d[i]));
      if (crossings.size() > 1) {  // the first interval's extreme is the one at t = 0
        peak_t.push_back(t[best_i]);
        peak.push_back(best);
        peak_index.push_back(best_i);
      }
      best = 0.0;
    }
  }
  f.crossings = static_cast<int>(crossings.size());
  f.period = crossings.size() >= 2
                 ? 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1)
                 : nan;
  f.amplitude_rate = -log_slope(peak_t, peak);
  // Kinetic energy peaks between consecutive extremes of d, where d crosses zero.
  std::vector<double> kt, kv;
  for (std::size_t p = 1; p < peak_index.size(); ++p) {
    std::size_t top = peak_index[p - 1];
    for (std::size_t i = peak_index[p - 1]; i <= peak_index[p]; ++i)
      if (kinetic[i] > kinetic[top]) top = i;
    kt.push_back(t[top]);
    kv.push_back(kinetic[top]);
  }
  f.kinetic_energy_rate = -log_slope(kt, kv);
  return f;
}

}  // namespace gs
