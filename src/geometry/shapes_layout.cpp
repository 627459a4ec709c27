#include "geometry/shapes_layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "geometry/tank_walls.hpp"
#include "io/counted.hpp"

namespace gs {

namespace {

using LatticePoint = std::pair<long, long>;

LatticePoint lattice_point(double x, double z, double l0) { return {std::lround(x / l0), std::lround(z / l0)}; }

// The column a fluid particle's free surface is taken over: its block, the lattice it fills (0: the
// tank's, z + 1: zone z's) and the column of that lattice.
using Column = std::tuple<std::size_t, std::size_t, long>;

struct Placed {
  std::size_t index, block;
  Column column;
  double half_spacing;  // half the particle's vertical spacing
};

class Builder {
 public:
  Builder(const ShapesSpec& spec, const WallSpec& walls, const FluidProperties& fluid)
      : s_(spec), l0_(walls.l0), layers_(walls.layers), rho0_(fluid.rho0), g_(std::abs(fluid.gz)) {
    if (walls.layers < 1) throw std::invalid_argument("at least one layer of wall particles is needed");
    nx_ = lattice_count(spec.tank_length, l0_, "geometry.tank_length");
    nz_ = lattice_count(spec.tank_height, l0_, "geometry.tank_height");
  }

  Layout build() {
    add_tank_walls(ps_, nx_, nz_, {l0_, layers_}, rho0_, [](double, double) { return 0.0; });
    for (std::size_t i = 0; i < ps_.size(); ++i) walls_.insert(lattice_point(ps_.x[i], ps_.z[i], l0_));
    for (const Polygon& body : s_.walls) add_wall_body(body);
    add_clear_water();
    for (std::size_t z = 0; z < s_.porous.size(); ++z) add_zone_water(z);
    Layout out;
    set_pressure_and_velocity(out);
    out.particles = std::move(ps_);
    out.domain = Domain{};
    out.description = fmt::format("shapes: tank {:.4g} m x {:.4g} m, {}, {}, {}", s_.tank_length, s_.tank_height,
                                  io::counted(s_.fluid.size(), "fluid block"),
                                  io::counted(s_.walls.size(), "wall body", "wall bodies"),
                                  io::counted(s_.porous.size(), "porous zone"));
    return out;
  }

 private:
  // Lattice points inside the body within (layers - 1) l0 of its edge.
  void add_wall_body(const Polygon& body) {
    const double tol = 1e-6 * l0_, depth = (layers_ - 1) * l0_ + tol;
    const Vertex lo = body.lower(), hi = body.upper();
    for (long i = std::lround(std::floor(lo[0] / l0_)); i <= std::lround(std::ceil(hi[0] / l0_)); ++i)
      for (long k = std::lround(std::floor(lo[1] / l0_)); k <= std::lround(std::ceil(hi[1] / l0_)); ++k) {
        const double x = i * l0_, z = k * l0_;
        if (!body.covers(x, z, tol) || (body.contains(x, z) && body.distance_to_edge(x, z) > depth)) continue;
        if (!walls_.insert({i, k}).second) continue;
        ps_.add(Kind::Wall, x, z, rho0_ * l0_ * l0_, rho0_);
      }
  }

  [[nodiscard]] bool in_wall(double x, double z, double clearance) const {
    for (const Polygon& body : s_.walls)
      if (body.covers(x, z, 1e-6 * l0_)) return true;
    const auto [i, k] = lattice_point(x, z, l0_);
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = k - 1; b <= k + 1; ++b)
        if (walls_.contains({a, b}) && std::hypot(x - a * l0_, z - b * l0_) < clearance) return true;
    return false;
  }

  [[nodiscard]] const ShapesSpec::FluidBlock* block_at(double x, double z, std::size_t& index) const {
    for (index = 0; index < s_.fluid.size(); ++index)
      if (s_.fluid[index].outline.contains(x, z)) return &s_.fluid[index];
    return nullptr;
  }

  void add_clear_water() {
    double top = 0.0;
    for (const auto& b : s_.fluid) top = std::max(top, b.outline.upper()[1]);
    const long kmax = std::lround(std::ceil(top / l0_)) + 1;
    const double nudge = 1e-6 * l0_;  // off the lattice-aligned edges, to the side the rule puts them
    for (long i = 1; i < nx_; ++i)
      for (long k = 1; k <= kmax; ++k) {
        const double x = i * l0_, z = k * l0_;
        std::size_t b = 0;
        if (!block_at(x - 0.5 * l0_ + nudge, z - 0.5 * l0_ + nudge, b) || walls_.contains({i, k}) ||
            in_wall(x, z, 0.5 * l0_))
          continue;
        if (std::any_of(s_.porous.begin(), s_.porous.end(), [&](const auto& zone) {
              return zone.outline.contains(x - 0.5 * l0_ + nudge, z - 0.5 * l0_ + nudge);
            }))
          continue;
        placed_.push_back({ps_.size(), b, {b, 0, i}, 0.5 * l0_});
        ps_.add(Kind::Fluid, x, z, rho0_ * l0_ * l0_, rho0_);
      }
  }

  // Whether zone water belongs at (x, z): inside the zone's field and under a block's water there.
  [[nodiscard]] bool zone_water_at(const Polygon& field, double x, double z) const {
    std::size_t b = 0;
    return field.contains(x, z) && block_at(x - 0.5 * l0_, z - 0.5 * l0_, b);
  }

  // The zone's water in columns of its lattice, each column's rows spaced to fit between the lowest
  // and the highest water in it, so that the zone's surface stands where the clear water's does.
  void add_zone_water(std::size_t zi) {
    const auto& zone = s_.porous[zi];
    const Polygon field = zone_field_outline(zone.outline, l0_);
    const double spacing = l0_ / std::sqrt(zone.porosity);
    // The clear water's cells end half a spacing inside the tank's right wall; so do the zone's.
    const Vertex lo = field.lower(), hi{std::min(field.upper()[0], s_.tank_length - 0.5 * l0_), field.upper()[1]};
    const long nx = std::max(1L, std::lround((hi[0] - lo[0]) / spacing));
    const double sx = (hi[0] - lo[0]) / nx, step = 0.01 * l0_;
    for (long i = 0; i < nx; ++i) {
      const double x = lo[0] + (i + 0.5) * sx;
      // The column's water: from its lowest point to its highest, found in steps and refined by bisection.
      double bottom = lo[1];
      while (bottom < hi[1] && !zone_water_at(field, x, bottom + 0.5 * step)) bottom += step;
      if (bottom >= hi[1]) continue;
      double top = bottom;
      while (top < hi[1] && zone_water_at(field, x, top + 0.5 * step)) top += step;
      double inside = top - 0.5 * step, outside = std::min(hi[1], top + 0.5 * step);
      for (int k = 0; k < 50 && zone_water_at(field, x, outside); ++k) outside = std::min(hi[1], outside + step);
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (inside + outside);
        (zone_water_at(field, x, mid) ? inside : outside) = mid;
      }
      top = zone_water_at(field, x, outside) ? hi[1] : 0.5 * (inside + outside);
      const long nz = std::max(1L, std::lround((top - bottom) / spacing));
      const double sz = (top - bottom) / nz;
      for (long j = 0; j < nz; ++j) {
        const double z = bottom + (j + 0.5) * sz;
        std::size_t b = 0;
        if (!field.contains(x, z) || !block_at(x - 0.5 * l0_, z - 0.5 * l0_, b) || in_wall(x, z, 0.5 * l0_)) continue;
        if (std::any_of(s_.porous.begin(), s_.porous.begin() + static_cast<std::ptrdiff_t>(zi),
                        [&](const auto& other) { return zone_field_outline(other.outline, l0_).contains(x, z); }))
          continue;
        placed_.push_back({ps_.size(), b, {b, zi + 1, i}, 0.5 * sz});
        ps_.add(Kind::Fluid, x, z, rho0_ * zone.porosity * sx * sz, rho0_, zone.porosity);
      }
    }
  }

  void set_pressure_and_velocity(Layout& out) {
    std::map<Column, double> surface;  // free surface of each column of each block
    for (const Placed& p : placed_) {
      double& top = surface.try_emplace(p.column, -1e300).first->second;
      top = std::max(top, ps_.z[p.index] + p.half_spacing);
    }
    std::map<long, double> tank_column;  // the highest of those surfaces over each column of the tank's lattice
    double highest = 0.0, fastest = 0.0;
    for (const Placed& p : placed_) {
      const double eta = surface.at(p.column);
      ps_.p[p.index] = rho0_ * g_ * (eta - ps_.z[p.index]);
      const auto& v = s_.fluid[p.block].velocity;
      ps_.u[p.index] = v[0];
      ps_.w[p.index] = v[1];
      double& col = tank_column.try_emplace(std::lround(ps_.x[p.index] / l0_), -1e300).first->second;
      col = std::max(col, eta);
      highest = std::max(highest, eta);
      fastest = std::max(fastest, std::hypot(v[0], v[1]));
    }
    for (std::size_t i = 0; i < ps_.size(); ++i) {
      if (ps_.kind[i] != Kind::Wall || tank_column.empty()) continue;
      const long c = std::clamp(std::lround(ps_.x[i] / l0_), 1L, static_cast<long>(nx_) - 1);
      // The nearest column holding fluid, on either side.
      auto it = tank_column.lower_bound(c);
      if (it == tank_column.end() || (it != tank_column.begin() && it->first - c > c - std::prev(it)->first)) --it;
      if (std::abs(it->first - c) > layers_) continue;
      ps_.p[i] = rho0_ * g_ * std::max(0.0, it->second - ps_.z[i]);
    }
    out.reference_speed = std::sqrt(2.0 * g_ * highest) + fastest;
  }

  const ShapesSpec& s_;
  double l0_;
  int layers_;
  double rho0_, g_;
  int nx_ = 0, nz_ = 0;
  ParticleSet ps_;
  std::set<LatticePoint> walls_;
  std::vector<Placed> placed_;
};

}  // namespace

Layout shapes_layout(const ShapesSpec& spec, const WallSpec& walls, const FluidProperties& fluid) {
  return Builder(spec, walls, fluid).build();
}

}  // namespace gs
