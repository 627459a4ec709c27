#include "analysis/standing_wave_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "config/case_file.hpp"
#include "io/csv_reader.hpp"
#include "io/output_file.hpp"

namespace gs {

namespace fs = std::filesystem;

StandingWaveAnalysis analyse_standing_wave(const fs::path& run) {
  const auto c = config::CaseFile::load(run / "resolved.toml", case_schema());
  if (c.string("geometry.type") != "standing_wave")
    throw std::invalid_argument(
        fmt::format("{}: not a standing-wave run (geometry.type = \"standing_wave\")", run.string()));
  const FluidProperties fluid = fluid_properties(c);
  StandingWaveAnalysis a;
  a.case_name = c.string("case.name");
  a.scheme = c.string("numerics.scheme");
  a.l0 = c.real("numerics.particle_spacing");
  a.nu = fluid.nu;
  a.theory = standing_wave_theory(c.real("geometry.tank_length"), c.real("geometry.mean_depth"),
                                  c.real("geometry.wave_amplitude"), std::abs(fluid.gz), fluid.nu, fluid.rho0);
  const io::CsvTable gauges(run / "standing_wave.csv"), diagnostics(run / "diagnostics.csv");
  const auto& t = gauges.column("time [s]");
  const auto& left = gauges.column("surface_left [m]");
  const auto& right = gauges.column("surface_right [m]");
  const auto& kinetic = diagnostics.column("kinetic_energy [J/m]");
  const auto& total = diagnostics.column("total_energy [J/m]");
  if (kinetic.size() != t.size())
    throw std::runtime_error(fmt::format("{}: standing_wave.csv and diagnostics.csv have {} and {} rows", run.string(),
                                         t.size(), kinetic.size()));
  std::vector<double> difference(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) difference[i] = left[i] - right[i];
  a.fit = fit_standing_wave(t, difference, kinetic);
  a.end_time = t.empty() ? 0.0 : t.back();
  a.period_error = a.fit.period / a.theory.period - 1.0;
  a.energy_rate_from_surface = 2.0 * a.fit.amplitude_rate;
  a.mechanical_energy_loss = total.empty() ? 0.0 : (total.front() - total.back()) / a.theory.wave_energy;
  a.level_change = t.empty() ? 0.0 : 0.5 * (left.back() + right.back() - left.front() - right.front());
  return a;
}

void write_standing_wave_analysis(const fs::path& run, const StandingWaveAnalysis& a) {
  const fs::path dir = run / "analysis";
  fs::create_directories(dir);
  auto value = [](double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"); };
  std::string t = fmt::format("# gravelsph analyse: the standing wave of {} against linear theory\n", run.string());
  t += fmt::format("\n[run]\ncase = \"{}\"\nscheme = \"{}\"\nl0 = {}\nend_time = {}\nkinematic_viscosity = {}\n",
                   a.case_name, a.scheme, value(a.l0), value(a.end_time), value(a.nu));
  t += fmt::format(
      "\n[theory]\nk = {}\nomega = {}\nperiod = {}\nwave_energy = {}\nbulk_energy_rate = {}\nno_slip_energy_rate = "
      "{}\n",
      value(a.theory.k), value(a.theory.omega), value(a.theory.period), value(a.theory.wave_energy),
      value(a.theory.bulk_energy_rate), value(a.theory.no_slip_energy_rate));
  t += fmt::format(
      "\n[standing_wave]\nperiod = {}\nperiod_error = {}\ncrossings = {}\nfirst_extreme = {}\namplitude_rate = {}\n"
      "energy_rate_from_surface = {}\nkinetic_energy_rate = {}\nmechanical_energy_loss = {}\nlevel_change = {}\n",
      value(a.fit.period), value(a.period_error), a.fit.crossings, value(a.fit.first_extreme),
      value(a.fit.amplitude_rate), value(a.energy_rate_from_surface), value(a.fit.kinetic_energy_rate),
      value(a.mechanical_energy_loss), value(a.level_change));
  io::replace_file(dir / "summary.toml", t);
}

std::string describe(const StandingWaveAnalysis& a) {
  std::string s = fmt::format("{} ({}), l0 = {:g} m, to t = {:.3g} s\n", a.case_name, a.scheme, a.l0, a.end_time);
  s += fmt::format("  period {:.4f} s against linear theory {:.4f} s ({:+.2f} %, {} zero crossings)\n", a.fit.period,
                   a.theory.period, 100.0 * a.period_error, a.fit.crossings);
  s += fmt::format(
      "  energy decay rate {:.4g} 1/s from the surface, {:.4g} 1/s from the kinetic energy; viscous theory "
      "{:.4g} 1/s (bulk, free-slip walls), {:.4g} 1/s (with no-slip walls' Stokes layers)\n",
      a.energy_rate_from_surface, a.fit.kinetic_energy_rate, a.theory.bulk_energy_rate, a.theory.no_slip_energy_rate);
  s += fmt::format(
      "  mechanical energy lost over the run: {:.3g} of the linear wave energy {:.4g} J/m; mean level "
      "changed by {:+.3g} mm",
      a.mechanical_energy_loss, a.theory.wave_energy, 1e3 * a.level_change);
  return s;
}

}  // namespace gs
