// Particle-mesh transfers of the incompressible scheme (mesh/particle_transfer.hpp).
#include <gtest/gtest.h>

#include <random>

#include "mesh/particle_transfer.hpp"

namespace {

using gs::mesh::Grid;
using gs::mesh::ParticleTransfer;
using gs::mesh::Staggering;

constexpr Staggering all_staggerings[] = {Staggering::Centre, Staggering::XFace, Staggering::ZFace};

// Particles on the lattice of the cell centres, each moved by up to `jitter` spacings, over a grid
// periodic in x (10 x 12 cells of 0.1 m).
struct Cloud {
  Grid grid{0.0, 0.0, 0.1, 10, 12, true};
  std::vector<double> x, z, volume;
  explicit Cloud(double jitter) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-jitter, jitter);
    for (int k = 0; k < grid.nz; ++k)
      for (int i = 0; i < grid.nx; ++i) {
        x.push_back(grid.x0 + (i + 0.5 + d(rng)) * grid.dx);
        z.push_back(grid.z0 + (k + 0.5 + d(rng)) * grid.dx);
        volume.push_back(grid.dx * grid.dx);
      }
    for (double& xi : x) xi -= std::floor(xi / 1.0);  // wrap into the period [0, 1)
  }
  // Interior node rows: 2 cells from the bottom and top, where every node has its full stencil.
  [[nodiscard]] bool interior(Staggering s, int k) const { return k >= 2 && k < grid.nodes_z(s) - 2; }
};

double linear(double x, double z) { return 2.0 - 3.0 * x + 5.0 * z; }

// The single transfers through the fused calls the projection uses.
std::vector<double> fit(const ParticleTransfer& t, Staggering s, const std::vector<double>& q,
                        const std::vector<double>& f) {
  std::vector<double> mean, out;
  t.mean_and_fits(s, q, f, mean, {f, {}}, {&out, nullptr});
  return out;
}
std::vector<double> mean(const ParticleTransfer& t, Staggering s, const std::vector<double>& q,
                         const std::vector<double>& f) {
  std::vector<double> out;
  t.mean_and_fits(s, q, f, out, {}, {nullptr, nullptr});
  return out;
}
std::vector<double> spread(const ParticleTransfer& t, Staggering s, const std::vector<double>& q) {
  std::vector<double> out, other;
  t.spread_two(s, q, q, out, other);
  return out;
}

TEST(ParticleTransfer, FitReproducesALinearFieldOnDisorderedParticles) {
  Cloud c(0.3);
  ParticleTransfer t;
  t.bin(c.grid, c.x, c.z, {});
  // A field linear in z and periodic in x: linear() in z only, so that the period does not cut it.
  std::vector<double> f(c.x.size());
  for (std::size_t a = 0; a < f.size(); ++a) f[a] = linear(0.0, c.z[a]);
  for (const Staggering s : all_staggerings) {
    const std::vector<double> out = fit(t, s, c.volume, f);
    for (int k = 0; k < c.grid.nodes_z(s); ++k) {
      if (!c.interior(s, k)) continue;
      for (int i = 0; i < c.grid.nodes_x(s); ++i)
        ASSERT_NEAR(out[c.grid.node(s, i, k)], linear(0.0, c.grid.node_z(s, k)), 1e-12) << "node " << i << ", " << k;
    }
  }
}

TEST(ParticleTransfer, FitThenInterpolateGivesBackALinearFieldAtTheParticles) {
  // Non-periodic grid this time, so the field may vary in x as well.
  Cloud c(0.3);
  c.grid.periodic_x = false;
  for (std::size_t a = 0; a < c.x.size(); ++a) c.x[a] = std::clamp(c.x[a], 0.0, 0.999);
  ParticleTransfer t;
  t.bin(c.grid, c.x, c.z, {});
  std::vector<double> f(c.x.size());
  for (std::size_t a = 0; a < f.size(); ++a) f[a] = linear(c.x[a], c.z[a]);
  for (const Staggering s : all_staggerings) {
    const std::vector<double> nodes = fit(t, s, c.volume, f);
    for (std::size_t a = 0; a < f.size(); ++a) {
      // Particles whose surrounding nodes all have a full stencil.
      if (c.x[a] < 0.25 || c.x[a] > 0.75 || c.z[a] < 0.35 || c.z[a] > 0.85) continue;
      ASSERT_NEAR(t.interpolate(s, nodes, c.x[a], c.z[a]), f[a], 1e-12);
      ASSERT_NEAR(t.smooth(s, nodes, c.x[a], c.z[a]), f[a], 1e-12);
    }
  }
}

TEST(ParticleTransfer, SpreadOfAUniformLatticeFillsEveryInteriorCellExactlyOnce) {
  // Any uniform lattice of the cell spacing, whatever its offset: the B-splines sum to one.
  for (const double offset : {0.0, 0.13, 0.5}) {
    Grid g{0.0, 0.0, 0.1, 10, 12, true};
    std::vector<double> x, z, v;
    for (int k = -2; k < g.nz + 2; ++k)
      for (int i = 0; i < g.nx; ++i) {
        x.push_back((i + offset) * g.dx);
        z.push_back((k + offset) * g.dx);
        v.push_back(g.dx * g.dx);
      }
    ParticleTransfer t;
    t.bin(g, x, z, {});
    const std::vector<double> fill = spread(t, Staggering::Centre, v);
    for (int k = 2; k < g.nz - 2; ++k)
      for (int i = 0; i < g.nx; ++i) ASSERT_NEAR(fill[g.cell(i, k)], 1.0, 1e-12) << "offset " << offset;
  }
}

// sum_a q_a u_a smooth(G)(x_a) = sum_f G_f M_f mean(u)_f with M_f = dx^2 spread(q)_f: the velocity's
// way to the faces and the gradient's way back use the same weights (the stability of the
// projection's correction rests on it).
TEST(ParticleTransfer, MeanAndSmoothAreAdjoint) {
  Cloud c(0.45);
  ParticleTransfer t;
  t.bin(c.grid, c.x, c.z, {});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<double> u(c.x.size());
  for (double& ui : u) ui = d(rng);
  const Staggering s = Staggering::XFace;
  std::vector<double> g(c.grid.nodes(s));
  for (double& gi : g) gi = d(rng);
  // Nodes near the top and bottom are renormalised by smooth(); keep the field there zero.
  for (int k = 0; k < c.grid.nodes_z(s); ++k)
    for (int i = 0; i < c.grid.nodes_x(s); ++i)
      if (k < 3 || k > c.grid.nodes_z(s) - 4) g[c.grid.node(s, i, k)] = 0.0;
  const std::vector<double> mean_u = mean(t, s, c.volume, u), mass = spread(t, s, c.volume);
  double particles = 0.0, faces = 0.0;
  for (std::size_t a = 0; a < u.size(); ++a) particles += c.volume[a] * u[a] * t.smooth(s, g, c.x[a], c.z[a]);
  for (std::size_t f = 0; f < g.size(); ++f) faces += g[f] * mass[f] * c.grid.dx * c.grid.dx * mean_u[f];
  EXPECT_NEAR(particles, faces, 1e-12 * std::abs(faces));
}

}  // namespace
