#pragma once
// Error norms for verification tests: integrals over the mesh with a quadrature of higher
// degree than the integrand of a P1 error, so the norm itself adds no error of its own.
#include <cmath>
#include <functional>

#include "engine/fem/dof_layout.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/mesh.hpp"

namespace test_support {

// 7-point Dunavant rule on the reference triangle (exact for degree 5): barycentric, weight.
struct QuadraturePoint {
  double l0, l1, l2, weight;
};
inline const std::array<QuadraturePoint, 7>& dunavant5() {
  static const std::array<QuadraturePoint, 7> rule = [] {
    const double a1 = 0.059715871789770, b1 = 0.470142064105115;
    const double a2 = 0.797426985353087, b2 = 0.101286507323456;
    const double w0 = 0.225, w1 = 0.132394152788506, w2 = 0.125939180544827;
    return std::array<QuadraturePoint, 7>{{{1.0 / 3, 1.0 / 3, 1.0 / 3, w0},
                                           {a1, b1, b1, w1}, {b1, a1, b1, w1}, {b1, b1, a1, w1},
                                           {a2, b2, b2, w2}, {b2, a2, b2, w2}, {b2, b2, a2, w2}}};
  }();
  return rule;
}

using VectorFunction = std::function<Eigen::Vector2d(const engine::Point&)>;

// || u_h - u ||_{L2(Omega)} for the velocity of an interleaved fluid state.
inline double velocity_l2_error(const engine::Mesh& mesh, const Eigen::VectorXd& state, const VectorFunction& exact) {
  double sum = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    const double area = mesh.area(t);
    for (const auto& q : dunavant5()) {
      const double l[3] = {q.l0, q.l1, q.l2};
      engine::Point x = engine::Point::Zero();
      Eigen::Vector2d u = Eigen::Vector2d::Zero();
      for (int a = 0; a < 3; ++a) {
        x += l[a] * mesh.vertices[tri[a]];
        u += l[a] * Eigen::Vector2d(state[engine::dof::index(tri[a], 0)], state[engine::dof::index(tri[a], 1)]);
      }
      sum += q.weight * area * (u - exact(x)).squaredNorm();
    }
  }
  return std::sqrt(sum);
}

inline double velocity_l2_norm(const engine::Mesh& mesh, const VectorFunction& exact) {
  double sum = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (const auto& q : dunavant5()) {
      const engine::Point x = q.l0 * mesh.vertices[tri[0]] + q.l1 * mesh.vertices[tri[1]] + q.l2 * mesh.vertices[tri[2]];
      sum += q.weight * mesh.area(t) * exact(x).squaredNorm();
    }
  }
  return std::sqrt(sum);
}

// Observed order of convergence from errors at successive refinements by `ratio`.
inline double observed_order(double coarse, double fine, double ratio = 2.0) {
  return std::log(coarse / fine) / std::log(ratio);
}

}  // namespace test_support
