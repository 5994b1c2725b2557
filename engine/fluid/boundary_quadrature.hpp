#pragma once
// Two-point Gauss quadrature on a boundary edge: exact for degree 3, i.e. for (w.n)|u|^2 with
// w, u linear — the kinetic flux the Temam form produces — so the discrete energy identity closes.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "engine/fem/dof_layout.hpp"
#include "engine/mesh/mesh.hpp"

namespace engine {

struct EdgeQuadrature {
  struct GaussPoint {
    Point x;
    double weight;
    std::array<double, 2> shape;  // values of the two edge vertices' P1 functions
  };
  std::array<GaussPoint, 2> points;
  Eigen::Vector2d normal;  // outward unit normal
  double length;

  EdgeQuadrature(const Mesh& mesh, const BoundaryEdge& edge) {
    const Point& a = mesh.vertices[edge.v[0]];
    const Point& b = mesh.vertices[edge.v[1]];
    const Eigen::Vector2d d = b - a;
    length = d.norm();
    normal = Eigen::Vector2d(d.y(), -d.x()) / length;  // domain on the left of a -> b
    const double offset = 0.5 / std::sqrt(3.0);
    const std::array<double, 2> xi{0.5 - offset, 0.5 + offset};
    for (int g = 0; g < 2; ++g) points[g] = {a + xi[g] * d, 0.5 * length, {1.0 - xi[g], xi[g]}};
  }

  // Velocity of an interleaved (u_x, u_y, p) state at a Gauss point.
  Eigen::Vector2d value(const Eigen::VectorXd& state, const GaussPoint& g, const BoundaryEdge& edge) const {
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (int a = 0; a < 2; ++a)
      u += g.shape[a] * Eigen::Vector2d(state[dof::index(edge.v[a], dof::ux)], state[dof::index(edge.v[a], dof::uy)]);
    return u;
  }

  // Outward flux int u.n (exact: u is linear on the edge).
  double flow_rate(const Eigen::VectorXd& state, const BoundaryEdge& edge) const {
    return points[0].weight * value(state, points[0], edge).dot(normal) +
           points[1].weight * value(state, points[1], edge).dot(normal);
  }
};

}  // namespace engine
