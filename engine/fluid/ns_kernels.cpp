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
  const double time_part = 2.0 * params.inv_dt;
  const double advection_part = 2.0 * speed / length;
  const double viscous_part = 4.0 * nu / (length * length);
  return 1.0 / std::sqrt(time_part * time_part + advection_part * advection_part + viscous_part * viscous_part);
}

void element_terms(const P1Triangle& k, const std::array<Vector2, 3>& w, const KernelParams& params,
                   ElementTerms& terms) {
  const double area = k.area;
  const auto& g = k.gradient;
  terms.time.setZero();
  terms.convection.setZero();
  terms.viscous.setZero();
  terms.coupling.setZero();
  terms.pressure_stabilisation.setZero();
  terms.supg_time.setZero();
  terms.supg_rest.setZero();

  // int w phi_a = sum_c M_ac w_c, and div w (constant on the triangle).
  std::array<Vector2, 3> w_moment;
  double div_w = 0.0;
  for (int a = 0; a < 3; ++a) {
    w_moment[a] = Vector2::Zero();
    for (int c = 0; c < 3; ++c) w_moment[a] += mass_entry(area, a, c) * w[c];
    div_w += w[a].dot(g[a]);
  }

  const double stabilisation = params.pressure_stabilisation * k.diameter * k.diameter / params.eta * area;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double mass = mass_entry(area, a, b);
      const double stiffness = area * g[a].dot(g[b]);
      const double advection =
          params.convection ? params.rho * (w_moment[a].dot(g[b]) + 0.5 * div_w * mass) : 0.0;
      for (int i = 0; i < 2; ++i) {
        terms.time(3 * a + i, 3 * b + i) = params.rho * params.inv_dt * mass;
        terms.convection(3 * a + i, 3 * b + i) = advection;
        for (int j = 0; j < 2; ++j) {
          double value = (i == j) ? params.eta * stiffness : 0.0;
          if (params.viscous_form == ViscousForm::symmetric) value += params.eta * area * g[b][i] * g[a][j];
          terms.viscous(3 * a + i, 3 * b + j) = value;
        }
        terms.coupling(3 * a + i, 3 * b + 2) = -area / 3.0 * g[a][i];  // -(p, div v)
        terms.coupling(3 * a + 2, 3 * b + i) = area / 3.0 * g[b][i];   //  (q, div u)
      }
      terms.pressure_stabilisation(3 * a + 2, 3 * b + 2) = stabilisation * g[a].dot(g[b]);
    }

  if (!params.convection || !params.supg) return;

  // SUPG: weight tau (w.grad phi_a) on the momentum residual rho/dt (u - u^n) + rho w.grad u + grad p,
  // integrated by the edge-midpoint rule (exact: the integrands are of degree 2).
  const Vector2 w_mean = (w[0] + w[1] + w[2]) / 3.0;
  const double tau = supg_tau(k, w_mean, params);
  for (const auto& lambda : P1Triangle::midpoint_rule) {
    const Vector2 w_q = lambda[0] * w[0] + lambda[1] * w[1] + lambda[2] * w[2];
    const double weight = tau * area / 3.0;
    std::array<double, 3> streamline;  // w_q . grad phi_a
    for (int a = 0; a < 3; ++a) streamline[a] = w_q.dot(g[a]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double time_part = weight * streamline[a] * params.rho * params.inv_dt * lambda[b];
        const double advection_part = weight * streamline[a] * params.rho * streamline[b];
        for (int i = 0; i < 2; ++i) {
          terms.supg_time(3 * a + i, 3 * b + i) += time_part;
          terms.supg_rest(3 * a + i, 3 * b + i) += advection_part;
          terms.supg_rest(3 * a + i, 3 * b + 2) += weight * streamline[a] * g[b][i];
        }
      }
  }
}

}  // namespace engine
