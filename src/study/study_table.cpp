#include "study/study_table.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "io/csv_reader.hpp"
#include "io/output_file.hpp"

namespace gs::study {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Each column and where its value comes from: a TOML file of the run folder and a dotted key in it.
struct Source {
  const char* column;
  const char* file;  // relative to the run folder; nullptr: computed
  const char* key;
};

const std::vector<Source>& sources() {
  static const std::vector<Source> s{
      {"l0 [m]", "resolved.toml", "numerics.particle_spacing"},
      {"end_time [s]", "summary.toml", "end_time"},
      {"steps", "summary.toml", "steps"},
      {"wall_seconds [s]", "summary.toml", "wall_seconds"},
      {"max_density_variation [-]", "summary.toml", "max_density_variation"},
      {"max_wall_density_variation [-]", "summary.toml", "max_wall_density_variation"},
      {"mass_drift [-]", nullptr, nullptr},
      {"steady_from [s]", "analysis/summary.toml", "steadiness.steady_from"},
      {"uniformity [-]", "analysis/summary.toml", "uniformity.difference"},
      {"depth [m]", "analysis/summary.toml", "flow.depth"},
      {"column_depth [m]", "analysis/summary.toml", "flow.column_depth"},
      {"experiment_depth [m]", "analysis/summary.toml", "flow.experiment_depth"},
      {"surface_fall [m]", "analysis/summary.toml", "flow.surface_fall"},
      {"discharge_error [-]", "analysis/summary.toml", "flow.discharge_error"},
      {"wall_height [m]", "analysis/summary.toml", "flow.wall_height"},
      {"pressure_noise [-]", "analysis/summary.toml", "noise.pressure"},
      {"velocity_noise [-]", "analysis/summary.toml", "noise.velocity"},
      {"rmse_u_roughness [m/s]", "analysis/summary.toml", "rmse.u_roughness"},
      {"rmse_u_free [m/s]", "analysis/summary.toml", "rmse.u_free"},
      {"rmse_dudz_roughness [1/s]", "analysis/summary.toml", "rmse.dudz_roughness"},
      {"rmse_dudz_free [1/s]", "analysis/summary.toml", "rmse.dudz_free"},
      {"log_law_relative_z_d [-]", "analysis/summary.toml", "log_law.relative_z_d"},
      {"log_law_u_star [m/s]", "analysis/summary.toml", "log_law.u_star"},
      {"log_law_r2 [-]", "analysis/summary.toml", "log_law.r2"},
      {"sigmoid_alpha [-]", "analysis/summary.toml", "sigmoid.alpha"},
      {"sigmoid_beta [-]", "analysis/summary.toml", "sigmoid.beta"},
      {"sigmoid_r2_lower [-]", "analysis/summary.toml", "sigmoid.r2_lower"},
      {"sigmoid_r2_upper [-]", "analysis/summary.toml", "sigmoid.r2_upper"},
      {"sigmoid_cubic_r2_lower [-]", "analysis/summary.toml", "sigmoid_cubic.r2_lower"},
      {"sigmoid_cubic_r2_upper [-]", "analysis/summary.toml", "sigmoid_cubic.r2_upper"},
      {"period [s]", "analysis/summary.toml", "standing_wave.period"},
      {"period_theory [s]", "analysis/summary.toml", "theory.period"},
      {"period_error [-]", "analysis/summary.toml", "standing_wave.period_error"},
      {"energy_rate_surface [1/s]", "analysis/summary.toml", "standing_wave.energy_rate_from_surface"},
      {"energy_rate_kinetic [1/s]", "analysis/summary.toml", "standing_wave.kinetic_energy_rate"},
      {"energy_rate_viscous_bulk [1/s]", "analysis/summary.toml", "theory.bulk_energy_rate"},
      {"energy_rate_viscous_no_slip [1/s]", "analysis/summary.toml", "theory.no_slip_energy_rate"},
      {"mechanical_energy_loss [-]", "analysis/summary.toml", "standing_wave.mechanical_energy_loss"},
      {"level_change [m]", "analysis/summary.toml", "standing_wave.level_change"},
  };
  return s;
}

std::optional<toml::table> read_toml(const fs::path& file) {
  if (!fs::exists(file)) return std::nullopt;
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

double number(const std::optional<toml::table>& t, const char* key) {
  if (!t) return nan;
  const auto node = t->at_path(key);
  if (const auto v = node.value<double>()) return *v;
  if (const auto s = node.value<std::string>(); s && *s == "nan") return nan;
  return nan;
}

std::string text(const std::optional<toml::table>& t, const char* key) {
  return t ? t->at_path(key).value_or(std::string()) : std::string();
}

// Open channel: the largest |mass balance| over the fluid mass (open_channel.csv); otherwise the
// relative change of the fluid mass from the first row of diagnostics.csv to the last.
double mass_drift(const fs::path& run) {
  try {
    if (fs::exists(run / "open_channel.csv")) {
      const io::CsvTable t(run / "open_channel.csv");
      const auto &balance = t.column("mass_balance [kg/m]"), &held = t.column("fluid_mass [kg/m]");
      double worst = 0.0;
      for (std::size_t i = 0; i < balance.size(); ++i) worst = std::max(worst, std::abs(balance[i]) / held[i]);
      return balance.empty() ? nan : worst;
    }
    if (fs::exists(run / "diagnostics.csv")) {
      const io::CsvTable t(run / "diagnostics.csv");
      const auto& m = t.column("fluid_mass [kg/m]");
      return m.empty() ? nan : m.back() / m.front() - 1.0;
    }
  } catch (const std::exception&) {
    // a series of another version: no figure
  }
  return nan;
}

}  // namespace

const std::vector<std::string>& table_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> out;
    for (const auto& s : sources()) out.emplace_back(s.column);
    return out;
  }();
  return c;
}

TableRow table_row(const std::string& variant, const std::string& status, const fs::path& run) {
  TableRow row{variant, status, "", "", "", {}};
  std::map<std::string, std::optional<toml::table>> files;
  for (const char* f : {"resolved.toml", "summary.toml", "analysis/summary.toml"}) files[f] = read_toml(run / f);
  row.case_name = text(files["resolved.toml"], "case.name");
  row.geometry = text(files["resolved.toml"], "geometry.type");
  row.scheme = text(files["resolved.toml"], "numerics.scheme");
  for (const auto& s : sources()) row.values.push_back(s.file ? number(files[s.file], s.key) : mass_drift(run));
  return row;
}

void write_table(const fs::path& file, const std::vector<TableRow>& rows) {
  std::string out = "variant,status,case,geometry,scheme";
  for (const auto& c : table_columns()) out += ',' + c;
  out += '\n';
  for (const auto& r : rows) {
    out += fmt::format("{},{},{},{},{}", r.variant, r.status, r.case_name, r.geometry, r.scheme);
    for (const double v : r.values) out += ',' + (std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"));
    out += '\n';
  }
  io::replace_file(file, out);
}

}  // namespace gs::study
