#pragma once
// Global diagnostics of a state: energies, mass, density variation, neighbour count.
#include <array>
#include <cstdint>
#include <vector>

#include "sim/state.hpp"

namespace gs {

struct Diagnostics {
  double kinetic = 0.0;  // sum 1/2 m |u|^2 over fluid, J per m of width
  // sum -m g.r over fluid, J per m of width, zero at the origin of the case's frame: z = 0 is a tank's
  // floor (so that in a tank it is sum m g z) and the datum of Table 1's levels for a bed. diagnostics.csv
  // also writes kinetic + potential, the mechanical energy.
  double potential = 0.0;
  double fluid_mass = 0.0;  // kg per m of width
  std::size_t fluid_count = 0;
  double max_density_variation = 0.0;       // max |rho/rho0 - 1| over fluid
  double max_wall_density_variation = 0.0;  // the same over wall particles
  double mean_neighbours = 0.0;             // neighbours within the support per fluid particle
};

Diagnostics measure(const SimState& state);

// Pressure at a point: the Shepard-normalised kernel average of the fluid particles' pressure,
// sum p_b V_b W / sum V_b W with V_b = m_b/(rho_b phi_b); 0 when no fluid particle is within the support.
double probe_pressure(const SimState& state, double x, double z);

}  // namespace gs
