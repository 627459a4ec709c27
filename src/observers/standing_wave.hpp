#pragma once
// The first standing-wave mode of a closed tank (geometry.type = "standing_wave"): linear theory, the
// surface gauges a run records and the fit of period and decay to their series.
//
// Theory (Lamb 1932, Sections 227 and 348-351): eta = A cos(k x) cos(omega t), k = pi / L,
// omega^2 = g k tanh(k H). Viscosity takes the wave energy E = rho g A^2 L / 4 (per unit width) as
// exp(-gamma t), the amplitude as exp(-gamma t / 2). In the bulk, with free-slip walls, gamma = 4 nu k^2.
// No-slip walls add the dissipation of their Stokes layers, rho U^2 sqrt(nu omega / 8) per unit area
// for a tangential velocity amplitude U outside the layer: on the floor
//   gamma_floor = 2 (omega^2 / g) sqrt(nu omega / 8) / sinh^2(k H),
// on the two end walls
//   gamma_ends = 8 (omega^2 / g) sqrt(nu omega / 8) (sinh(2 k H) / (4 k) - H / 2) / (L sinh^2(k H)).
#include <vector>

#include "sim/runner.hpp"

namespace gs {

struct StandingWaveTheory {
  double k = 0.0, omega = 0.0, period = 0.0;
  double bulk_energy_rate = 0.0;     // 4 nu k^2, 1/s
  double no_slip_energy_rate = 0.0;  // the bulk's plus the floor's and the end walls' Stokes layers, 1/s
  double wave_energy = 0.0;          // rho g A^2 L / 4, J per m of width
};
StandingWaveTheory standing_wave_theory(double length, double depth, double amplitude, double g, double nu, double rho);

// The gauges sit at x = L/8 and 7L/8, where the elevation is cos(pi/8) = 0.92 of the wall's, clear of
// the walls' truncated kernels at any resolution. Their difference cancels a change of the mean level
// (WCSPH's compression, ISPH's volume drift) and carries the mode alone.
constexpr double gauge_fraction = 0.125;
// standing_wave.csv: the water level at the two gauges, "surface_left [m]" and "surface_right [m]".
Observer standing_wave_observer(double length);

struct StandingWaveFit {
  double period = 0.0;  // s; NaN with fewer than two zero crossings
  int crossings = 0;    // zero crossings of the gauges' difference
  // Decay rates from least-squares fits of the log of the successive extremes, 1/s; NaN with fewer
  // than three extremes. Energy from the gauges is twice the amplitude's rate.
  double amplitude_rate = 0.0, kinetic_energy_rate = 0.0;
  double first_extreme = 0.0;  // |difference| at t = 0, m
};
// difference: surface_left - surface_right at the times; kinetic: the kinetic energy at the same times.
// The period is twice the mean spacing of the zero crossings (linearly interpolated; a sign change
// counts once |d| has reached a third of the last extreme since the last crossing); the extremes of
// the difference are its largest |value| between crossings (and at t = 0), those of the kinetic energy
// its largest value between the difference's extremes.
StandingWaveFit fit_standing_wave(const std::vector<double>& time, const std::vector<double>& difference,
                                  const std::vector<double>& kinetic);

}  // namespace gs
