#include "fixes/open_channel_boundary_styles.hpp"

#include "fixes/imaginary_wall_outflow.hpp"
#include "fixes/porous_inflow.hpp"

namespace gs {

namespace {

using config::Range;

const std::vector<std::string> open_channel{"open_channel"};

void add_outflow_options(config::Schema& s) {
  s.section_doc("outflow",
                "The imaginary-wall outflow (paper Section 4.2, Eq. 8): `layers` columns of fixed imaginary "
                "particles beyond X_out at spacing l0 with hydrostatic pressure up to the wall height H_ow; fluid "
                "past X_out leaves. The paper tunes H_ow by trial (90 to 100 % of z_ws - z_b); `control = "
                "\"auto\"` adjusts it during the spin-up instead: every `control_interval` the wall rises by "
                "`control_gain` times the drop of the water surface from X_l to X_r, and it freezes once the drop "
                "and the change of depth at X_m have stayed below `control_tolerance` for `control_settle` "
                "intervals, or at `spin_up`.");
  s.real("outflow.wall_height", 0.0, "m", "H_ow above z_b (the start value under control); 0: 0.95 (z_ws - z_b)",
         Range{}.at_least(0))
      .when("geometry.type", open_channel);
  s.integer("outflow.layers", 3, "-", "columns of imaginary particles (paper: 3)", Range{}.at_least(1).at_most(10))
      .when("geometry.type", open_channel);
  s.string("outflow.control", "fixed", {"fixed", "auto"}, "keep H_ow, or adjust it during the spin-up")
      .when("geometry.type", open_channel);
  s.string("outflow.relaxing_factor", "linear", {"linear", "none"},
           "F_o of Eq. (8) (WCSPH): linear, (X_out - x_a)/2h as in the paper; none, F_o = 1 (not in the paper: with "
           "the linear factor the depth hardly responds to H_ow here; docs/model-choices.md)")
      .when("geometry.type", open_channel);
  const std::vector<std::string> automatic{"auto"};
  s.real("outflow.control_interval", 1.0, "s", "time between adjustments of H_ow", Range{}.above(0))
      .when("outflow.control", automatic);
  s.real("outflow.control_gain", 0.5, "-", "rise of H_ow per unit drop of the surface from X_l to X_r",
         Range{}.above(0).at_most(5))
      .when("outflow.control", automatic);
  s.real("outflow.control_tolerance", 0.002, "m", "surface drop and depth change counted as steady", Range{}.above(0))
      .when("outflow.control", automatic);
  s.integer("outflow.control_settle", 3, "-", "steady intervals in a row before H_ow freezes", Range{}.at_least(1))
      .when("outflow.control", automatic);
  s.real("outflow.spin_up", 25.0, "s", "H_ow freezes at this time at the latest", Range{}.above(0))
      .when("outflow.control", automatic);
}

void add_inflow(const config::CaseFile& c, StyleContext& ctx) {
  if (!ctx.open_channel) return;
  const OpenChannelGeometry& g = *ctx.open_channel;
  ctx.state.fixes.add(std::make_unique<PorousInflow>(InflowSpec{g.x_in, g.column_spacing,
                                                                static_cast<int>(c.integer("inflow.layers")),
                                                                g.inflow_velocity, c.real("inflow.ramp_time"),
                                                                g.inflow_surface}));
}

void add_outflow(const config::CaseFile& c, StyleContext& ctx) {
  if (!ctx.open_channel) return;
  const OpenChannelGeometry& g = *ctx.open_channel;
  const OpenChannelSpec& spec = *ctx.open_channel_spec;
  OutflowSpec out;
  out.x_out = g.x_out;
  out.z_b = spec.z_b;
  out.wall_height = c.real("outflow.wall_height") > 0.0 ? c.real("outflow.wall_height") : 0.95 * (spec.z_ws - spec.z_b);
  out.spacing = ctx.state.discretisation.l0;
  out.layers = static_cast<int>(c.integer("outflow.layers"));
  out.relaxing_factor =
      c.string("outflow.relaxing_factor") == "linear" ? RelaxingFactor::Linear : RelaxingFactor::None;
  if (c.string("outflow.control") == "auto") {
    OutflowControl k;
    k.x_l = g.x_l;
    k.x_m = g.x_m;
    k.x_r = g.x_r;
    k.interval = c.real("outflow.control_interval");
    k.gain = c.real("outflow.control_gain");
    k.tolerance = c.real("outflow.control_tolerance");
    k.settle = static_cast<int>(c.integer("outflow.control_settle"));
    k.spin_up = c.real("outflow.spin_up");
    k.z_floor = spec.z_c;
    out.control = k;
  }
  ctx.state.fixes.add(std::make_unique<ImaginaryWallOutflow>(out));
}

}  // namespace

// The inflow's parameters are the flume's ([inflow], with its lengths): they stay with the layout.
FixStyle porous_inflow_style() { return {"porous_inflow", nullptr, add_inflow}; }
FixStyle imaginary_wall_outflow_style() { return {"imaginary_wall_outflow", add_outflow_options, add_outflow}; }

}  // namespace gs
