// Energy budget of a step (SPEC §3): the discrete momentum equation tested with v = u^{n+1}
// (and continuity with q = p^{n+1}), split by origin. Each term is evaluated pointwise from its
// formula, independently of the assembled matrix (and with the same exact quadratures), so the
// residual P_num checks the assembly and the solve together.
#include <algorithm>

#include "engine/fluid/boundary_quadrature.hpp"
#include "engine/fluid/fluid_solver.hpp"

namespace engine {

namespace {

// int |u|^2 over a triangle for P1 u with vertex values u_a: u^T M u with the consistent mass
// matrix M = area/12 (I + 1 1^T).
double mass_norm(double area, const std::array<Vector2, 3>& u) {
  return area / 12.0 * (u[0].squaredNorm() + u[1].squaredNorm() + u[2].squaredNorm() + (u[0] + u[1] + u[2]).squaredNorm());
}

}  // namespace

EnergyBudget FluidSolver::evaluate_energy(const Eigen::VectorXd& u_new, double inv_dt, double constraint_power) const {
  EnergyBudget e;
  e.constraint_power = constraint_power;
  const KernelParams kp = kernel_params(inv_dt);
  const bool supg = params_.convection && params_.supg;
  // The time term rho/dt (c0 u - h, u) splits into dE_k/dt + D_time + dE_h/dt (docs/numerics.md):
  //   Euler  D_time = rho/(2 dt) |u - u^n|^2, no history energy;
  //   BDF2   D_time = rho/(4 dt) |u - 2 u^n + u^{n-1}|^2 and the history energy
  //          E_h = rho/4 (|2 u - u^n|^2 - |u|^2), of the step (E_h^{n+1}) and the one before (E_h^n).
  const bool second_order = assembled_second_order();
  const double c0 = assembled_time_coefficient_;
  double energy_old = 0.0, difference_norm = 0.0, history_new = 0.0, history_old = 0.0;
  const Eigen::VectorXd& w_field = advection_velocity();
  const Eigen::VectorXd& h_field = time_history();
  for (int t = 0; t < mesh_.num_triangles(); ++t) {
    const auto& tri = mesh_.triangles[t];
    const auto k = P1Triangle::of(mesh_, t);
    const auto at = [&](const Eigen::VectorXd& x, int a) {
      return Vector2(x[dof::index(tri[a], dof::ux)], x[dof::index(tri[a], dof::uy)]);
    };
    // u^n, u^{n-1}; w the advecting velocity; rate the time derivative times dt, c0 u - h;
    // difference what D_time measures; the two extrapolations of E_h.
    std::array<Vector2, 3> u, old, w, rate, difference, ahead, behind;
    Eigen::Matrix2d grad_u = Eigen::Matrix2d::Zero();  // (i, j) = d u_i / d x_j
    Vector2 grad_p = Vector2::Zero();
    for (int a = 0; a < 3; ++a) {
      u[a] = at(u_new, a);
      old[a] = at(state_, a);
      w[a] = at(w_field, a);
      rate[a] = c0 * u[a] - at(h_field, a);
      if (second_order) {
        const Vector2 older = at(previous_state_, a);
        difference[a] = u[a] - 2.0 * old[a] + older;
        ahead[a] = 2.0 * u[a] - old[a];
        behind[a] = 2.0 * old[a] - older;
      } else {
        difference[a] = u[a] - old[a];
        ahead[a] = behind[a] = Vector2::Zero();  // unused
      }
      grad_u += u[a] * k.gradient[a].transpose();
      grad_p += u_new[dof::index(tri[a], dof::p)] * k.gradient[a];
    }
    if (params_.viscous_form == ViscousForm::symmetric) {
      const Eigen::Matrix2d d = 0.5 * (grad_u + grad_u.transpose());
      e.viscous_dissipation += 2.0 * params_.eta * k.area * d.squaredNorm();
    } else {
      e.viscous_dissipation += params_.eta * k.area * grad_u.squaredNorm();
    }
    // c_K (grad p - xi, grad p)_K: the full form's c_K |grad p|^2 when xi = 0.
    e.pressure_stabilisation +=
        pressure_stabilisation_weight(k, kp) * k.area * (grad_p - projected_gradient_on(t)).dot(grad_p);
    const double norm_new = mass_norm(k.area, u), norm_old = mass_norm(k.area, old);
    e.kinetic_energy += 0.5 * params_.rho * norm_new;
    energy_old += 0.5 * params_.rho * norm_old;
    difference_norm += mass_norm(k.area, difference);
    if (second_order) {
      history_new += mass_norm(k.area, ahead) - norm_new;
      history_old += mass_norm(k.area, behind) - norm_old;
    }
    if (!supg) continue;
    // SUPG tested with v = u: sum_q tau area/3 (w_q . grad) u . R_q, the residual
    // R_q = rho/dt (c0 u - h)(x_q) + rho (w_q . grad) u + grad p at each midpoint x_q.
    const double tau = supg_tau(k, (w[0] + w[1] + w[2]) / 3.0, kp);
    for (const auto& lambda : P1Triangle::midpoint_rule) {
      const Vector2 w_q = lambda[0] * w[0] + lambda[1] * w[1] + lambda[2] * w[2];
      const Vector2 rate_q = lambda[0] * rate[0] + lambda[1] * rate[1] + lambda[2] * rate[2];
      const Vector2 advection = grad_u * w_q;
      const Vector2 residual = params_.rho * inv_dt * rate_q + params_.rho * advection + grad_p;
      e.supg_work += tau * k.area / 3.0 * advection.dot(residual);
    }
  }
  e.kinetic_energy_rate = (e.kinetic_energy - energy_old) * inv_dt;
  e.time_dissipation = (second_order ? 0.25 : 0.5) * params_.rho * inv_dt * difference_norm;
  e.history_energy_rate = 0.25 * params_.rho * inv_dt * (history_new - history_old);

  e.boundaries.resize(boundaries_.size());
  for (std::size_t k = 0; k < boundaries_.size(); ++k) e.boundaries[k].tag = boundaries_[k].tag;
  for (const auto& edge : mesh_.boundary_edges) {
    const int k = boundary_of_tag_[edge.tag];
    auto& flux = e.boundaries[k];
    const EdgeQuadrature q(mesh_, edge);
    flux.flow_rate += q.flow_rate(u_new, edge);
    const auto* traction = std::get_if<TractionBoundary>(&boundaries_[k].condition);
    const double pressure = traction && traction->pressure ? traction->pressure(time_of_assembly_) : 0.0;
    for (const auto& g : q.points) {
      const Vector2 u = q.value(u_new, g, edge);
      const double w_n = q.value(w_field, g, edge).dot(q.normal);
      if (params_.convection) flux.kinetic_flux += 0.5 * params_.rho * g.weight * w_n * u.squaredNorm();
      if (!traction) continue;
      Vector2 h = -pressure * q.normal;
      if (traction->traction) h += traction->traction(g.x, time_of_assembly_);
      flux.traction_power += g.weight * h.dot(u);
      if (traction->backflow_stabilisation && params_.convection)
        flux.backflow_dissipation += -0.5 * params_.rho * g.weight * std::min(w_n, 0.0) * u.squaredNorm();
    }
  }

  // Reactions at Dirichlet dofs: r = (A_original U - b_original) restricted to those rows.
  std::vector<double> reaction(dirichlet_.size());
  for (std::size_t s = 0; s < dirichlet_.size(); ++s) reaction[s] = -dirichlet_rhs_[s];
  for (const auto& entry : dirichlet_rows_) reaction[entry.slot] += entry.value * u_new[entry.column];
  for (std::size_t s = 0; s < dirichlet_.size(); ++s)
    e.boundaries[dirichlet_[s].boundary].reaction_power += u_new[dirichlet_[s].dof] * reaction[s];
  return e;
}

}  // namespace engine
