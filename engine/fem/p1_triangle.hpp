#pragma once
// Geometry of a linear (P1) triangle: area, constant shape-function gradients, size, and the
// edge-midpoint quadrature (exact for polynomials of degree 2: products of two P1 functions).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "engine/mesh/mesh.hpp"

namespace engine {

struct P1Triangle {
  double area = 0.0;
  std::array<Eigen::Vector2d, 3> gradient;  // grad phi_a, constant on the triangle
  double diameter = 0.0;                    // longest edge

  // Barycentric coordinates of the three edge-midpoint quadrature points; each has weight area/3.
  static constexpr std::array<std::array<double, 3>, 3> midpoint_rule{
      {{0.5, 0.5, 0.0}, {0.0, 0.5, 0.5}, {0.5, 0.0, 0.5}}};

  static P1Triangle of(const Mesh& mesh, int t) {
    const auto& tri = mesh.triangles[t];
    const Point& x0 = mesh.vertices[tri[0]];
    const Point& x1 = mesh.vertices[tri[1]];
    const Point& x2 = mesh.vertices[tri[2]];
    P1Triangle k;
    const Eigen::Vector2d e1 = x1 - x0, e2 = x2 - x0;
    const double det = e1.x() * e2.y() - e1.y() * e2.x();  // = 2 * area
    k.area = 0.5 * det;
    // grad phi_a = (-d_y, d_x) / det with d the opposite edge, traversed counter-clockwise.
    const Eigen::Vector2d d0 = x2 - x1, d1 = x0 - x2, d2 = x1 - x0;
    k.gradient[0] = Eigen::Vector2d(-d0.y(), d0.x()) / det;
    k.gradient[1] = Eigen::Vector2d(-d1.y(), d1.x()) / det;
    k.gradient[2] = Eigen::Vector2d(-d2.y(), d2.x()) / det;
    k.diameter = std::sqrt(std::max({d0.squaredNorm(), d1.squaredNorm(), d2.squaredNorm()}));
    return k;
  }
};

}  // namespace engine
