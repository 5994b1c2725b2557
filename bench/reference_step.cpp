// The body-fitted reference's transient step (engine/bodyfitted): a fresh LU of every step's
// Jacobian against GMRES on the LU of an earlier step, refactorised by cost
// (FactorisationReuse), in one process. The case of protocols/fixed_leaflet_pulse.json: the
// leaflet fixed at θ, the paper's pulse from rest, dt = 2e-3, BDF2, the semi-implicit step.
//
//   OPENBLAS_NUM_THREADS=1 build/bench/reference_step [1/h = 32] [steps = 100] [θ = 45] [F ...]
//
// Prints per variant: mean wall time per step, factorisations, GMRES iterations per solve, the
// time in assembly / factorisation / solves, and the largest difference of Q, M and P_visc from
// the fresh-LU run over the steps, relative to each series' largest magnitude.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/bodyfitted/body_fitted.hpp"
#include "engine/fluid/pressure_pulse.hpp"

using namespace engine::bodyfitted;

namespace {

BodyFittedResult run(double n, int steps, double theta, double cost) {
  BodyFittedCase c;
  c.mesh.theta_deg = theta;
  c.mesh.h = 1.0 / n;
  c.convection = true;
  c.inlet_pressure_t = engine::PaperPulse{};
  c.dt = 2e-3;
  c.t_end = steps * c.dt;
  c.time_scheme = engine::TimeScheme::bdf2;
  c.reuse.factorisation_cost = cost;
  return solve_body_fitted_fixed_leaflet(c);
}

double largest_gap(const std::vector<BodyFittedLoads>& a, const std::vector<BodyFittedLoads>& b,
                   double BodyFittedLoads::*q) {
  double gap = 0, scale = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    gap = std::max(gap, std::abs(a[k].*q - b[k].*q));
    scale = std::max(scale, std::abs(b[k].*q));
  }
  return gap / scale;
}

}  // namespace

int main(int argc, char** argv) {
  const double n = argc > 1 ? std::atof(argv[1]) : 32.0;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 100;
  const double theta = argc > 3 ? std::atof(argv[3]) : 45.0;
  std::vector<double> costs{0.0};
  for (int a = 4; a < argc; ++a) costs.push_back(std::atof(argv[a]));
  if (costs.size() == 1) costs.push_back(30.0);

  std::printf("h = 1/%g, theta %g, steps 1..%d (dt 2e-3, BDF2, semi-implicit)\n", n, theta, steps);
  std::printf("| F | step [ms] | / fresh LU | factorisations | GMRES per solve | fallbacks | assembly [s] | "
              "factorise [s] | solves [s] | max gap Q | M | P_visc |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<BodyFittedLoads> fresh;
  double fresh_step = 0;
  int vertices = 0;
  for (double cost : costs) {
    const BodyFittedResult r = run(n, steps, theta, cost);
    const double step = 1e3 * r.seconds_solve / steps;
    if (cost == 0) fresh = r.history, fresh_step = step, vertices = r.vertices;
    const LinearSolveCounts& l = r.linear;
    const long gmres_solves = l.solves - l.factorisations + l.fallbacks;
    std::printf("| %g | %.1f | %.3f | %ld | %.2f | %ld | %.2f | %.2f | %.2f | %.1e | %.1e | %.1e |\n", cost, step,
                step / fresh_step, l.factorisations,
                gmres_solves ? static_cast<double>(l.gmres_iterations) / gmres_solves : 0.0, l.fallbacks,
                l.seconds_assemble, l.seconds_factorise, l.seconds_solve,
                largest_gap(r.history, fresh, &BodyFittedLoads::Q), largest_gap(r.history, fresh, &BodyFittedLoads::M),
                largest_gap(r.history, fresh, &BodyFittedLoads::P_visc));
    std::fflush(stdout);
  }
  std::printf("(%d vertices)\n", vertices);
  return 0;
}
