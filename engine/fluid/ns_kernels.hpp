#pragma once
// Element kernel of the semi-implicit P1/P1 Navier–Stokes step (SPEC §2): a pure function of
// one triangle's geometry, the advecting velocity w and the time history h at its vertices
// (Euler: w = h = u^n; BDF2: w = 2 u^n - u^{n-1}, h = 2 u^n - u^{n-1}/2, c0 = 3/2). The energy
// budget (energy.cpp) evaluates the same terms pointwise, independently, so P_num checks this kernel.
//
// Local dof 3a + c: vertex a of the triangle, component c (0: u_x, 1: u_y, 2: p).
// Momentum row (a, i) is tested with v = phi_a e_i, continuity row (a, p) with q = phi_a:
//   rho/dt (c0 u - h, v) + c(w; u, v) + a(u, v) - (p, div v) + supg(w; u, p, v) = <h, v>_Gamma_N
//   (q, div u) + S(p, q) = 0
#include "engine/fem/block_pattern.hpp"
#include "engine/fem/p1_triangle.hpp"
#include "engine/fluid/fluid_params.hpp"

namespace engine {

struct KernelParams {
  double rho = 1.0;
  double eta = 0.03;
  double inv_dt = 0.0;  // 1/dt; 0 in a steady (Picard) solve: no time derivative
  double time_coefficient = 1.0;  // c0 of the new velocity: 1 (Euler), 3/2 (BDF2)
  ViscousForm viscous_form = ViscousForm::symmetric;
  bool convection = true;
  bool supg = true;
  bool supg_time_scale = true;  // τ includes 2/dt (FluidParams::supg_time_scale)
  double pressure_stabilisation = 0.01;  // alpha of Brezzi–Pitkäranta
};

// Local system of one triangle: matrix = time + convection + viscous + coupling + pressure
// stabilisation + SUPG, right-hand side = what the history h contributes (time and SUPG time terms).
//   time             rho c0/dt (u, v)                           (consistent mass)
//   convection       rho (w.grad u, v) + rho/2 (div w u, v)     (Temam, skew-symmetric)
//   viscous          2 eta (D u, D v) or eta (grad u, grad v)
//   coupling         -(p, div v) + (q, div u)
//   stabilisation    alpha h_K^2/eta (grad p, grad q)           (Brezzi–Pitkäranta)
//   SUPG             tau (w.grad v, rho/dt (c0 u - h) + rho w.grad u + grad p)
// w: advecting velocity at the three vertices, h: the time history there.
void element_system(const P1Triangle& k, const std::array<Vector2, 3>& w, const std::array<Vector2, 3>& h,
                    const KernelParams& params, Matrix9& matrix, Vector9& rhs);
// The Euler step's kernel: h = w = u^n.
inline void element_system(const P1Triangle& k, const std::array<Vector2, 3>& w, const KernelParams& params,
                           Matrix9& matrix, Vector9& rhs) {
  element_system(k, w, w, params, matrix, rhs);
}

// SUPG parameter (Tezduyar): tau = ((2/dt)^2 + (2|w|/h_w)^2 + (4 nu/h_w^2)^2)^(-1/2), with the
// element length along the flow h_w = 2|w| / sum_a |w.grad phi_a| (the diameter when w = 0).
double supg_tau(const P1Triangle& k, const Vector2& w_mean, const KernelParams& params);

// The pressure stabilisation's weight on a triangle, alpha h_K^2 / eta (h_K the longest edge).
inline double pressure_stabilisation_weight(const P1Triangle& k, const KernelParams& params) {
  return params.pressure_stabilisation * k.diameter * k.diameter / params.eta;
}

// Consistent P1 mass matrix entry int phi_a phi_b = area/12 (1 + delta_ab).
inline double mass_entry(double area, int a, int b) { return area / 12.0 * (a == b ? 2.0 : 1.0); }

}  // namespace engine
