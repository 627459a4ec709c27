#include "geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {

double cross(const Vertex& o, const Vertex& a, const Vertex& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Whether the open segments ab and cd cross at one point inside both (a proper crossing).
bool segments_cross(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double segment_distance(double x, double z, const Vertex& a, const Vertex& b) {
  const double ex = b[0] - a[0], ez = b[1] - a[1], l2 = ex * ex + ez * ez;
  const double t = l2 > 0.0 ? std::clamp(((x - a[0]) * ex + (z - a[1]) * ez) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(x - a[0] - t * ex, z - a[1] - t * ez);
}

}  // namespace

Polygon Polygon::rectangle(const Vertex& a, const Vertex& b) {
  const double x0 = std::min(a[0], b[0]), x1 = std::max(a[0], b[0]);
  const double z0 = std::min(a[1], b[1]), z1 = std::max(a[1], b[1]);
  return Polygon({{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}});
}

Polygon Polygon::moved(double dx, double dz) const {
  std::vector<Vertex> v = v_;
  for (Vertex& p : v) p = {p[0] + dx, p[1] + dz};
  return Polygon(std::move(v));
}

bool Polygon::contains(double x, double z) const {
  bool inside = false;
  for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
    const Vertex &a = v_[i], &b = v_[j];
    if ((a[1] > z) != (b[1] > z) && x < a[0] + (z - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) inside = !inside;
  }
  return inside;
}

double Polygon::distance_to_edge(double x, double z) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++)
    d = std::min(d, segment_distance(x, z, v_[j], v_[i]));
  return d;
}

bool Polygon::covers(double x, double z, double tol) const { return contains(x, z) || distance_to_edge(x, z) <= tol; }

double Polygon::area() const {
  double a = 0.0;
  for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) a += v_[j][0] * v_[i][1] - v_[i][0] * v_[j][1];
  return 0.5 * std::abs(a);
}

Vertex Polygon::lower() const {
  Vertex lo = v_.front();
  for (const Vertex& p : v_) lo = {std::min(lo[0], p[0]), std::min(lo[1], p[1])};
  return lo;
}

Vertex Polygon::upper() const {
  Vertex hi = v_.front();
  for (const Vertex& p : v_) hi = {std::max(hi[0], p[0]), std::max(hi[1], p[1])};
  return hi;
}

std::optional<std::array<std::size_t, 2>> Polygon::crossing() const {
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing vertex
      if (segments_cross(v_[i], v_[(i + 1) % n], v_[j], v_[(j + 1) % n])) return std::array{i + 1, j + 1};
    }
  return std::nullopt;
}

bool Polygon::overlaps(const Polygon& other) const {
  const auto& w = other.v_;
  for (std::size_t i = 0; i < v_.size(); ++i)
    for (std::size_t j = 0; j < w.size(); ++j)
      if (segments_cross(v_[i], v_[(i + 1) % v_.size()], w[j], w[(j + 1) % w.size()])) return true;
  // No proper crossing: edges may still run along each other, or one polygon hold the other. Points
  // sampled over the common bounding box tell (offset from the cell centres so that they miss
  // lattice-aligned edges).
  const Vertex lo{std::max(lower()[0], other.lower()[0]), std::max(lower()[1], other.lower()[1])};
  const Vertex hi{std::min(upper()[0], other.upper()[0]), std::min(upper()[1], other.upper()[1])};
  if (!(lo[0] < hi[0] && lo[1] < hi[1])) return false;
  constexpr int n = 64;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = lo[0] + (i + 0.37) / n * (hi[0] - lo[0]), z = lo[1] + (j + 0.61) / n * (hi[1] - lo[1]);
      if (contains(x, z) && other.contains(x, z)) return true;
    }
  return false;
}

}  // namespace gs
