#include "case/setup.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "case/bed_setup.hpp"
#include "case/run_length.hpp"
#include "case/shapes_setup.hpp"
#include "case/validation.hpp"
#include "column/column_model.hpp"
#include "geometry/layouts.hpp"
#include "geometry/open_channel.hpp"
#include "geometry/shapes_layout.hpp"
#include "observers/dam_break.hpp"
#include "observers/open_channel_series.hpp"
#include "observers/standing_wave.hpp"
#include "sim/styles.hpp"

namespace gs {

FluidProperties fluid_properties(const config::CaseFile& c) {
  FluidProperties f;
  f.rho0 = c.real("fluid.density");
  f.nu = c.real("fluid.kinematic_viscosity");
  const double g = c.real("fluid.gravity"), s0 = c.real("fluid.bed_slope");
  const auto& extra = c.real_array("fluid.body_force");
  if (extra.size() != 2) throw config::CaseError({c.locate("fluid.body_force", "must have two components [x, z]")});
  const double n = std::sqrt(1.0 + s0 * s0);
  f.gx = g * s0 / n + extra[0];
  f.gz = -g / n + extra[1];
  return f;
}

namespace {

// The largest h_a / h of the case: 1/sqrt(phi0) when the smoothing length scales in a porous medium.
double largest_smoothing_scale(const config::CaseFile& c) {
  if (!c.applies("numerics.smoothing_in_porous_media") || c.string("numerics.smoothing_in_porous_media") != "scaled")
    return 1.0;
  if (c.string("geometry.type") == "shapes") return 1.0 / std::sqrt(smallest_zone_porosity(c));
  return 1.0 / std::sqrt(c.real("bed.porosity"));
}

double ergun_speed(const DragLaw::Coefficients& k, double f) {
  if (k.kd == 0.0) return k.kv > 0.0 ? f / k.kv : 0.0;
  return (-k.kv + std::sqrt(k.kv * k.kv + 4.0 * k.kd * f)) / (2.0 * k.kd);
}

constexpr double max_particles = 5.0e7;  // about 10 GB at the solver's ~200 bytes per particle

// Checks that involve several keys, each reported at the key it concerns; all are collected
// and thrown together, like the schema's own errors.
void check_consistency(const config::CaseFile& c) {
  std::vector<config::Diagnostic> errors;
  const double l0 = c.real("numerics.particle_spacing");
  const double h = c.real("numerics.smoothing_ratio") * l0;
  const std::string& type = c.string("geometry.type");
  for (const char* key :
       {"geometry.column_width", "geometry.column_height", "geometry.tank_length", "geometry.tank_height",
        "geometry.water_depth", "geometry.channel_height", "geometry.channel_length", "geometry.box_length"}) {
    if (!c.applies(key) || is_lattice_multiple(c.real(key), l0)) continue;
    const double n = std::floor(c.real(key) / l0);
    errors.push_back(c.locate(key, fmt::format("{:.6g} m is not a whole number of particle spacings l0 = {:.6g} m "
                                               "(nearest: {:.6g} m or {:.6g} m)",
                                               c.real(key), l0, std::max(1.0, n) * l0, (n + 1) * l0)));
  }
  if (c.boolean("wcsph.hydrostatic_split") && !c.given("wcsph.hydrostatic_split_level"))
    errors.push_back(
        c.locate("wcsph.hydrostatic_split", "is on: give wcsph.hydrostatic_split_level, the level z_s in m"));
  const auto layers = c.integer("geometry.wall_layers");
  // A wall particle and a fluid particle of smoothing length h_f reach each other within h + h_f.
  const double support = h * (1.0 + largest_smoothing_scale(c));
  const auto needed = static_cast<std::int64_t>(std::ceil(support / l0 - 1e-9));
  if (layers < needed)
    errors.push_back(c.locate("geometry.wall_layers",
                              fmt::format("{} layers leave the kernel support ({:.3g} l0) of fluid next to a wall "
                                          "truncated; at least {} are needed",
                                          layers, support / l0, needed)));
  double area = 0.0;
  if (type == "dam_break" || type == "still_water" || type == "standing_wave") {
    const double L = c.real("geometry.tank_length"), H = c.real("geometry.tank_height");
    const char* inner = type == "dam_break"     ? "geometry.column_height"
                        : type == "still_water" ? "geometry.water_depth"
                                                : "geometry.mean_depth";
    if (type == "standing_wave" && std::floor(c.real(inner) / l0 + 1e-6) < 2)
      errors.push_back(c.locate(
          inner, fmt::format("{:.6g} m holds fewer than 2 rows of particles at l0 = {:.6g} m", c.real(inner), l0)));
    if (type == "standing_wave" && c.real("geometry.wave_amplitude") >= 0.5 * c.real(inner))
      errors.push_back(c.locate("geometry.wave_amplitude",
                                fmt::format("{:.6g} m is not below half of geometry.mean_depth = {:.6g} m",
                                            c.real("geometry.wave_amplitude"), c.real(inner))));
    else if (type == "standing_wave" && c.real(inner) + c.real("geometry.wave_amplitude") > H)
      errors.push_back(c.locate("geometry.tank_height",
                                fmt::format("{:.6g} m is lower than the crest mean_depth + wave_amplitude = {:.6g} m",
                                            H, c.real(inner) + c.real("geometry.wave_amplitude"))));
    else if (c.real(inner) > H)
      errors.push_back(c.locate("geometry.tank_height",
                                fmt::format("{:.6g} m is lower than {} = {:.6g} m", H, inner, c.real(inner))));
    if (type == "dam_break" && c.real("geometry.column_width") >= L)
      errors.push_back(c.locate("geometry.column_width", fmt::format("{:.6g} m leaves no room in a tank {:.6g} m long",
                                                                     c.real("geometry.column_width"), L)));
    area = (L + 2.0 * layers * l0) * (H + layers * l0);
  } else if (type == "shapes") {
    area = (c.real("geometry.tank_length") + 2.0 * layers * l0) * (c.real("geometry.tank_height") + layers * l0) /
           smallest_zone_porosity(c);
  } else if (type == "uniform_channel") {
    area = c.real("geometry.channel_length") *
           (c.real("flow.water_surface") - c.real("bed.trough") + c.real("bed.porous_thickness") + layers * l0);
  } else if (type == "open_channel") {
    const double depth = c.real("bed.porous_thickness") +
                         c.real("inflow.depth_factor") * (c.real("flow.water_surface") - c.real("bed.trough"));
    area = (c.real("geometry.length_factor") + 0.1) * depth * (depth + layers * l0);
    if (c.boolean("wcsph.hydrostatic_split"))
      errors.push_back(c.locate("wcsph.hydrostatic_split",
                                "is not available in the open channel, whose surface falls from the inflow to the "
                                "outlet: turn it off"));
    if (c.real("inflow.transition_end") <= c.real("inflow.transition_start"))
      errors.push_back(c.locate("inflow.transition_end", "must lie beyond inflow.transition_start"));
    if (c.real("analysis.zone_end") <= c.real("analysis.zone_start") ||
        c.real("analysis.zone_end") >= c.real("geometry.length_factor"))
      errors.push_back(c.locate("analysis.zone_end",
                                "must lie beyond analysis.zone_start and before the outlet (geometry.length_factor)"));
  } else if (type == "taylor_green") {
    area = c.real("geometry.box_length") * c.real("geometry.box_length");
  } else {
    area = c.real("geometry.channel_length") * (c.real("geometry.channel_height") + 2.0 * layers * l0);
  }
  if (area / (l0 * l0) > max_particles)
    errors.push_back(
        c.locate("numerics.particle_spacing",
                 fmt::format("l0 = {:.3g} m needs about {:.3g} particles, more than the {:.0e} this machine "
                             "can hold",
                             l0, area / (l0 * l0), max_particles)));
  if (!errors.empty()) throw config::CaseError(std::move(errors));
}

}  // namespace

double case_unit_discharge(const config::CaseFile& c) { return c.real("flow.discharge") / c.real("flow.flume_width"); }

OpenChannelSpec open_channel_spec(const config::CaseFile& c, const BedClosures& bed) {
  OpenChannelSpec s;
  s.z_b = bed.z_b;
  s.z_t = bed.z_t();
  s.z_c = bed.z_c();
  s.z_ws = c.real("flow.water_surface");
  s.discharge = case_unit_discharge(c);
  s.inflow_porosity = c.real("inflow.porosity");
  s.inflow_depth_factor = c.real("inflow.depth_factor");
  s.inflow_layers = static_cast<int>(c.integer("inflow.layers"));
  s.transition_start = c.real("inflow.transition_start");
  s.transition_end = c.real("inflow.transition_end");
  s.length_factor = c.real("geometry.length_factor");
  s.zone_start = c.real("analysis.zone_start");
  s.zone_end = c.real("analysis.zone_end");
  return s;
}

DamBreakSpec dam_break_spec(const config::CaseFile& c) {
  return {c.real("geometry.column_width"), c.real("geometry.column_height"), c.real("geometry.tank_length"),
          c.real("geometry.tank_height")};
}

StillWaterSpec still_water_spec(const config::CaseFile& c) {
  return {c.real("geometry.tank_length"), c.real("geometry.water_depth"), c.real("geometry.tank_height")};
}

namespace {

Layout build_layout(const config::CaseFile& c, const FluidProperties& fluid, double l0,
                    const std::optional<BedClosures>& bed, const std::optional<PorousMedium>& medium,
                    const std::optional<ShapesCase>& shapes) {
  const WallSpec walls{l0, static_cast<int>(c.integer("geometry.wall_layers"))};
  const std::string& type = c.string("geometry.type");
  if (type == "shapes") return shapes_layout(shapes->spec, walls, fluid);
  if (type == "dam_break") return dam_break_layout(dam_break_spec(c), walls, fluid);
  if (type == "still_water") return still_water_layout(still_water_spec(c), walls, fluid);
  if (type == "standing_wave")
    return standing_wave_layout({c.real("geometry.tank_length"), c.real("geometry.mean_depth"),
                                 c.real("geometry.wave_amplitude"), c.real("geometry.tank_height")},
                                walls, fluid);
  if (type == "poiseuille")
    return poiseuille_layout({c.real("geometry.channel_height"), c.real("geometry.channel_length")}, walls, fluid);
  if (type == "open_channel") {
    const OpenChannelSpec spec = open_channel_spec(c, *bed);
    return open_channel_layout(spec, open_channel_geometry(spec, l0), walls,
                               static_cast<int>(c.integer("outflow.layers")), fluid, *medium);
  }
  if (type == "uniform_channel")
    return uniform_channel_layout({c.real("geometry.channel_length"), bed->z_b, c.real("flow.water_surface")}, walls,
                                  fluid, *medium);
  if (type == "porous_box") {
    const double phi = c.real("bed.porosity"), f = std::hypot(fluid.gx, fluid.gz);
    return porous_box_layout({c.real("geometry.channel_height"), c.real("geometry.channel_length"), phi}, walls, fluid,
                             ergun_speed(medium->drag(0.0, 0.0, phi), f));
  }
  if (type == "taylor_green")
    return taylor_green_layout({c.real("geometry.box_length"), c.real("geometry.vortex_speed")}, l0, fluid);
  throw std::logic_error("unhandled geometry.type " + type);
}

KernelType kernel_type(const std::string& name) {
  return name == "wendland_c2" ? KernelType::WendlandC2 : KernelType::CubicSpline;
}

}  // namespace

CaseSetup set_up(const config::CaseFile& c) {
  check_consistency(c);
  const FluidProperties fluid = fluid_properties(c);
  const double l0 = c.real("numerics.particle_spacing");
  const std::string& type = c.string("geometry.type");
  std::optional<BedClosures> bed;
  std::optional<PorousMedium> medium;
  std::optional<OpenChannelGeometry> open;
  if (type == "uniform_channel" || type == "open_channel") {
    bed = bed_closures(c);
    medium = PorousMedium::layered(bed->porosity, bed->drag, c.string("bed.skeleton_pressure_force") == "vertical");
  }
  if (type == "open_channel") {
    open = open_channel_geometry(open_channel_spec(c, *bed), l0);
    medium->set_inflow_zone({open->x_1, open->x_2, c.real("inflow.porosity")});
  } else if (type == "porous_box") {
    medium = PorousMedium::uniform(c.real("bed.porosity"), drag_law(c));
  }
  std::optional<ShapesCase> shapes;
  if (type == "shapes") {
    shapes = shapes_case(c);
    medium = shapes->medium;
  }
  Layout layout = build_layout(c, fluid, l0, bed, medium, shapes);

  Discretisation disc;
  disc.l0 = l0;
  disc.h = c.real("numerics.smoothing_ratio") * l0;
  disc.kernel = kernel_type(c.string("numerics.kernel"));

  CaseSetup s;
  s.state = std::make_unique<SimState>(std::move(layout.particles), layout.domain, fluid, disc,
                                       c.real("numerics.neighbour_skin"));
  if (const double scale = largest_smoothing_scale(c); scale > 1.0)
    s.state->neighbours.scale_smoothing_with_porosity(scale);
  s.state->time_step = {c.real("numerics.cfl"), c.real("numerics.viscous_number"), c.real("numerics.force_number"),
                        c.real("numerics.max_time_step")};
  s.reference_speed = layout.reference_speed;
  s.description = layout.description;
  s.state->porous = medium;
  if (bed) {
    const TurbulenceClosure t = bed->turbulence_closure(c.real("flow.water_surface"), l0);
    if (t.model != TurbulenceModel::None) s.state->turbulence = t;
    if (c.string("flow.initial_velocity") == "inflow") {
      if (!open)
        throw config::CaseError({c.locate("flow.initial_velocity", "\"inflow\" needs the open channel's inflow")});
      auto& ps = s.state->particles;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == Kind::Fluid) ps.u[i] = open->inflow_velocity;
    }
    if (c.string("flow.initial_velocity") == "column") {
      const ColumnProfile p = solve_column(column_input(c, *bed));
      auto& ps = s.state->particles;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == Kind::Fluid) ps.u[i] = interpolate_profile(p, ps.z[i]);
    }
  }
  const SchemeStyle& scheme = scheme_style(c.string("numerics.scheme"));
  s.scheme = scheme.make(c, layout.reference_speed);
  if (scheme.warn) scheme.warn(c, s.warnings);
  warn_about_run_length(c, s.warnings);
  s.end_time = c.real("numerics.end_time");
  s.cost = estimate_run_cost(*s.state, *s.scheme, layout.reference_speed, s.end_time);
  if (!(s.cost.steps <= c.real("numerics.max_steps")))
    throw config::CaseError({c.locate(
        "numerics.end_time",
        fmt::format("{:.6g} s takes about {:.3g} steps of {:.3g} s ({}), more than numerics.max_steps = {:.3g}: "
                    "check the case's forces, viscosity and time-step limits (or raise numerics.max_steps)",
                    s.end_time, s.cost.steps, s.cost.first_dt, s.cost.limit, c.real("numerics.max_steps")))});
  s.output.snapshot_interval = c.real("output.snapshot_interval");
  s.output.diagnostics_interval = c.real("output.diagnostics_interval");
  s.output.checkpoint_interval = c.real("output.checkpoint_interval");
  if (c.applies("numerics.max_density_variation"))
    s.stability.max_density_variation = c.real("numerics.max_density_variation");
  s.stability.max_energy_growth = c.real("numerics.max_energy_growth");
  for (const auto& p : c.points("output.probes")) s.output.probes.push_back(p);
  s.output.case_text = c.resolved_toml();

  std::optional<OpenChannelSpec> open_spec;
  if (open) open_spec = open_channel_spec(c, *bed);
  StyleContext ctx{*s.state, open_spec ? &*open_spec : nullptr, open ? &*open : nullptr};
  for (const FixStyle& fix : fix_styles()) fix.add(c, ctx);
  if (open) s.observers.push_back(open_channel_observer(*s.state, *open, bed->z_b));
  if (type == "standing_wave") s.observers.push_back(standing_wave_observer(c.real("geometry.tank_length")));
  if (type == "dam_break")
    s.observers.push_back({"front.csv",
                           {"front [m]", "column_height [m]"},
                           [](const SimState& st) {
                             const auto f = dam_break_front(st);
                             return std::vector<double>{f.front, f.column_height};
                           },
                           {}});
  validate_set_up(c, s);
  return s;
}

}  // namespace gs
