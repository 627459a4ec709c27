#pragma once
// Closed polygons in the x-z plane: the outlines of the regions of a layout built from shapes.
#include <array>
#include <optional>
#include <vector>

namespace gs {

using Vertex = std::array<double, 2>;  // (x, z), m

class Polygon {
 public:
  explicit Polygon(std::vector<Vertex> vertices) : v_(std::move(vertices)) {}
  // The rectangle with opposite corners a and b.
  static Polygon rectangle(const Vertex& a, const Vertex& b);

  [[nodiscard]] const std::vector<Vertex>& vertices() const { return v_; }
  [[nodiscard]] Polygon moved(double dx, double dz) const;
  // Whether (x, z) lies inside (even-odd rule; a point on an edge may fall either way).
  [[nodiscard]] bool contains(double x, double z) const;
  // Whether (x, z) lies inside or within tol of an edge.
  [[nodiscard]] bool covers(double x, double z, double tol) const;
  [[nodiscard]] double distance_to_edge(double x, double z) const;
  [[nodiscard]] double area() const;   // > 0, whichever way the vertices run
  [[nodiscard]] Vertex lower() const;  // the corners of the bounding box
  [[nodiscard]] Vertex upper() const;
  // The first pair of edges that cross (not neighbours sharing their vertex), as their indices.
  [[nodiscard]] std::optional<std::array<std::size_t, 2>> crossing() const;
  // Whether the two polygons share area: an edge of one crosses one of the other, or a point of a
  // 64 x 64 sample of their common bounding box lies in both (polygons that only touch do not).
  [[nodiscard]] bool overlaps(const Polygon& other) const;

 private:
  std::vector<Vertex> v_;
};

}  // namespace gs
