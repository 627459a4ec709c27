#pragma once
// Initial particle layouts of the verification cases, on a square lattice of spacing l0.
// Dynamic-boundary wall particles sit in layers from the wall surface outwards (the first layer on
// the surface, where a no-slip wall of such particles acts: see docs/verification.md), and fluid
// particles on the lattice points at least one spacing inside. A column of fluid n spacings
// high therefore holds n rows, its top row at n l0 and its free surface at (n + 1/2) l0.
// Pressure is set hydrostatic; the pressure scheme derives its density from it.
#include <string>

#include "closures/porous_medium.hpp"
#include "particles/particle_set.hpp"
#include "sim/state.hpp"

namespace gs {

struct Layout {
  ParticleSet particles;
  Domain domain;
  double reference_speed = 0.0;  // the largest fluid speed expected, m/s (sets c0 for WCSPH)
  std::string description;
};

struct WallSpec {
  double l0;
  int layers;
};

// The first mode of a standing wave in a closed tank tank_length L long with walls tank_height high:
// fluid at rest, its surface at eta(x) = mean_depth + amplitude cos(pi x / L). Each lattice column
// x = i l0 holds n = floor(mean_depth / l0) rows, spaced dz = eta(x) / (n + 1/2) so that its surface
// lies at eta(x); masses fill the cells l0 x dz at rho0 and pressure is hydrostatic below eta(x).
// std::invalid_argument when n < 2, amplitude >= mean_depth / 2 or the surface would top the walls.
struct StandingWaveSpec {
  double tank_length, mean_depth, amplitude, tank_height;
};
Layout standing_wave_layout(const StandingWaveSpec& spec, const WallSpec& walls, const FluidProperties& fluid);

// Plane Poiseuille flow: walls at z = 0 and z = channel_height (fluid rows at l0 ... L - l0),
// periodic in x over channel_length, fluid at rest driven by the body force of `fluid`.
struct PoiseuilleSpec {
  double channel_height, channel_length;
};
Layout poiseuille_layout(const PoiseuilleSpec& spec, const WallSpec& walls, const FluidProperties& fluid);

// A porous block of porosity phi between walls at z = 0 and z = channel_height, periodic in x over
// channel_length, fluid at rest driven by the body force. Fluid particles sit on a lattice of
// spacing l0 / sqrt(phi) (rounded so that whole numbers fit), each with volume m / (rho0 phi) equal
// to its lattice cell, so that the bed starts at the reference density.
struct PorousBoxSpec {
  double channel_height, channel_length, porosity;
};
Layout porous_box_layout(const PorousBoxSpec& spec, const WallSpec& walls, const FluidProperties& fluid,
                         double reference_speed);

// The open channel over a layered porous bed, periodic in x over channel_length: wall particles
// below the rigid bottom z_b, then rows of fluid particles up to the water surface z_ws. Rows are
// spaced, and particles in a row too, by l0 / sqrt(phi) at the row's elevation (rounded so that whole
// numbers fit), so that every particle starts at the reference density (Section 4.2: the bed is set
// up at the larger spacing from the start). Pressure is hydrostatic below z_ws.
struct ChannelSpec {
  double channel_length, z_b, z_ws;
};
Layout uniform_channel_layout(const ChannelSpec& spec, const WallSpec& walls, const FluidProperties& fluid,
                              const PorousMedium& bed);

// The Taylor-Green vortex on the square [0, box_length)^2, periodic in x and z, no walls: particles at
// the centres of the lattice cells with u = -U0 cos(k x) sin(k z), w = U0 sin(k x) cos(k z) and
// p = -(rho0 U0^2 / 4)(cos 2kx + cos 2kz), k = 2 pi / box_length.
struct TaylorGreenSpec {
  double box_length, speed;
};
Layout taylor_green_layout(const TaylorGreenSpec& spec, double l0, const FluidProperties& fluid);

// Whether length is a whole number (at least 1) of spacings l0, to a relative 1e-6.
bool is_lattice_multiple(double length, double l0);
// Number of lattice spacings l0 in length; std::invalid_argument naming `what` if it is not whole.
int lattice_count(double length, double l0, const char* what);

}  // namespace gs
