#include "case/case_schema.hpp"

#include <fmt/format.h>

#include "case/shapes_setup.hpp"
#include "config/case_file.hpp"
#include "sim/styles.hpp"

namespace gs {

namespace {

using config::Range;

void case_section(config::Schema& s) {
  s.section_doc("case", "What the case is. The run folder is named after `case.name`.");
  s.string("case.name", std::nullopt, {}, "short name of the case, used for the default run folder");
  s.string("case.description", "", {}, "one line describing the case");
}

void geometry_section(config::Schema& s) {
  s.section_doc("geometry",
                "Initial particle layout. Particles sit on a square lattice of spacing `numerics.particle_spacing`, "
                "so every length here must be a whole number of spacings. Walls are dynamic boundary particles "
                "(Dalrymple & Knio 2001) in `wall_layers` layers, the first on the wall surface; fluid particles fill "
                "the lattice points from one spacing inside, so a column n spacings high holds n rows and its free "
                "surface lies at (n + 1/2) l0.");
  s.string("geometry.type", std::nullopt,
           {"dam_break", "still_water", "standing_wave", "poiseuille", "porous_box", "uniform_channel", "open_channel",
            "taylor_green", "shapes"},
           "which layout to build (standing_wave: the first sloshing mode of a closed tank, at rest with its surface "
           "at mean_depth + wave_amplitude cos(pi x / tank_length); porous_box: a periodic channel filled with a "
           "uniform porous medium; "
           "uniform_channel: the periodic open channel over a porous bed, whose 1D model `gravelsph column` solves; "
           "open_channel: the paper's flume of length 8 H_t_in with the porous inflow and the imaginary-wall "
           "outflow (Sections 4-5); taylor_green: the decaying vortex on a square periodic in x and z, without "
           "walls; shapes: an open-topped tank holding the fluid blocks, wall bodies and porous zones of "
           "`geometry.regions`)");
  s.integer("geometry.wall_layers", 3, "-", "layers of wall particles (3 cover the support 2h = 2.4 l0)",
            Range{}.at_least(1).at_most(10));
  const std::vector<std::string> dam{"dam_break"}, still{"still_water"}, wave{"standing_wave"},
      tanks{"dam_break", "still_water", "standing_wave", "shapes"}, channel{"poiseuille", "porous_box"},
      periodic{"poiseuille", "porous_box", "uniform_channel"};
  s.real("geometry.column_width", 0.05715, "m", "width a of the water column (Martin & Moyce 1952: 2.25 in)",
         Range{}.above(0))
      .when("geometry.type", dam);
  s.real("geometry.column_height", 0.1143, "m", "height of the water column (2a in Martin & Moyce)", Range{}.above(0))
      .when("geometry.type", dam);
  s.real("geometry.tank_length", 0.28575, "m", "inner length of the tank", Range{}.above(0))
      .when("geometry.type", tanks);
  s.real("geometry.tank_height", 0.142875, "m", "height of the tank walls", Range{}.above(0))
      .when("geometry.type", tanks);
  s.real("geometry.water_depth", 0.2, "m", "water depth to the top particle row (the free surface lies l0/2 higher)",
         Range{}.above(0))
      .when("geometry.type", still);
  s.real("geometry.mean_depth", 0.5, "m",
         "still-water depth H of the standing wave: its free surface, (n + 1/2) dz above the floor in every "
         "lattice column of n = floor(H / l0) rows spaced dz, lies at H + A cos(pi x / tank_length)",
         Range{}.above(0))
      .when("geometry.type", wave);
  s.real("geometry.wave_amplitude", 0.025, "m",
         "amplitude A of the initial surface elevation, largest at the walls (linear theory wants A much smaller "
         "than H and than the wavelength 2 tank_length; below H / 2)",
         Range{}.above(0))
      .when("geometry.type", wave);
  s.real("geometry.channel_height", 1.0e-3, "m", "distance L between the channel walls", Range{}.above(0))
      .when("geometry.type", channel);
  s.real("geometry.channel_length", 5.0e-4, "m", "periodic length of the channel in x", Range{}.above(0))
      .when("geometry.type", periodic);
  const std::vector<std::string> vortex{"taylor_green"};
  s.real("geometry.box_length", 1.0, "m", "side L of the periodic square", Range{}.above(0))
      .when("geometry.type", vortex);
  s.real("geometry.vortex_speed", 1.0, "m/s", "velocity amplitude U0 of the vortex", Range{}.above(0))
      .when("geometry.type", vortex);
  s.real("geometry.length_factor", 8.0, "-", "length X_out - X_in of the open channel over H_t_in (paper: 8)",
         Range{}.above(1))
      .when("geometry.type", std::vector<std::string>{"open_channel"});
  s.tables("geometry.regions",
           "the regions of the tank, each a table ([[geometry.regions]]) with its kind and outline "
           "(docs/shapes.md). Fluid fills the tank's lattice at the points whose cell centre half a spacing below "
           "and left lies inside, so that an outline on the lattice holds its area's mass, with hydrostatic "
           "pressure below its own free surface (half a spacing above its top row); a porous zone's porosity "
           "field and its own lattice of spacing l0 / sqrt(phi) cover its outline moved by the same half spacing "
           "up and right, its water at the reference density. Porosity is 1 outside the zones (the first zone "
           "listed holds a point), with each zone's drag of Eq. (6) inside. Wall bodies are wall_layers thick "
           "inside their outline and may not overlap. Every region lies inside the tank",
           region_fields())
      .when("geometry.type", std::vector<std::string>{"shapes"});
}

const std::vector<std::string> porous_bed{"uniform_channel", "open_channel"},
    porous_media{"uniform_channel", "open_channel", "porous_box"}, open_channel{"open_channel"};

void bed_section(config::Schema& s) {
  s.section_doc("bed",
                "The porous gravel bed (paper Sections 2 and 3.1-3.2, Fig. 1, Table 1): a porous layer of porosity "
                "`porosity` from the rigid bottom z_b = trough - porous_thickness up to the roughness trough z_t, "
                "the roughness layer from z_t to the crest z_c, where porosity rises to 1 across the porosity "
                "interface layer (thickness `interface_fraction` (z_c - z_t), centred at z_m) with corners rounded "
                "by splines of half-widths r_t and r_c, then clear water. Levels are in the paper's frame "
                "(Table 1). docs/model-choices.md says which of these the paper does not give.");
  s.real("bed.trough", std::nullopt, "m", "roughness trough z_t (Table 1: B1 0.0366, B2 -0.0055)")
      .when("geometry.type", porous_bed);
  s.real("bed.crest", std::nullopt, "m", "roughness crest z_c (Table 1: B1 0.0876, B2 0.0715)")
      .when("geometry.type", porous_bed);
  s.real("bed.interface_centre", 0.0, "m",
         "centre z_m of the porosity interface layer; when not given, z_t + (z_c - z_t)/2")
      .when("geometry.type", porous_bed)
      .derived();
  s.real("bed.interface_fraction", 0.5, "-",
         "thickness of the porosity interface layer over z_c - z_t (paper: 0.5); below 1, so that splines fit",
         Range{}.above(0).below(1))
      .when("geometry.type", porous_bed);
  s.real("bed.spline_trough", 0.0, "m",
         "half-width r_t of the spline rounding the lower corner; when not given, the largest that fits",
         Range{}.at_least(0))
      .when("geometry.type", porous_bed)
      .derived();
  s.real("bed.spline_crest", 0.0, "m",
         "half-width r_c of the spline rounding the upper corner; when not given, the largest that fits",
         Range{}.at_least(0))
      .when("geometry.type", porous_bed)
      .derived();
  s.real("bed.porosity", 0.22, "-",
         "porosity phi0 of the bed below the trough (paper: 0.22), or of the whole porous box",
         Range{}.above(0).below(1))
      .when("geometry.type", porous_media);
  s.real("bed.porous_thickness", 0.05, "m", "thickness H_p of the porous layer below the trough (not in the paper)",
         Range{}.above(0))
      .when("geometry.type", porous_bed);
  s.real("bed.grain_size", std::nullopt, "m", "mean grain size d_s (= d50) of the bed (not in the paper)",
         Range{}.above(0))
      .when("geometry.type", porous_media);
  s.real("bed.ergun_viscous", 150.0, "-", "Ergun's viscous coefficient c1 (Eq. 4)", Range{}.at_least(0))
      .when("geometry.type", porous_media);
  s.real("bed.ergun_form", 1.75, "-", "Ergun's form-drag coefficient c2 (Eq. 4; Section 5.3 also runs 1.20)",
         Range{}.at_least(0))
      .when("geometry.type", porous_media);
  s.real("bed.drag_coefficient", 0.9, "-", "drag coefficient C_d in the roughness layer (Eq. 5)", Range{}.at_least(0))
      .when("geometry.type", porous_bed);
  s.string("bed.skeleton_pressure_force", "vertical", {"vertical", "eq2"},
           "the share of Eq. (2)'s pressure term that the porosity change adds (the skeleton's P grad phi): "
           "vertical, as grad phi is in a layered bed, or eq2, all components as printed (docs/model-choices.md)")
      .when("geometry.type", porous_bed);
}

void turbulence_section(config::Schema& s) {
  s.section_doc("turbulence",
                "Sub-particle-scale turbulence (paper Section 3.3). The eddy viscosity is l_m^2 |S| with the "
                "three-layer mixing length of Eq. (7) (Table 2: B1 Delta z_0 = 20 mm, kappa_r = 0.27; B2 0 mm, "
                "0.15; both l_mb = 2 mm, kappa_f = 0.22), or the standard Smagorinsky model with l_m = C_s l0.");
  s.string("turbulence.model", "mixing_length", {"mixing_length", "smagorinsky", "none"}, "eddy-viscosity model")
      .when("geometry.type", porous_bed);
  s.real("turbulence.bed_mixing_length", 0.002, "m", "l_mb, the mixing length within the bed", Range{}.at_least(0))
      .when("geometry.type", porous_bed);
  s.real("turbulence.z0_above_trough", std::nullopt, "m",
         "Delta z_0: height of z_0 above the trough (Table 2: B1 0.020, B2 0)")
      .when("geometry.type", porous_bed);
  s.real("turbulence.kappa_roughness", std::nullopt, "-",
         "kappa_r, slope of l_m in the roughness layer (Table 2: B1 0.27, B2 0.15)", Range{}.at_least(0))
      .when("geometry.type", porous_bed);
  s.real("turbulence.kappa_free", 0.22, "-", "kappa_f, slope of l_m in the free flow", Range{}.at_least(0))
      .when("geometry.type", porous_bed);
  s.real("turbulence.smagorinsky_constant", 0.15, "-", "C_s of the Smagorinsky model", Range{}.at_least(0))
      .when("geometry.type", porous_bed);
}

void flow_section(config::Schema& s) {
  s.section_doc("flow", "The open-channel flow over the bed.");
  s.real("flow.water_surface", std::nullopt, "m", "water surface z_ws, in the frame of the bed levels (Table 1)")
      .when("geometry.type", porous_bed);
  s.string("flow.initial_velocity", "rest", {"rest", "column", "inflow"},
           "start from rest, from the column model's steady profile at the same depth, or (open channel) with "
           "the inflow velocity U_in everywhere")
      .when("geometry.type", porous_bed);
  s.real("flow.discharge", std::nullopt, "m^3/s", "measuring discharge Q of the flume (Table 1: 0.090 to 0.250)",
         Range{}.above(0))
      .when("geometry.type", open_channel);
  s.real("flow.flume_width", 0.9, "m", "flume width B_w; the 2D discharge is q = Q / B_w", Range{}.above(0))
      .when("geometry.type", open_channel);
}

void inflow_section(config::Schema& s) {
  s.section_doc("inflow",
                "The porous inflow (paper Sections 4.1 and 5): `layers` columns of dummy particles upstream of X_in "
                "= 0 with porosity phi_in, depth H_t_in = H_p + depth_factor (z_ws - z_t), hydrostatic pressure "
                "and velocity U_in = q / (phi_in H_t_in); the porosity stays phi_in up to X_1 = X_in + "
                "transition_start H_c and reaches the bed's profile at X_2 = X_in + transition_end H_c, with "
                "Ergun's coefficients upstream of X_2.");
  s.real("inflow.porosity", 0.75, "-", "porosity phi_in of the inflow region (paper: 0.75)",
         Range{}.above(0).at_most(1))
      .when("geometry.type", open_channel);
  s.real("inflow.depth_factor", 1.5, "-", "H_t_in = H_p + depth_factor (z_ws - z_t) (paper: 1.5)", Range{}.above(0))
      .when("geometry.type", open_channel);
  s.integer("inflow.layers", 3, "-", "columns of inflow dummy particles (paper: 3)", Range{}.at_least(1).at_most(10))
      .when("geometry.type", open_channel);
  s.real("inflow.ramp_time", 1.0, "s",
         "the dummies' velocity rises linearly from 0 to U_in over this time (not in the paper; 0: U_in at once)",
         Range{}.at_least(0))
      .when("geometry.type", open_channel);
  s.real("inflow.transition_start", 1.0, "-", "(X_1 - X_in) / H_c, where the porosity transition starts (paper: 1)",
         Range{}.at_least(0))
      .when("geometry.type", open_channel);
  s.real("inflow.transition_end", 4.0, "-", "(X_2 - X_in) / H_c, where the bed's profile is reached (paper: 4)",
         Range{}.above(0))
      .when("geometry.type", open_channel);
}

void analysis_section(config::Schema& s) {
  s.section_doc("analysis",
                "What `gravelsph analyse` measures in an open-channel run (paper Sections 5.1 and 5.3-5.5): the "
                "measuring zone X_l = X_in + zone_start H_t_in to X_r = X_in + zone_end H_t_in with its middle X_m, "
                "a fixed grid of `grid_spacing` over it, and the averaging window.");
  s.real("analysis.zone_start", 4.5, "-", "(X_l - X_in) / H_t_in (paper: 4.5)", Range{}.above(0))
      .when("geometry.type", open_channel);
  s.real("analysis.zone_end", 6.5, "-", "(X_r - X_in) / H_t_in (paper: 6.5)", Range{}.above(0))
      .when("geometry.type", open_channel);
  s.real("analysis.grid_spacing", 0.005, "m", "spacing of the averaging grid (paper: 5 mm)", Range{}.above(0))
      .when("geometry.type", open_channel);
  s.real("analysis.window_start", 35.0, "s", "start of the time-averaging window (paper: 35)", Range{}.at_least(0))
      .when("geometry.type", open_channel);
  s.real("analysis.window_end", 45.0, "s", "end of the time-averaging window (paper: 45)", Range{}.above(0))
      .when("geometry.type", open_channel);
}

void fluid_section(config::Schema& s) {
  s.section_doc("fluid",
                "The fluid and the forces on it. Gravity is tilted by the bed slope: g = g (S0, -1)/sqrt(1 + S0^2) "
                "in (x, z), x pointing downstream; `body_force` is added to it.");
  s.real("fluid.density", 1000.0, "kg/m^3", "reference density rho_0", Range{}.above(0));
  s.real("fluid.kinematic_viscosity", 1.0e-6, "m^2/s", "kinematic viscosity nu_0", Range{}.at_least(0));
  s.real("fluid.gravity", 9.81, "m/s^2", "magnitude of gravity", Range{}.at_least(0));
  s.real("fluid.bed_slope", 0.0, "-", "bed slope S0 (the paper's flume: 0.0027)", Range{}.at_least(-1).at_most(1));
  s.real_array("fluid.body_force", std::vector<double>{0.0, 0.0}, "m/s^2", "extra body force per unit mass (x, z)");
}

void numerics_section(config::Schema& s) {
  s.section_doc("numerics",
                "Discretisation and time stepping (paper Section 5: l0 = 5 mm, h = 1.2 l0, cubic spline, CFL 0.125). "
                "The time step is dt = min(cfl h / (c0 + |u|max), viscous_number h^2 / nu, force_number "
                "sqrt(h / |a|max), max_time_step).");
  std::vector<std::string> schemes;
  std::string described = "pressure scheme:";
  for (const SchemeStyle& style : scheme_styles()) {
    schemes.emplace_back(style.name);
    described += fmt::format(" {}, {};", style.name, style.description);
  }
  described.back() = '.';
  s.string("numerics.scheme", schemes.front(), schemes, described);
  s.real("numerics.particle_spacing", std::nullopt, "m", "clear-water particle spacing l0", Range{}.above(0));
  s.real("numerics.smoothing_ratio", 1.2, "-", "smoothing length over particle spacing, h / l0",
         Range{}.at_least(1.0).at_most(3.0));
  std::vector<std::string> porous_layouts = porous_media;
  porous_layouts.emplace_back("shapes");
  s.string("numerics.smoothing_in_porous_media", "scaled", {"scaled", "fixed"},
           "scaled: a fluid particle's smoothing length is h / sqrt(phi), so that it keeps its neighbours as "
           "the particles space out to l0 / sqrt(phi) (a pair uses the mean of its two); fixed: h everywhere, "
           "as the paper states (docs/model-choices.md)")
      .when("geometry.type", porous_layouts);
  s.string("numerics.kernel", "cubic_spline", {"cubic_spline", "wendland_c2"},
           "smoothing kernel (cubic spline of Monaghan & Lattanzio 1985, or Wendland C2)");
  s.real("numerics.end_time", std::nullopt, "s", "simulated time to run to", Range{}.above(0));
  s.real("numerics.cfl", 0.125, "-", "CFL coefficient of the time-step rule", Range{}.above(0).at_most(1));
  s.real("numerics.viscous_number", 0.125, "-", "coefficient of the viscous time-step limit",
         Range{}.above(0).at_most(1));
  s.real("numerics.force_number", 0.25, "-", "coefficient of the body-force time-step limit",
         Range{}.above(0).at_most(1));
  s.real("numerics.max_time_step", 1.0, "s", "upper bound of the time step", Range{}.above(0));
  s.real("numerics.max_steps", 1.0e8, "-",
         "set-up refuses a run whose end time takes more steps than this at the first time step of the rule above "
         "(the paper's B1-Q90 at l0 = 5 mm takes about 1.6e6 with WCSPH)",
         Range{}.above(0));
  s.real("numerics.max_energy_growth", 0.1, "-",
         "in a closed tank (no open boundary, no periodic direction) the run stops as unstable once the fluid's "
         "kinetic plus potential energy has risen above its start value by this fraction of the fluid's energy "
         "above its lowest level at the start (viscosity only takes energy out); 0: not checked",
         Range{}.at_least(0));
  s.real("numerics.neighbour_skin", 0.1, "-",
         "extra neighbour-search radius as a fraction of the support; the list is rebuilt once particles may have "
         "moved half of it",
         Range{}.at_least(0).at_most(1));
  s.boolean("numerics.kernel_gradient_correction", false,
            "corrected kernel gradient of Khayyer, Gotoh & Shao (2008) in the viscous and turbulent terms and the "
            "closure's velocity gradient, both schemes: L_a grad_a W_ab with L_a = (sum_b V_b (x_b - x_a) (x) "
            "grad_a W_ab)^-1, V_b = m_b / (rho_b phi_b), exact for linear fields; not in the paper "
            "(docs/model-choices.md)");
  s.real("numerics.kernel_correction_min_determinant", 0.1, "-",
         "below this det of L_a^-1 (0.98 inside a regular lattice, 0.39 on the top row of a free surface) a fluid "
         "particle keeps the "
         "uncorrected gradient; used by numerics.kernel_gradient_correction and wcsph.pressure_gradient = "
         "\"corrected\"",
         Range{}.above(0));
}

void output_section(config::Schema& s) {
  s.section_doc("output",
                "What a run writes to its folder: HDF5 snapshots with an XDMF index (open `particles.xdmf` in "
                "ParaView), diagnostics.csv (energies, mass, density variation), probes.csv (pressure at the probe "
                "points), case-specific series (front.csv for the dam break, standing_wave.csv for the standing "
                "wave's gauges, open_channel.csv) and log.txt. manifest.txt lists every file the run wrote (`run "
                "--overwrite` removes those and refuses a folder holding anything else), and run.lock keeps a "
                "second gravelsph from writing the folder while a run or a resume does.");
  s.real("output.snapshot_interval", std::nullopt, "s", "simulated time between snapshots", Range{}.above(0));
  s.real("output.diagnostics_interval", 0.0, "s",
         "simulated time between rows of diagnostics.csv, probes.csv and the case-specific series (0: every "
         "time step)",
         Range{}.at_least(0));
  s.points("output.probes", "m", "pressure probes, a list of [x, z] points inside the domain");
  s.real("output.checkpoint_interval", 300.0, "s",
         "wall-clock time between checkpoints (checkpoint.h5, also written at the end and on an interrupt; the "
         "one it replaces is kept as checkpoint.previous.h5), from which `gravelsph run --resume RUN` continues a "
         "killed run exactly, or from the one before when checkpoint.h5 is damaged; 0: none",
         Range{}.at_least(0));
}

config::Schema make_schema() {
  config::Schema s;
  case_section(s);
  geometry_section(s);
  bed_section(s);
  turbulence_section(s);
  flow_section(s);
  inflow_section(s);
  for (const FixStyle& style : fix_styles())
    if (style.add_options) style.add_options(s);
  fluid_section(s);
  numerics_section(s);
  for (const SchemeStyle& style : scheme_styles()) style.add_options(s);
  for (const std::string& section : absent_scheme_sections()) s.absent_section(section);
  output_section(s);
  analysis_section(s);
  return s;
}

}  // namespace

const config::Schema& case_schema() {
  static const config::Schema schema = make_schema();
  return schema;
}

std::string parameter_reference() {
  return "# Case parameters\n\n"
         "<!-- Generated by `gravelsph params > docs/parameters.md`; a test checks that it is current. -->\n\n"
         "A case is a TOML file with the sections below; cases/ holds one per case. Every parameter has the unit, "
         "default and allowed range listed here, and nothing else is accepted: an unknown key, a value of the wrong "
         "type or out of range, or a parameter that does not apply to the chosen geometry stops `gravelsph check` "
         "and `gravelsph run` with the file, line and column and what is allowed. Any parameter can be overridden "
         "on the command line with `--set section.key=value` (the value in TOML syntax). A run folder keeps the "
         "case as given (`case.toml`) and every parameter with its final value (`resolved.toml`).\n\n" +
         fmt::format(
             "## include\n\n"
             "A case file may begin with `include = \"FILE\"`: FILE is read first, and the including file's values "
             "replace those it sets (the paper's cases include their bed from `cases/beds/` so). FILE is relative to "
             "the file that includes it (an absolute path is taken as it is) and must be a regular file of at most "
             "{} bytes; it may include another file in turn, up to {} deep, but never itself. An include that is "
             "not found names the path it was looked for as. The run folder's `case.toml` shows every included "
             "file, commented out, after the case.\n\n",
             config::max_case_file_bytes, config::max_include_depth) +
         case_schema().markdown();
}

}  // namespace gs
