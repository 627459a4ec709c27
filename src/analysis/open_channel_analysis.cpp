#include "analysis/open_channel_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "analysis/grid_average.hpp"
#include "analysis/paper_cases.hpp"
#include "analysis/steadiness.hpp"
#include "case/bed_setup.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "column/column_model.hpp"
#include "io/csv_writer.hpp"
#include "io/hdf5_read.hpp"
#include "io/output_file.hpp"

namespace gs {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double uniformity_tolerance = 0.02;  // Section 5.1: depth-averaged velocities within 2 %

struct SnapshotData {
  double time = 0.0;
  std::vector<double> x, z, u, w, p, volume, phi, modelled;  // fluid particles only
};

std::vector<fs::path> snapshot_files(const fs::path& run) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(run)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("particles_") && e.path().extension() == ".h5") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(fmt::format("{}: no snapshots (particles_*.h5)", run.string()));
  return files;
}

SnapshotData read_snapshot(const fs::path& file) {
  SnapshotData s;
  s.time = io::read_root_attribute_double(file, "time");
  const auto pos = io::read_dataset(file, "position"), vel = io::read_dataset(file, "velocity");
  const auto kind = io::read_dataset(file, "kind"), p = io::read_dataset(file, "pressure");
  const auto rho = io::read_dataset(file, "density"), m = io::read_dataset(file, "mass");
  const auto phi = io::read_dataset(file, "porosity");
  std::vector<double> modelled;
  try {
    modelled = io::read_dataset(file, "modelled_shear_stress").values;
  } catch (const std::runtime_error&) {
    modelled.assign(kind.values.size(), 0.0);  // no turbulence closure
  }
  for (std::size_t i = 0; i < kind.values.size(); ++i) {
    if (kind.values[i] != 0.0) continue;
    s.x.push_back(pos.values[3 * i]);
    s.z.push_back(pos.values[3 * i + 2]);
    s.u.push_back(vel.values[3 * i]);
    s.w.push_back(vel.values[3 * i + 2]);
    s.p.push_back(p.values[i]);
    s.volume.push_back(m.values[i] / (rho.values[i] * phi.values[i]));
    s.phi.push_back(phi.values[i]);
    s.modelled.push_back(modelled[i]);
  }
  return s;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? nan : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// The discharge through one grid column: the integral over its nodes of the smoothed flux
// sum_b (m_b / rho_b) u_b W (midpoint rule).
double column_discharge(const GridColumns& g, const GridAverages& a, int c, int f_flux) {
  double q = 0.0;
  for (int j = 0; j < g.nz; ++j) q += a.sums[f_flux][static_cast<std::size_t>(c) * g.nz + j] * g.dz;
  return q;
}

// Profile points where the value is finite.
struct Profile {
  std::vector<double> z, v;
};
Profile finite_part(const std::vector<double>& z, const std::vector<double>& v) {
  Profile p;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (std::isfinite(v[i])) {
      p.z.push_back(z[i]);
      p.v.push_back(v[i]);
    }
  return p;
}

double interpolate(const std::vector<double>& z, const std::vector<double>& v, double at) {
  if (z.empty() || at < z.front() || at > z.back()) return nan;
  const auto it = std::upper_bound(z.begin(), z.end(), at);
  if (it == z.end()) return v.back();
  const std::size_t k = static_cast<std::size_t>(it - z.begin());
  if (k == 0) return v.front();
  const double s = (at - z[k - 1]) / (z[k] - z[k - 1]);
  return v[k - 1] + s * (v[k] - v[k - 1]);
}

}  // namespace

ReferenceProfile read_reference_profile(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the reference profile", csv.string()));
  ReferenceProfile r;
  r.name = csv.filename().string();
  bool header = true, has_gradient = false;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) {
      if (header) continue;
      try {
        v.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(fmt::format("{}:{}: '{}' is not a number", csv.string(), line_no, cell));
      }
    }
    if (header) {
      header = false;
      has_gradient = std::count(line.begin(), line.end(), ',') >= 2;
      continue;
    }
    if (v.size() < 2 || (has_gradient && v.size() < 3))
      throw std::runtime_error(fmt::format("{}:{}: expected z [m], u [m/s]{} per line", csv.string(), line_no,
                                           has_gradient ? ", dudz" : ""));
    if (!r.z.empty() && v[0] <= r.z.back())
      throw std::runtime_error(fmt::format("{}:{}: z must increase down the file", csv.string(), line_no));
    r.z.push_back(v[0]);
    r.u.push_back(v[1]);
    if (has_gradient) r.dudz.push_back(v[2]);
  }
  if (r.z.size() < 3) throw std::runtime_error(fmt::format("{}: fewer than three points", csv.string()));
  if (!has_gradient) r.dudz = moving_average_3(profile_gradient(r.z, r.u));
  return r;
}

OpenChannelAnalysis analyse_open_channel(const fs::path& run, const OpenChannelAnalysisOptions& options) {
  const auto c = config::CaseFile::load(run / "resolved.toml", case_schema());
  if (c.string("geometry.type") != "open_channel")
    throw std::invalid_argument(
        fmt::format("{}: analyse needs an open-channel run (geometry.type = \"open_channel\")", run.string()));
  const BedClosures bed = bed_closures(c);
  const OpenChannelSpec spec = open_channel_spec(c, bed);
  const double l0 = c.real("numerics.particle_spacing"), h = c.real("numerics.smoothing_ratio") * l0;
  const OpenChannelGeometry geo = open_channel_geometry(spec, l0);
  const FluidProperties fluid = fluid_properties(c);
  const double rho_gz = fluid.rho0 * std::abs(fluid.gz);

  OpenChannelAnalysis a;
  a.case_name = c.string("case.name");
  a.scheme = c.string("numerics.scheme");
  a.l0 = l0;
  a.window_start = options.window_start >= 0.0 ? options.window_start : c.real("analysis.window_start");
  a.window_end = options.window_end >= 0.0 ? options.window_end : c.real("analysis.window_end");
  a.x_in = geo.x_in, a.x_1 = geo.x_1, a.x_2 = geo.x_2, a.x_out = geo.x_out;
  a.x_l = geo.x_l, a.x_m = geo.x_m, a.x_r = geo.x_r;
  a.z_b = spec.z_b, a.z_t = spec.z_t, a.z_c = spec.z_c, a.z_a = 0.5 * (spec.z_t + spec.z_c);
  a.grid_spacing = c.real("analysis.grid_spacing");
  a.discharge_in = spec.discharge;

  // The grid: an even number of spacings across the zone, so that X_m is a column.
  GridColumns grid;
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * (a.x_r - a.x_l) / a.grid_spacing)));
  const double dx = (a.x_r - a.x_l) / (2 * half);
  for (int i = 0; i <= 2 * half; ++i) grid.x.push_back(a.x_l + i * dx);
  const int col_l = 0, col_m = half, col_r = 2 * half;
  grid.dz = a.grid_spacing;
  grid.z0 = a.z_b + 0.5 * grid.dz;
  grid.nz = static_cast<int>(std::ceil((geo.inflow_surface + 2.0 * l0 - a.z_b) / grid.dz));
  const bool scaled = c.string("numerics.smoothing_in_porous_media") == "scaled";
  const double max_scale = scaled ? 1.0 / std::sqrt(c.real("bed.porosity")) : 1.0;
  const double reach = 2.0 * h * max_scale;
  enum Field { U, W, UW, PHI, MODELLED, FLUX };

  const std::size_t nodes = static_cast<std::size_t>(grid.nz);
  std::vector<double> sum_u(nodes, 0.0), sum_w(nodes, 0.0), sum_uw(nodes, 0.0), sum_mod(nodes, 0.0),
      sum_phi(nodes, 0.0), sum_u_l(nodes, 0.0), sum_u_r(nodes, 0.0), zone_u(nodes, 0.0);
  std::vector<int> wet(nodes, 0), wet_l(nodes, 0), wet_r(nodes, 0), zone_wet(nodes, 0);
  std::vector<double> surface_sum(grid.x.size(), 0.0), ubar_window[3];
  std::vector<SnapshotData> window;  // zone particles of the window's snapshots, for the noise
  for (const auto& file : snapshot_files(run)) {
    SnapshotData s = read_snapshot(file);
    // The zone's particles.
    SnapshotData zone;
    zone.time = s.time;
    std::vector<double> scale, uw, flux;
    for (std::size_t b = 0; b < s.x.size(); ++b) {
      if (s.x[b] < a.x_l - reach || s.x[b] > a.x_r + reach) continue;
      zone.x.push_back(s.x[b]);
      zone.z.push_back(s.z[b]);
      zone.u.push_back(s.u[b]);
      zone.w.push_back(s.w[b]);
      zone.p.push_back(s.p[b]);
      zone.volume.push_back(s.volume[b]);
      zone.phi.push_back(s.phi[b]);
      zone.modelled.push_back(s.modelled[b]);
      scale.push_back(scaled ? std::min(max_scale, 1.0 / std::sqrt(s.phi[b])) : 1.0);
    }
    uw.resize(zone.x.size());
    flux.resize(zone.x.size());
    for (std::size_t b = 0; b < zone.x.size(); ++b) {
      uw[b] = zone.u[b] * zone.w[b];
      flux[b] = zone.phi[b] * zone.u[b];
    }
    GridParticles gp{zone.x, zone.z, zone.volume, scale, {zone.u, zone.w, uw, zone.phi, zone.modelled, flux}};
    const GridAverages avg = average_on_grid(grid, gp, h);
    double surf[3], q[3];
    const int cols[3] = {col_l, col_m, col_r};
    for (int k = 0; k < 3; ++k) {
      surf[k] = grid_surface(grid, avg, cols[k]);
      q[k] = column_discharge(grid, avg, cols[k], FLUX);
    }
    a.time.push_back(s.time);
    a.depth_series.push_back(surf[1] - a.z_b);
    a.discharge_series.push_back(q[1]);
    a.ubar_series.push_back(q[1] / (surf[1] - a.z_b));
    a.surface_x_l.push_back(surf[0]);
    a.surface_x_r.push_back(surf[2]);
    if (s.time < a.window_start - 1e-9 || s.time > a.window_end + 1e-9) continue;
    ++a.snapshots;
    for (int k = 0; k < 3; ++k) ubar_window[k].push_back(q[k] / (surf[k] - a.z_b));
    for (std::size_t col = 0; col < grid.x.size(); ++col)
      surface_sum[col] += grid_surface(grid, avg, static_cast<int>(col));
    for (std::size_t j = 0; j < nodes; ++j) {
      const std::size_t m = static_cast<std::size_t>(col_m) * nodes + j;
      if (std::isfinite(avg.fields[U][m])) {
        ++wet[j];
        sum_u[j] += avg.fields[U][m];
        sum_w[j] += avg.fields[W][m];
        sum_uw[j] += avg.fields[U][m] * avg.fields[W][m];
        sum_mod[j] += avg.fields[MODELLED][m];
        sum_phi[j] += avg.fields[PHI][m];
      }
      const std::size_t l = static_cast<std::size_t>(col_l) * nodes + j,
                        r = static_cast<std::size_t>(col_r) * nodes + j;
      if (std::isfinite(avg.fields[U][l])) ++wet_l[j], sum_u_l[j] += avg.fields[U][l];
      if (std::isfinite(avg.fields[U][r])) ++wet_r[j], sum_u_r[j] += avg.fields[U][r];
      for (std::size_t col = 0; col < grid.x.size(); ++col) {
        const double v = avg.fields[U][col * nodes + j];
        if (std::isfinite(v)) ++zone_wet[j], zone_u[j] += v;
      }
    }
    window.push_back(std::move(zone));
  }
  if (a.snapshots == 0)
    throw std::runtime_error(
        fmt::format("{}: no snapshot between t = {:g} and {:g} s (the last is at {:g} s); give "
                    "the window with --from and --to",
                    run.string(), a.window_start, a.window_end, a.time.back()));

  // Steadiness and uniformity.
  const BlockSteadiness st = block_steadiness(a.time, a.depth_series, a.ubar_series);
  a.steady_from = st.from;
  a.depth_change = st.last_change_a;
  a.velocity_change = st.last_change_b;
  a.flow_steady = a.steady_from >= 0.0 && a.steady_from <= a.window_start + 1e-9;
  a.ubar_x_l = mean(ubar_window[0]);
  a.ubar_x_m = mean(ubar_window[1]);
  a.ubar_x_r = mean(ubar_window[2]);
  const double ubar = (a.ubar_x_l + a.ubar_x_m + a.ubar_x_r) / 3.0;
  a.uniformity = std::max({std::abs(a.ubar_x_l - ubar), std::abs(a.ubar_x_m - ubar), std::abs(a.ubar_x_r - ubar)}) /
                 std::abs(ubar);
  a.uniform = a.uniformity < uniformity_tolerance;

  // Time-averaged profiles at X_m: nodes wet in every window snapshot.
  const double n = a.snapshots;
  std::vector<double> surfaces(grid.x.size());
  for (std::size_t col = 0; col < grid.x.size(); ++col) surfaces[col] = surface_sum[col] / n;
  a.z_ws = surfaces[col_m];
  a.depth = a.z_ws - a.z_b;
  a.case_depth = spec.z_ws - a.z_b;
  const std::optional<PaperCase> paper = matching_paper_case(physical_inputs(c));
  a.paper_test = paper ? paper->test : std::string();
  a.experiment_depth = paper ? paper->z_ws - a.z_b : nan;
  a.surface_fall = surfaces[col_l] - surfaces[col_r];
  a.surface_slope = a.surface_fall / (a.x_r - a.x_l);
  a.bed_slope = c.real("fluid.bed_slope");
  std::vector<double> disc;
  for (std::size_t k = 0; k < a.time.size(); ++k)
    if (a.time[k] >= a.window_start - 1e-9 && a.time[k] <= a.window_end + 1e-9) disc.push_back(a.discharge_series[k]);
  a.discharge_x_m = mean(disc);
  a.discharge_error = (a.discharge_x_m - a.discharge_in) / a.discharge_in;
  a.u_star = std::sqrt(fluid.gx * (a.z_ws - a.z_c));
  for (std::size_t j = 0; j < nodes; ++j) {
    const double zj = grid.z0 + j * grid.dz;
    a.z.push_back(zj);
    const bool ok = wet[j] == a.snapshots && zj < a.z_ws;
    const double um = sum_u[j] / n, wm = sum_w[j] / n;
    a.u.push_back(ok ? um : nan);
    a.resolved.push_back(ok ? -fluid.rho0 * (sum_uw[j] / n - um * wm) : nan);
    a.modelled.push_back(ok ? sum_mod[j] / n : nan);
    a.total.push_back(ok ? a.resolved.back() + a.modelled.back() : nan);
    a.phi.push_back(ok ? sum_phi[j] / n : nan);
    a.u_x_l.push_back(wet_l[j] == a.snapshots ? sum_u_l[j] / n : nan);
    a.u_x_r.push_back(wet_r[j] == a.snapshots ? sum_u_r[j] / n : nan);
  }
  const Profile up = finite_part(a.z, a.u);
  const std::vector<double> grad = up.z.size() >= 2 ? profile_gradient(up.z, up.v) : std::vector<double>{};
  a.dudz.assign(nodes, nan);
  for (std::size_t k = 0, j = 0; j < nodes && k < up.z.size(); ++j)
    if (a.z[j] == up.z[k]) a.dudz[j] = grad[k++];

  // The reference: a measured profile, or the column model at the run's own depth.
  ReferenceProfile ref;
  if (!options.reference_csv.empty()) {
    ref = read_reference_profile(options.reference_csv);
  } else {
    ColumnInput in = column_input(c, bed);
    in.z_ws = a.z_ws;
    const ColumnProfile col = solve_column(in);
    ref.name = fmt::format("the column model at the run's z_ws = {:.4f} m, not the experiment", a.z_ws);
    a.reference_is_column_model = true;
    ref.z = col.z;
    ref.u = col.u;
    ref.dudz = col.dudz;
  }
  a.reference = ref.name;
  try {
    a.column_depth = solve_column_for_discharge(column_input(c, bed), a.discharge_in).z_ws - a.z_b;
  } catch (const std::invalid_argument&) {
    a.column_depth = nan;  // the discharge lies beyond what the column carries at any depth
  }
  for (std::size_t j = 0; j < nodes; ++j) {
    a.u_reference.push_back(interpolate(ref.z, ref.u, a.z[j]));
    a.dudz_reference.push_back(interpolate(ref.z, ref.dudz, a.z[j]));
  }
  const Profile gp = finite_part(a.z, a.dudz);
  const double above_crest = std::nextafter(a.z_c, std::numeric_limits<double>::infinity());
  auto rmse = [&](const Profile& model, const std::vector<double>& r, double lo, double hi) {
    try {
      return layer_rmse(model.z, model.v, ref.z, r, lo, hi).value;
    } catch (const std::invalid_argument&) {
      return nan;
    }
  };
  a.rmse_u_roughness = rmse(up, ref.u, a.z_a, a.z_c);
  a.rmse_dudz_roughness = rmse(gp, ref.dudz, a.z_a, a.z_c);
  a.rmse_u_free = rmse(up, ref.u, above_crest, a.z_ws);
  a.rmse_dudz_free = rmse(gp, ref.dudz, above_crest, a.z_ws);

  // The fits (Eqs. 9 and 10); the top two nodes, which the surface truncates, are left out.
  try {
    a.log_law = fit_log_law(up.z, up.v, a.z_t, a.z_c, a.z_ws - 2.0 * grid.dz);
    a.log_law_ok = true;
    a.sigmoid = fit_sigmoid(up.z, up.v, a.z_t, a.z_c, a.log_law.u_star);
    a.sigmoid_ok = true;
  } catch (const std::exception& e) {
    a.fit_message = e.what();
  }
  if (a.log_law_ok) {
    try {
      a.sigmoid_cubic = fit_sigmoid(up.z, up.v, a.z_t, a.z_c, a.log_law.u_star, SigmoidArgument::Cubic);
      a.sigmoid_cubic_ok = true;
    } catch (const std::exception& e) {
      a.fit_message += (a.fit_message.empty() ? "" : "; ") + std::string("X + X^3: ") + e.what();
    }
  }

  // Noise over the zone's particles in the window.
  std::vector<double> zone_mean(nodes, nan);
  for (std::size_t j = 0; j < nodes; ++j)
    if (zone_wet[j] > 0) zone_mean[j] = zone_u[j] / zone_wet[j];
  const Profile zm = finite_part(a.z, zone_mean);
  double p2 = 0.0, u2 = 0.0;
  std::size_t np = 0, nu = 0;
  for (const auto& s : window)
    for (std::size_t b = 0; b < s.x.size(); ++b) {
      if (s.x[b] < a.x_l || s.x[b] > a.x_r) continue;
      const double surface = interpolate(grid.x, surfaces, s.x[b]);
      if (!(s.z[b] < surface)) continue;
      const double dp = s.p[b] - rho_gz * (surface - s.z[b]);
      p2 += dp * dp;
      ++np;
      const double ub = interpolate(zm.z, zm.v, s.z[b]);
      if (std::isfinite(ub)) {
        u2 += (s.u[b] - ub) * (s.u[b] - ub);
        ++nu;
      }
    }
  a.pressure_noise = np ? std::sqrt(p2 / np) / (rho_gz * a.depth) : nan;
  a.velocity_scatter = nu ? std::sqrt(u2 / nu) / a.u_star : nan;

  // The outlet wall: its height series from open_channel.csv (its column found by name) and, under
  // control, when the control froze (log.txt) and the latest it can.
  std::ifstream series(run / "open_channel.csv");
  std::vector<double> wall_t, wall_h;
  std::size_t column = 0;
  for (std::string line; std::getline(series, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (column == 0) {  // the header
      const auto it = std::find(cells.begin(), cells.end(), "wall_height [m]");
      if (it == cells.end()) break;
      column = static_cast<std::size_t>(it - cells.begin());
      continue;
    }
    if (cells.size() > column) {
      wall_t.push_back(std::stod(cells[0]));
      wall_h.push_back(std::stod(cells[column]));
    }
  }
  const bool controlled = c.string("outflow.control") == "auto";
  a.outlet = outlet_wall(wall_t, wall_h, a.window_start, a.window_end, controlled,
                         controlled ? wall_freeze_time(run / "log.txt") : -1.0,
                         controlled ? c.real("outflow.spin_up") + c.real("outflow.control_interval") : 0.0);
  a.wall_height = wall_t.empty() ? nan : a.outlet.height_end;
  a.steady = a.flow_steady && a.outlet.settled;
  return a;
}

void write_open_channel_analysis(const fs::path& run, const OpenChannelAnalysis& a) {
  const fs::path dir = run / "analysis";
  fs::create_directories(dir);
  auto value = [](double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"); };
  std::string t =
      fmt::format("# gravelsph analyse: the measuring zone of {} (paper Sections 5.1, 5.3-5.5)\n", run.string());
  t += fmt::format(
      "\n[run]\ncase = \"{}\"\nscheme = \"{}\"\nl0 = {}\nwindow_start = {}\nwindow_end = {}\nsnapshots = {}\n",
      a.case_name, a.scheme, value(a.l0), value(a.window_start), value(a.window_end), a.snapshots);
  t += fmt::format(
      "\n[zone]\nx_in = {}\nx_1 = {}\nx_2 = {}\nx_out = {}\nx_l = {}\nx_m = {}\nx_r = {}\nz_b = {}\nz_t = {}\nz_c = "
      "{}\nz_a = {}\nz_ws = {}\ngrid_spacing = {}\n",
      value(a.x_in), value(a.x_1), value(a.x_2), value(a.x_out), value(a.x_l), value(a.x_m), value(a.x_r), value(a.z_b),
      value(a.z_t), value(a.z_c), value(a.z_a), value(a.z_ws), value(a.grid_spacing));
  t += fmt::format(
      "\n[steadiness]\nsteady = {}\nflow_steady = {}\nsteady_from = {}\ndepth_change = {}\nvelocity_change = {}\n",
      a.steady, a.flow_steady, value(a.steady_from), value(a.depth_change), value(a.velocity_change));
  t += fmt::format(
      "\n[outlet_wall]\ncontrol = \"{}\"\nheight_start = {}\nheight_end = {}\nchange = {}\nlast_change = {}\n"
      "last_change_at = {}\nfrozen_at = {}\nsettled = {}\n",
      a.outlet.controlled ? "auto" : "fixed", value(a.outlet.height_start), value(a.outlet.height_end),
      value(a.outlet.change), value(a.outlet.last_change), value(a.outlet.last_change_at), value(a.outlet.frozen_at),
      a.outlet.settled);
  t += fmt::format("\n[uniformity]\nubar_x_l = {}\nubar_x_m = {}\nubar_x_r = {}\ndifference = {}\nuniform = {}\n",
                   value(a.ubar_x_l), value(a.ubar_x_m), value(a.ubar_x_r), value(a.uniformity), a.uniform);
  t += fmt::format(
      "\n[flow]\ndepth = {}\ncase_depth = {}\ncolumn_depth = {}\nexperiment_depth = {}\nsurface_fall = "
      "{}\nsurface_slope = {}\nbed_slope = {}\n"
      "discharge_x_m = {}\ndischarge_in = {}\ndischarge_error = {}\nwall_height = {}\nu_star = {}\n",
      value(a.depth), value(a.case_depth), value(a.column_depth), value(a.experiment_depth), value(a.surface_fall),
      value(a.surface_slope), value(a.bed_slope), value(a.discharge_x_m), value(a.discharge_in),
      value(a.discharge_error), value(a.wall_height), value(a.u_star));
  t += fmt::format("\n[paper]\ntest = \"{}\"\ntolerance = \"{}\"\n", a.paper_test, paper_match_tolerance());
  if (a.log_law_ok)
    t += fmt::format("\n[log_law]\nz_d = {}\nrelative_z_d = {}\nu_star = {}\nr2 = {}\npoints = {}\n",
                     value(a.log_law.z_d), value(a.log_law.relative_z_d), value(a.log_law.u_star), value(a.log_law.r2),
                     a.log_law.points);
  if (a.sigmoid_ok)
    t += fmt::format("\n[sigmoid]\nalpha = {}\nbeta = {}\nr2_lower = {}\nr2_upper = {}\nr2 = {}\n",
                     value(a.sigmoid.alpha), value(a.sigmoid.beta), value(a.sigmoid.r2_lower),
                     value(a.sigmoid.r2_upper), value(a.sigmoid.r2));
  if (a.sigmoid_cubic_ok)
    t += fmt::format("\n[sigmoid_cubic]\nalpha = {}\nbeta = {}\nr2_lower = {}\nr2_upper = {}\nr2 = {}\n",
                     value(a.sigmoid_cubic.alpha), value(a.sigmoid_cubic.beta), value(a.sigmoid_cubic.r2_lower),
                     value(a.sigmoid_cubic.r2_upper), value(a.sigmoid_cubic.r2));
  if (!a.fit_message.empty()) t += fmt::format("# fits: {}\n", a.fit_message);
  t += fmt::format(
      "\n[rmse]\nreference = \"{}\"\nreference_kind = \"{}\"\nu_roughness = {}\ndudz_roughness = {}\nu_free = "
      "{}\ndudz_free = {}\n",
      a.reference, a.reference_is_column_model ? "column_model" : "measured", value(a.rmse_u_roughness),
      value(a.rmse_dudz_roughness), value(a.rmse_u_free), value(a.rmse_dudz_free));
  t += fmt::format("\n[noise]\npressure = {}\nvelocity = {}\n", value(a.pressure_noise), value(a.velocity_scatter));
  io::replace_file(dir / "summary.toml", t);

  io::CsvWriter prof(
      dir / "profiles.csv",
      {"z [m]", "u [m/s]", "dudz [1/s]", "resolved_stress [Pa]", "modelled_stress [Pa]", "total_stress [Pa]",
       "u_x_l [m/s]", "u_x_r [m/s]", "porosity [-]", "u_reference [m/s]", "dudz_reference [1/s]"},
      fmt::format("time-averaged profiles at X_m = {:.4g} m over {:g} to {:g} s; reference: {}", a.x_m, a.window_start,
                  a.window_end, a.reference));
  for (std::size_t j = 0; j < a.z.size(); ++j)
    prof.row({a.z[j], a.u[j], a.dudz[j], a.resolved[j], a.modelled[j], a.total[j], a.u_x_l[j], a.u_x_r[j], a.phi[j],
              a.u_reference[j], a.dudz_reference[j]});
  io::CsvWriter ser(
      dir / "series.csv",
      {"time [s]", "depth_x_m [m]", "ubar_x_m [m/s]", "discharge_x_m [m^2/s]", "surface_x_l [m]", "surface_x_r [m]"},
      "per snapshot: depth, depth-averaged velocity and discharge at X_m; surface at X_l and X_r");
  for (std::size_t k = 0; k < a.time.size(); ++k)
    ser.row(
        {a.time[k], a.depth_series[k], a.ubar_series[k], a.discharge_series[k], a.surface_x_l[k], a.surface_x_r[k]});
}

std::string describe(const OpenChannelAnalysis& a) {
  // A value the analysis could not compute is named as such, never printed as a number.
  auto pct = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f} %", 100.0 * v) : std::string("n/a"); };
  auto num = [](double v, const char* unit, int digits) {
    return std::isfinite(v) ? fmt::format("{:.{}f} {}", v, digits, unit) : std::string("n/a");
  };
  std::string s = fmt::format("{} ({}), window {:g} to {:g} s ({} snapshots)\n", a.case_name, a.scheme, a.window_start,
                              a.window_end, a.snapshots);
  const std::string since = a.steady_from >= 0.0 ? fmt::format("steady from t = {:.3g} s", a.steady_from)
                                                 : fmt::format("not steady over any {:g} s blocks to the end", block_span);
  std::string wall;
  if (!a.outlet.controlled)
    wall = fmt::format("outlet wall fixed at H_ow = {}", num(a.outlet.height_end, "m", 4));
  else if (a.outlet.settled)
    wall = fmt::format("outlet wall settled at H_ow = {} (its control froze at t = {:.3g} s)",
                       num(a.outlet.height_end, "m", 4), a.outlet.frozen_at);
  else
    wall = fmt::format("outlet wall still under control, H_ow moved by {} over the window to {}{}",
                       num(1e3 * a.outlet.change, "mm", 1), num(a.outlet.height_end, "m", 4),
                       a.outlet.last_change_at >= 0.0 ? fmt::format(", its last change {:+.1f} mm at t = {:.3g} s",
                                                                    1e3 * a.outlet.last_change, a.outlet.last_change_at)
                                                      : std::string(", unchanged so far"));
  s += fmt::format("  steady: {} (flow {}; {}; last changes depth {}, velocity {})\n", a.steady ? "yes" : "no", since,
                   wall, pct(a.depth_change), pct(a.velocity_change));
  s +=
      fmt::format("  uniform: {} (depth-averaged velocity at X_l, X_m, X_r {}, {}, {}; {})\n", a.uniform ? "yes" : "no",
                  num(a.ubar_x_l, "m/s", 4), num(a.ubar_x_m, "m/s", 4), num(a.ubar_x_r, "m/s", 4), pct(a.uniformity));
  s += fmt::format("  depth {} (z_ws = {}), discharge at X_m {} against q = {:.5f} m^2/s ({})\n", num(a.depth, "m", 4),
                   num(a.z_ws, "m", 4), num(a.discharge_x_m, "m^2/s", 5), a.discharge_in, pct(a.discharge_error));
  s += fmt::format("  depth against: the column model's normal depth for q, {}; the case's water surface, {}",
                   num(a.column_depth, "m", 4), num(a.case_depth, "m", 4));
  s += a.paper_test.empty()
           ? std::string("; the paper has no test with this run's inputs\n")
           : fmt::format("; the experiment's ({}, Table 1), {}\n", a.paper_test, num(a.experiment_depth, "m", 4));
  if (std::isfinite(a.surface_fall))
    s += fmt::format("  surface {} {:.1f} mm from X_l to X_r (slope {:.2g}, the bed's {:.2g})\n",
                     a.surface_fall < 0.0 ? "rises" : "falls", 1e3 * std::abs(a.surface_fall), a.surface_slope,
                     a.bed_slope);
  if (a.log_law_ok)
    s += fmt::format("  log law: (z_d - z_t)/Delta_s = {:.3f}, u* = {:.4f} m/s, R^2 = {:.4f}\n", a.log_law.relative_z_d,
                     a.log_law.u_star, a.log_law.r2);
  if (a.sigmoid_ok)
    s += fmt::format("  sigmoid: alpha = {:.3f}, beta = {:.3f}, R^2 lower {:.3f}, upper {:.3f}\n", a.sigmoid.alpha,
                     a.sigmoid.beta, a.sigmoid.r2_lower, a.sigmoid.r2_upper);
  if (a.sigmoid_cubic_ok)
    s += fmt::format("  sigmoid with X + X^3: alpha = {:.3f}, beta = {:.3f}, R^2 lower {:.3f}, upper {:.3f}\n",
                     a.sigmoid_cubic.alpha, a.sigmoid_cubic.beta, a.sigmoid_cubic.r2_lower, a.sigmoid_cubic.r2_upper);
  if (!a.fit_message.empty()) s += "  fits: " + a.fit_message + "\n";
  s += fmt::format("  RMSE against {}: roughness layer u {}, du/dz {}; free flow u {}, du/dz {}\n", a.reference,
                   num(a.rmse_u_roughness, "m/s", 4), num(a.rmse_dudz_roughness, "1/s", 3),
                   num(a.rmse_u_free, "m/s", 4), num(a.rmse_dudz_free, "1/s", 3));
  s += fmt::format("  noise: pressure {} of rho g (z_ws - z_b), velocity scatter {} of u*", pct(a.pressure_noise),
                   pct(a.velocity_scatter));
  return s;
}

}  // namespace gs
