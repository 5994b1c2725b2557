#include "engine/bodyfitted/body_fitted.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "engine/bodyfitted/taylor_hood.hpp"
#include "engine/common/errors.hpp"
#include "engine/common/stopwatch.hpp"

namespace engine::bodyfitted {

namespace {

TaylorHoodProblem channel_problem(const SlitMesh& mesh, const BodyFittedCase& c, double p_in) {
  TaylorHoodProblem pb;
  pb.rho = c.rho;
  pb.eta = c.eta;
  pb.symmetric = c.symmetric;
  TagCondition inlet;
  inlet.tag = mesh.tag("inlet");
  inlet.fix_y = c.inlet_zero_tangential;
  inlet.pressure = p_in;
  TagCondition outlet;
  outlet.tag = mesh.tag("outlet");
  outlet.pressure = c.outlet_pressure;
  outlet.backflow = c.outlet_backflow;
  TagCondition wall;
  wall.tag = mesh.tag("wall");
  wall.fix_x = wall.fix_y = true;
  TagCondition axis;
  axis.tag = mesh.tag("axis");
  axis.fix_y = true;
  pb.conditions = {inlet, outlet, wall, axis};
  if (c.mesh.leaflet)
    for (const char* face : {"leaflet_up", "leaflet_down"}) {
      TagCondition leaf;
      leaf.tag = mesh.tag(face);
      leaf.fix_x = leaf.fix_y = true;
      pb.conditions.push_back(leaf);
    }
  return pb;
}

void set_inlet_pressure(TaylorHood& th, double p_in) {
  for (auto& bc : th.problem().conditions)
    if (bc.tag == th.mesh().tag("inlet")) bc.pressure = p_in;
}

// The loads of the state u the last solve returned (its residual R(u) is the solve's).
BodyFittedLoads loads_of(const TaylorHood& th, const Eigen::VectorXd& u, const std::vector<int>& leaflet_nodes,
                         const BodyFittedCase& c, double t) {
  const SlitMesh& m = th.mesh();
  BodyFittedLoads l;
  l.t = t;
  l.Q = -th.flux(u, m.tag("inlet"));
  l.Q_out = th.flux(u, m.tag("outlet"));
  l.P_visc = th.viscous_dissipation(u);
  l.P_in = th.traction_power(u, m.tag("inlet"));
  if (c.convection) {
    l.P_kinetic = th.kinetic_flux(u, m.tag("inlet")) + th.kinetic_flux(u, m.tag("outlet"));
    if (c.outlet_backflow) l.D_backflow = th.backflow_dissipation(u, m.tag("outlet"));
  }
  if (!c.mesh.leaflet) return l;
  const Eigen::VectorXd& r = th.residual_at_solution();
  const Vec2 f = th.reaction_force(r, leaflet_nodes);
  l.F_x = f.x();
  l.F_y = f.y();
  l.M = th.reaction_moment(r, leaflet_nodes, m.hinge);
  Vec2 ft = Vec2::Zero();
  double mt = 0;
  for (const char* face : {"leaflet_up", "leaflet_down"}) {
    ft += th.traction_force(u, m.tag(face));
    mt += th.traction_moment(u, m.tag(face), m.hinge);
  }
  l.F_x_traction = ft.x();
  l.F_y_traction = ft.y();
  l.M_traction = mt;
  return l;
}

}  // namespace

BodyFittedResult solve_body_fitted_fixed_leaflet(const BodyFittedCase& c) {
  if (!(c.rho > 0)) throw InvalidInput("bodyfitted.rho", std::to_string(c.rho), "must be positive");
  if (!(c.eta > 0)) throw InvalidInput("bodyfitted.eta", std::to_string(c.eta), "must be positive");
  if (c.t_end > 0 && !(c.dt > 0 && c.dt <= c.t_end))
    throw InvalidInput("bodyfitted.dt", std::to_string(c.dt), "must be in (0, t_end]");
  if (c.reuse.factorisation_cost > 0 && !(c.reuse.max_iterations >= 1 && c.reuse.max_age >= 1))
    throw InvalidInput("bodyfitted.reuse", std::to_string(c.reuse.max_iterations) + ", " + std::to_string(c.reuse.max_age),
                       "max_iterations and max_age must be >= 1");
  if (c.reuse.factorisation_cost > 0 && !(c.reuse.tolerance > 0 && c.reuse.tolerance < 1e-6))
    throw InvalidInput("bodyfitted.reuse.tolerance", std::to_string(c.reuse.tolerance),
                       "must be in (0, 1e-6): the GMRES residual is the reference's error");
  if (c.continuation_steps < 1)
    throw InvalidInput("bodyfitted.continuation_steps", std::to_string(c.continuation_steps), "must be >= 1");
  BodyFittedResult res;
  auto t0 = std::chrono::steady_clock::now();
  const SlitMesh mesh = make_slit_mesh(c.mesh);
  res.seconds_mesh = seconds_since(t0);
  res.vertices = mesh.num_vertices;
  res.nodes = mesh.num_nodes();
  res.triangles = static_cast<int>(mesh.triangles.size());
  res.smallest_edge = std::numeric_limits<double>::infinity();
  for (const auto& e : mesh.edges)
    if (e.tag == mesh.tag("leaflet_up") || e.tag == mesh.tag("leaflet_down"))
      if (e.n[0] == mesh.tip || e.n[1] == mesh.tip)
        res.smallest_edge = std::min(res.smallest_edge, (mesh.nodes[e.n[1]] - mesh.nodes[e.n[0]]).norm());

  t0 = std::chrono::steady_clock::now();
  auto p_at = [&](double t) { return c.inlet_pressure_t ? c.inlet_pressure_t(t) : c.inlet_pressure; };
  TaylorHood th(mesh, channel_problem(mesh, c, c.t_end > 0 ? p_at(0.0) : c.inlet_pressure));
  res.unknowns = th.num_unknowns();
  std::vector<int> leaflet_nodes;
  if (c.mesh.leaflet) {
    leaflet_nodes = th.nodes_on({mesh.tag("leaflet_up"), mesh.tag("leaflet_down")});
    std::erase_if(leaflet_nodes, [&](int n) { return n == mesh.hinge_up || n == mesh.hinge_down; });
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(th.num_unknowns());
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(th.num_unknowns());

  if (c.t_end <= 0) {
    // Stokes first (the initial guess of Newton), then Navier–Stokes by
    // continuation in p_in.
    th.problem().convection = Convection::none;
    NewtonReport rep = th.solve(u, none, c.newton_max_iterations, c.newton_tolerance);
    res.newton_iterations = rep.iterations;
    res.newton_residual = rep.residual;
    if (c.convection) {
      th.problem().convection = Convection::newton;
      for (int k = 1; k <= c.continuation_steps; ++k) {
        set_inlet_pressure(th, c.inlet_pressure * k / c.continuation_steps);
        if (k == 1 && c.continuation_steps > 1) {
          // the Stokes state was computed at the full pressure: rescale it to
          // the first step
          u *= 1.0 / c.continuation_steps;
        }
        rep = th.solve(u, none, c.newton_max_iterations, c.newton_tolerance);
        res.newton_iterations += rep.iterations;
        res.newton_residual = rep.residual;
      }
    }
    res.loads = loads_of(th, u, leaflet_nodes, c, 0.0);
  } else {
    th.problem().convection =
        c.convection ? (c.semi_implicit ? Convection::lagged : Convection::newton) : Convection::none;
    th.set_factorisation_reuse(c.reuse);
    const long steps = std::lround(c.t_end / c.dt);
    Eigen::VectorXd old = u, before_old = u;  // u^n, u^{n-1}
    Eigen::VectorXd history;                 // what the time term subtracts: u^n, or (4 u^n - u^{n-1})/3
    for (long n = 1; n <= steps; ++n) {
      const double t = n * c.dt;
      const bool second_order = c.time_scheme == TimeScheme::bdf2 && n >= 2;
      th.problem().inv_dt = (second_order ? 1.5 : 1.0) / c.dt;
      if (second_order) {
        history = (4.0 * old - before_old) / 3.0;
        th.problem().advecting = 2.0 * old - before_old;
      } else {
        history = old;
        th.problem().advecting.resize(0);
      }
      set_inlet_pressure(th, p_at(t));
      const NewtonReport rep = th.solve(u, history, c.newton_max_iterations, c.newton_tolerance);
      res.newton_iterations = std::max(res.newton_iterations, rep.iterations);
      res.newton_residual = std::max(res.newton_residual, rep.residual);
      double umax = 0;
      for (int i = 0; i < mesh.num_nodes(); ++i) umax = std::max(umax, std::hypot(u[2 * i], u[2 * i + 1]));
      if (!std::isfinite(umax) || umax > 1e4) throw Divergence(t, n, "body-fitted max |u| = " + std::to_string(umax));
      res.history.push_back(loads_of(th, u, leaflet_nodes, c, t));
      before_old = old;
      old = u;
    }
    res.loads = res.history.back();
  }
  res.seconds_solve = seconds_since(t0);
  res.linear = th.counts();
  return res;
}

Extrapolation richardson(const std::vector<double>& f, double ratio, double noise) {
  Extrapolation e;
  e.coarse_order = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = f.size();
  if (n < 3) return e;
  const double d_last = std::abs(f[n - 1] - f[n - 2]), d_prev = std::abs(f[n - 2] - f[n - 3]);
  if (d_last <= noise * std::abs(f[n - 1]) && d_prev <= noise * std::abs(f[n - 1])) {
    e.at_noise = true;
    e.value = f[n - 1];
    e.uncertainty = std::max(d_last, d_prev) / std::abs(f[n - 1]);
    return e;
  }
  auto order = [&](double a, double b, double cc, double& p) {
    const double d1 = a - b, d2 = b - cc;
    if (d2 == 0 || !(d1 / d2 > 1)) return false;
    p = std::log(d1 / d2) / std::log(ratio);
    return true;
  };
  double p = 0;
  if (!order(f[n - 3], f[n - 2], f[n - 1], p)) return e;
  e.asymptotic = true;
  e.order = p;
  const double factor = std::pow(ratio, p) - 1;
  e.value = f[n - 1] + (f[n - 1] - f[n - 2]) / factor;
  e.uncertainty = 1.25 * std::abs(f[n - 1] - f[n - 2]) / factor / std::abs(f[n - 1]);
  double pc = 0;
  if (n >= 4 && order(f[n - 4], f[n - 3], f[n - 2], pc)) {
    e.coarse_order = pc;
    e.confirmed = std::abs(pc - p) <= 0.5;
  }
  return e;
}

}  // namespace engine::bodyfitted
