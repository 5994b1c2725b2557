#include "engine/fluid/ns_kernels.hpp"

#include <cmath>

namespace engine {

double supg_tau(const P1Triangle& k, const Vector2& w_mean, const KernelParams& params) {
  const double speed = w_mean.norm();
  double length = k.diameter;
  if (speed > 0.0) {
    double projected = 0.0;
    for (const auto& g : k.gradient) projected += std::abs(w_mean.dot(g));
    if (projected > 0.0) length = 2.0 * speed / projected;
  }
  const double nu = params.eta / params.rho;
  const double time_part = params.supg_time_scale ? 2.0 * params.inv_dt : 0.0;
  const double advection_part = 2.0 * speed / length;
  const double viscous_part = 4.0 * nu / (length * length);
  return 1.0 / std::sqrt(time_part * time_part + advection_part * advection_part + viscous_part * viscous_part);
}

void element_system(const P1Triangle& k, const std::array<Vector2, 3>& w, const std::array<Vector2, 3>& h,
                    const KernelParams& params, Matrix9& matrix, Vector9& rhs) {
  const double area = k.area;
  const auto& g = k.gradient;
  matrix.setZero();
  // time_weight(a, b) multiplies h_b in the right-hand side of row a: rho/dt M_ab (+ SUPG); the
  // matrix's time terms are c0 times it.
  const double c0 = params.time_coefficient;
  Eigen::Matrix3d time_weight;

  // int w phi_a = sum_c M_ac w_c, and div w (constant on the triangle).
  std::array<Vector2, 3> w_moment;
  double div_w = 0.0;
  for (int a = 0; a < 3; ++a) {
    w_moment[a] = Vector2::Zero();
    for (int c = 0; c < 3; ++c) w_moment[a] += mass_entry(area, a, c) * w[c];
    div_w += w[a].dot(g[a]);
  }

  const double stabilisation = pressure_stabilisation_weight(k, params) * area;
  const bool symmetric = params.viscous_form == ViscousForm::symmetric;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double mass = mass_entry(area, a, b);
      const double stiffness = params.eta * area * g[a].dot(g[b]);
      const double advection =
          params.convection ? params.rho * (w_moment[a].dot(g[b]) + 0.5 * div_w * mass) : 0.0;
      const double time = params.rho * params.inv_dt * mass;
      time_weight(a, b) = time;
      for (int i = 0; i < 2; ++i) {
        matrix(3 * a + i, 3 * b + i) = c0 * time + advection + stiffness;
        if (symmetric)
          for (int j = 0; j < 2; ++j) matrix(3 * a + i, 3 * b + j) += params.eta * area * g[b][i] * g[a][j];
        matrix(3 * a + i, 3 * b + 2) = -area / 3.0 * g[a][i];  // -(p, div v)
        matrix(3 * a + 2, 3 * b + i) = area / 3.0 * g[b][i];   //  (q, div u)
      }
      matrix(3 * a + 2, 3 * b + 2) = stabilisation * g[a].dot(g[b]);
    }

  if (params.convection && params.supg) {
    // SUPG: weight tau (w.grad phi_a) on the momentum residual, integrated by the edge-midpoint
    // rule (exact: the integrands are of degree 2).
    const double tau = supg_tau(k, (w[0] + w[1] + w[2]) / 3.0, params);
    for (const auto& lambda : P1Triangle::midpoint_rule) {
      const Vector2 w_q = lambda[0] * w[0] + lambda[1] * w[1] + lambda[2] * w[2];
      const double weight = tau * area / 3.0;
      std::array<double, 3> streamline;  // w_q . grad phi_a
      for (int a = 0; a < 3; ++a) streamline[a] = w_q.dot(g[a]);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double time_part = weight * streamline[a] * params.rho * params.inv_dt * lambda[b];
          const double advection_part = weight * streamline[a] * params.rho * streamline[b];
          time_weight(a, b) += time_part;
          for (int i = 0; i < 2; ++i) {
            matrix(3 * a + i, 3 * b + i) += c0 * time_part + advection_part;
            matrix(3 * a + i, 3 * b + 2) += weight * streamline[a] * g[b][i];
          }
        }
    }
  }

  for (int a = 0; a < 3; ++a) {
    Vector2 b = Vector2::Zero();
    for (int c = 0; c < 3; ++c) b += time_weight(a, c) * h[c];
    rhs[3 * a] = b.x();
    rhs[3 * a + 1] = b.y();
    rhs[3 * a + 2] = 0.0;
  }
}

}  // namespace engine
