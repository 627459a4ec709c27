#pragma once
// The analysis of a standing-wave run (geometry.type = "standing_wave") from its series: the period
// from the gauges of standing_wave.csv against linear theory, the decay of the wave's amplitude and
// kinetic energy against the viscous rates, the mechanical energy that diagnostics.csv records
// (kinetic + potential) lost over the run as a fraction of the linear wave energy rho g A^2 L / 4, and
// the drift of the mean water level.
#include <filesystem>
#include <string>

#include "observers/standing_wave.hpp"

namespace gs {

struct StandingWaveAnalysis {
  std::string case_name, scheme;
  double l0 = 0.0, end_time = 0.0, nu = 0.0;
  StandingWaveTheory theory;
  StandingWaveFit fit;
  double period_error = 0.0;              // fit.period / theory.period - 1
  double energy_rate_from_surface = 0.0;  // 2 fit.amplitude_rate, 1/s
  double mechanical_energy_loss = 0.0;    // (E(0) - E(end)) / theory.wave_energy
  // The gauges' mean level at the end less at the start, m: the fluid's volume change (WCSPH's
  // compression, ISPH's volume drift), which the mode itself leaves at zero.
  double level_change = 0.0;
};

StandingWaveAnalysis analyse_standing_wave(const std::filesystem::path& run);

// Writes run/analysis/summary.toml.
void write_standing_wave_analysis(const std::filesystem::path& run, const StandingWaveAnalysis& a);

// A few lines for the terminal.
std::string describe(const StandingWaveAnalysis& a);

}  // namespace gs
