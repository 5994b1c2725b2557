// Quick: the body-fitted reference's pieces (engine/bodyfitted/, issue 10 part
// 2): the slit mesh (duplicated face vertices, the shared tip), P2/P1
// Taylor–Hood reproducing plane Poiseuille flow exactly, its convergence order
// on a manufactured Navier–Stokes solution (Newton), the reaction loads against
// the traction integral on smooth cases, and the fixed-leaflet Stokes solve at
// h = 1/16 (power identity, mass, sign of the loads, reaction vs traction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "engine/bodyfitted/body_fitted.hpp"
#include "engine/bodyfitted/taylor_hood.hpp"

namespace {

using namespace engine::bodyfitted;
using engine::Point;

TagCondition on(int tag) {
  TagCondition c;
  c.tag = tag;
  return c;
}

SlitMeshParams leaflet_mesh(double theta, double h) {
  SlitMeshParams p;
  p.theta_deg = theta;
  p.h = h;
  return p;
}

TEST(SlitMesh, FacesAreDuplicatedAndTheTipIsShared) {
  for (double theta : {90.0, 20.0}) {
    const SlitMesh m = make_slit_mesh(leaflet_mesh(theta, 1.0 / 16));
    double area = 0;
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
      EXPECT_GT(m.area(t), 0);
      area += m.area(t);
    }
    EXPECT_NEAR(area, 6.0, 1e-12);
    ASSERT_EQ(m.leaflet_up_vertices.size(), m.leaflet_down_vertices.size());
    ASSERT_GE(m.leaflet_up_vertices.size(), 10u);
    // Same positions, distinct ids, except the tip (shared, last) ...
    for (std::size_t i = 0; i < m.leaflet_up_vertices.size(); ++i) {
      const int a = m.leaflet_up_vertices[i], b = m.leaflet_down_vertices[i];
      EXPECT_NEAR((m.nodes[a] - m.nodes[b]).norm(), 0.0, 1e-15);
      if (i + 1 == m.leaflet_up_vertices.size()) {
        EXPECT_EQ(a, m.tip);
        EXPECT_EQ(b, m.tip);
      } else {
        EXPECT_NE(a, b);
      }
    }
    EXPECT_EQ(m.leaflet_up_vertices.front(), m.hinge_up);
    EXPECT_EQ(m.leaflet_down_vertices.front(), m.hinge_down);
    EXPECT_NEAR((m.nodes[m.tip] - m.tip_point).norm(), 0.0, 1e-12);
    // ... and no triangle uses a vertex and its copy; the two faces lie on
    // opposite sides.
    std::map<int, int> partner;
    for (std::size_t i = 0; i + 1 < m.leaflet_up_vertices.size(); ++i)
      partner[m.leaflet_up_vertices[i]] = m.leaflet_down_vertices[i];
    const double th = theta * std::numbers::pi / 180;
    const Point dir(std::cos(th), -std::sin(th));
    for (const auto& t : m.triangles) {
      std::set<int> ids(t.begin(), t.begin() + 3);
      const Point c = (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]]) / 3.0;
      const double side = dir.x() * (c.y() - m.hinge.y()) - dir.y() * (c.x() - m.hinge.x());
      for (const auto& [up, down] : partner) {
        EXPECT_FALSE(ids.count(up) && ids.count(down));
        if (ids.count(up)) {
          EXPECT_LT(side, 0);
        }
        if (ids.count(down)) {
          EXPECT_GT(side, 0);
        }
      }
    }
    // Each face: a chain of edges of total length L, the domain on its side.
    for (const char* face : {"leaflet_up", "leaflet_down"}) {
      double length = 0;
      int edges = 0;
      for (const auto& e : m.edges)
        if (e.tag == m.tag(face)) {
          length += (m.nodes[e.n[1]] - m.nodes[e.n[0]]).norm();
          ++edges;
          EXPECT_NEAR((m.nodes[e.n[2]] - 0.5 * (m.nodes[e.n[0]] + m.nodes[e.n[1]])).norm(), 0.0, 1e-15);
        }
      EXPECT_NEAR(length, 0.8, 1e-12) << face;
      EXPECT_EQ(edges + 1, static_cast<int>(m.leaflet_up_vertices.size()));
    }
    // The P1 mesh is valid for the engine (orientation, boundary, tags).
    EXPECT_NO_THROW(engine::validate(m.p1()));
    // Graded: the tip edges are much smaller than h.
    double tip_edge = 1;
    for (const auto& e : m.edges)
      if (e.n[0] == m.tip || e.n[1] == m.tip) tip_edge = std::min(tip_edge, (m.nodes[e.n[1]] - m.nodes[e.n[0]]).norm());
    EXPECT_LT(tip_edge, 0.1 / 16);
  }
}

// Plane Poiseuille u = G/(2 eta)(1 - y^2) lies in P2 x P1: reproduced to
// round-off, in the gradient form under pressure tractions and in the symmetric
// form under the exact traction vector.
TEST(TaylorHood, PoiseuilleIsExact) {
  SlitMeshParams mp;
  mp.leaflet = false;
  mp.length = 2.0;
  mp.h = 1.0 / 4;
  mp.far_factor = 1.0;
  const SlitMesh m = make_slit_mesh(mp);
  const double eta = 0.3, G = 0.9;
  auto exact = [&](const Point& x) { return Vec2(G / (2 * eta) * (1 - x.y() * x.y()), 0.0); };
  for (bool symmetric : {false, true}) {
    TaylorHoodProblem pb;
    pb.eta = eta;
    pb.symmetric = symmetric;
    TagCondition inlet = on(m.tag("inlet")), outlet = on(m.tag("outlet")), wall = on(m.tag("wall")),
                 axis = on(m.tag("axis"));
    inlet.pressure = G * 2.0;
    wall.fix_x = wall.fix_y = true;
    axis.fix_y = true;
    if (symmetric) {  // sigma n = -p n + (0, -G y n_x): the shear eta du_x/dy =
                      // -G y on the ends
      inlet.traction = [&](const Point& x) { return Vec2(0.0, G * x.y()); };
      outlet.traction = [&](const Point& x) { return Vec2(0.0, -G * x.y()); };
    }
    pb.conditions = {inlet, outlet, wall, axis};
    TaylorHood th(m, pb);
    Eigen::VectorXd u;
    const NewtonReport rep = th.solve(u, Eigen::VectorXd::Zero(th.num_unknowns()));
    EXPECT_LE(rep.iterations, 1);
    double err = 0, perr = 0;
    for (int n = 0; n < m.num_nodes(); ++n)
      err = std::max(err, (Vec2(u[th.velocity_dof(n, 0)], u[th.velocity_dof(n, 1)]) - exact(m.nodes[n])).norm());
    for (int v = 0; v < m.num_vertices; ++v)
      perr = std::max(perr, std::abs(u[th.pressure_dof(v)] - G * (2.0 - m.nodes[v].x())));
    std::printf(
        "Poiseuille (%s form): max nodal velocity error %.2e (u_max "
        "1.5), pressure %.2e\n",
        symmetric ? "symmetric" : "gradient", err, perr);
    EXPECT_LT(err, 1e-11);
    EXPECT_LT(perr, 1e-10);
    // Reaction force on the wall nodes = -int sigma n over the wall: the shear
    // G per unit length.
    const Vec2 f = th.reaction_force(th.residual(u, u), th.nodes_on({m.tag("wall")}));
    const Vec2 ft = th.traction_force(u, m.tag("wall"));
    EXPECT_NEAR(f.x(), G * 2.0, 1e-10);
    EXPECT_NEAR(ft.x(), G * 2.0, 1e-10);
    // Power identity of steady Stokes: the traction work is the dissipation.
    EXPECT_NEAR(th.traction_power(u, m.tag("inlet")) + th.traction_power(u, m.tag("outlet")), th.viscous_dissipation(u),
                1e-10 * th.viscous_dissipation(u));
  }
}

// Manufactured Navier–Stokes solution u = (sin x cos y, -cos x sin y), p = cos
// x sin y on [0, 2] x [0, 1], Dirichlet except the traction outlet; Newton.
// Velocity L2 error at order 3, pressure L2 at order 2; the reaction force on
// the Dirichlet boundary converges faster than the traction integral.
struct Manufactured {
  double l2u = 0, l2p = 0;
  double reaction_error = 0, traction_error = 0;
  int newton = 0;
};

Manufactured manufactured(double h) {
  const double rho = 1.0, eta = 0.1;
  SlitMeshParams mp;
  mp.leaflet = false;
  mp.length = 2.0;
  mp.h = h;
  mp.far_factor = 1.0;
  mp.corner_radius = 1e-3;  // no corner refinement: the solution is smooth
  const SlitMesh m = make_slit_mesh(mp);
  auto uex = [](const Point& x) { return Vec2(std::sin(x.x()) * std::cos(x.y()), -std::cos(x.x()) * std::sin(x.y())); };
  auto pex = [](const Point& x) { return std::cos(x.x()) * std::sin(x.y()); };
  auto sigma = [&](const Point& x) {  // exact stress
    const double c = std::cos(x.x()) * std::cos(x.y());
    Eigen::Matrix2d s;
    s << -pex(x) + 2 * eta * c, 0.0, 0.0, -pex(x) - 2 * eta * c;
    return s;
  };
  TaylorHoodProblem pb;
  pb.rho = rho;
  pb.eta = eta;
  pb.convection = Convection::newton;
  pb.body_force = [&](const Point& x) {
    const double sx = std::sin(x.x()), cx = std::cos(x.x()), sy = std::sin(x.y()), cy = std::cos(x.y());
    return Vec2(2 * eta * sx * cy - sx * sy + rho * sx * cx, -2 * eta * cx * sy + cx * cy + rho * sy * cy);
  };
  TagCondition inlet = on(m.tag("inlet")), outlet = on(m.tag("outlet")), wall = on(m.tag("wall")),
               axis = on(m.tag("axis"));
  for (TagCondition* c : {&inlet, &wall, &axis}) {
    c->fix_x = c->fix_y = true;
    c->value = uex;
  }
  outlet.traction = [&](const Point& x) { return Vec2(sigma(x) * Vec2(1.0, 0.0)); };
  pb.conditions = {inlet, outlet, wall, axis};
  TaylorHood th(m, pb);
  Eigen::VectorXd u;
  Manufactured out;
  out.newton = th.solve(u, Eigen::VectorXd::Zero(th.num_unknowns())).iterations;
  // L2 errors (7-point rule on each triangle, via the P2 basis)
  const double ql[3][3] = {{2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  double eu = 0, ep = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const auto& k = m.triangles[t];
    const Point &x0 = m.nodes[k[0]], &x1 = m.nodes[k[1]], &x2 = m.nodes[k[2]];
    const double a = m.area(t);
    Vec2 gl[3] = {Vec2(x1.y() - x2.y(), x2.x() - x1.x()) / (2 * a), Vec2(x2.y() - x0.y(), x0.x() - x2.x()) / (2 * a),
                  Vec2(x0.y() - x1.y(), x1.x() - x0.x()) / (2 * a)};
    for (const auto& l : ql) {  // degree-2 rule: enough for an error order
      double n[6];
      Vec2 g[6];
      p2_basis(l, gl, n, g);
      const Point x = l[0] * x0 + l[1] * x1 + l[2] * x2;
      Vec2 uh = Vec2::Zero();
      for (int i = 0; i < 6; ++i) uh += n[i] * Vec2(u[th.velocity_dof(k[i], 0)], u[th.velocity_dof(k[i], 1)]);
      double ph = 0;
      for (int i = 0; i < 3; ++i) ph += l[i] * u[th.pressure_dof(k[i])];
      eu += a / 3 * (uh - uex(x)).squaredNorm();
      ep += a / 3 * std::pow(ph - pex(x), 2);
    }
  }
  out.l2u = std::sqrt(eu);
  out.l2p = std::sqrt(ep);
  // The force of the fluid on the Dirichlet boundary: -int sigma n (5-point
  // Gauss per edge).
  Vec2 exact_force = Vec2::Zero();
  const std::vector<int> tags{m.tag("inlet"), m.tag("wall"), m.tag("axis")};
  for (const auto& e : m.edges) {
    if (std::find(tags.begin(), tags.end(), e.tag) == tags.end()) continue;
    const Point a = m.nodes[e.n[0]], b = m.nodes[e.n[1]];
    const Vec2 d = b - a;
    const Vec2 nrm(d.y() / d.norm(), -d.x() / d.norm());
    const double gs[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
    const double gw[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                          0.1184634425280945};
    for (int i = 0; i < 5; ++i) exact_force -= gw[i] * d.norm() * sigma(a + gs[i] * d) * nrm;
  }
  const Vec2 reaction = th.reaction_force(th.residual(u, u), th.nodes_on(tags));
  Vec2 traction = Vec2::Zero();
  for (int tag : tags) traction += th.traction_force(u, tag);
  out.reaction_error = (reaction - exact_force).norm() / exact_force.norm();
  out.traction_error = (traction - exact_force).norm() / exact_force.norm();
  return out;
}

TEST(TaylorHood, ManufacturedNavierStokesConvergesAtOrderThreeAndReactionsBeatTractions) {
  std::vector<Manufactured> r;
  const double hs[3] = {1.0 / 4, 1.0 / 8, 1.0 / 16};
  for (double h : hs) r.push_back(manufactured(h));
  std::printf(
      "| h | L2 u | order | L2 p | order | reaction force error | "
      "traction integral error | Newton |\n");
  for (int i = 0; i < 3; ++i) {
    const double ou = i ? std::log2(r[i - 1].l2u / r[i].l2u) : NAN;
    const double op = i ? std::log2(r[i - 1].l2p / r[i].l2p) : NAN;
    std::printf("| 1/%g | %.3e | %.2f | %.3e | %.2f | %.2e | %.2e | %d |\n", 1 / hs[i], r[i].l2u, ou, r[i].l2p, op,
                r[i].reaction_error, r[i].traction_error, r[i].newton);
    EXPECT_LE(r[i].newton, 6);
  }
  // Unstructured (non-nested) meshes: the orders scatter a little around 3
  // and 2.
  EXPECT_GT(std::log2(r[1].l2u / r[2].l2u), 2.6);
  EXPECT_GT(std::log2(r[1].l2p / r[2].l2p), 1.7);
  for (const auto& x : r) EXPECT_LT(x.reaction_error, x.traction_error);
  EXPECT_LT(r[2].reaction_error, 1e-4);
}

// Fixed leaflet, steady Stokes, h = 1/16 (the coarsest ladder level): the
// discrete power identity p_in Q = P_visc to round-off, mass in = out, the
// loads open the valve, and the reaction loads near the traction integral
// (which converges more slowly: the tip singularity).
TEST(BodyFitted, FixedLeafletStokesCoarse) {
  for (double theta : {90.0, 10.0}) {
    BodyFittedCase c;
    c.mesh = leaflet_mesh(theta, 1.0 / 16);
    const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
    const BodyFittedLoads& l = r.loads;
    std::printf(
        "theta %g: %d vertices, %d unknowns, Q %.4f, P_visc %.2f, F_x "
        "%.4f (traction %.4f), M %.4f (traction %.4f)\n",
        theta, r.vertices, r.unknowns, l.Q, l.P_visc, l.F_x, l.F_x_traction, l.M, l.M_traction);
    EXPECT_NEAR(l.P_in, 500.0 * l.Q, 1e-10 * l.P_in);
    EXPECT_NEAR(l.P_in, l.P_visc, 1e-9 * l.P_visc);
    EXPECT_NEAR(l.Q, l.Q_out, 1e-10 * l.Q);
    EXPECT_GT(l.F_x, 0);
    EXPECT_GT(l.M, 0);
    EXPECT_NEAR(l.F_x, l.F_x_traction, 0.02 * l.F_x);
    EXPECT_NEAR(l.M, l.M_traction, 0.03 * l.M);
    if (theta == 90.0) EXPECT_NEAR(l.F_y, 0.0,
                                   1e-3 * l.F_x);  // the embedded method finds F_y ~ 1e-7 |F| at 90°
  }
}

TEST(BodyFitted, RichardsonOnAKnownSequence) {
  // f_k = 1 + 0.3 (h_k)^2 + tiny: order 2, value 1.
  std::vector<double> f;
  for (int k = 0; k < 4; ++k) f.push_back(1.0 + 0.3 * std::pow(0.5, 2 * k));
  const Extrapolation e = richardson(f);
  EXPECT_TRUE(e.asymptotic);
  EXPECT_TRUE(e.confirmed);
  EXPECT_NEAR(e.order, 2.0, 1e-12);
  EXPECT_NEAR(e.value, 1.0, 1e-12);
  EXPECT_FALSE(richardson({1.0, 0.9, 0.95}).asymptotic);  // not monotone
  const Extrapolation flat = richardson({2.0, 2.0 + 1e-7, 2.0 - 1e-7});
  EXPECT_TRUE(flat.at_noise);
  EXPECT_NEAR(flat.uncertainty, 1e-7, 1e-9);
}

}  // namespace

namespace {

// Steady Navier–Stokes at a fixed angle (45°, p_in = 50: Re ~ 100 on the jet) by Newton from Stokes
// with continuation in p_in: converges, and the discrete energy identity of the Temam form tested
// with u, P_in = P_visc + kinetic outflow + backflow dissipation, holds to the Newton tolerance.
TEST(BodyFitted, SteadyNavierStokesNewton) {
  BodyFittedCase c;
  c.mesh = leaflet_mesh(45.0, 1.0 / 8);
  c.convection = true;
  c.inlet_pressure = 50.0;
  c.continuation_steps = 4;
  const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
  const BodyFittedLoads& l = r.loads;
  std::printf("steady NS 45°, p_in 50, h 1/8: Newton %d, Q %.5f, P_in %.4f = P_visc %.4f + kinetic %.4f + backflow %.2e, F_x %.4f, M %.4f\n",
              r.newton_iterations, l.Q, l.P_in, l.P_visc, l.P_kinetic, l.D_backflow, l.F_x, l.M);
  EXPECT_LE(r.newton_iterations, 30);
  EXPECT_NEAR(l.P_in, l.P_visc + l.P_kinetic + l.D_backflow, 1e-7 * l.P_in);
  EXPECT_NEAR(l.Q, l.Q_out, 1e-9 * l.Q);
  EXPECT_GT(l.P_kinetic, 0.3 * l.P_in);  // inertia matters: the jet carries its kinetic energy out
  EXPECT_GT(l.F_x, 0);
  EXPECT_GT(l.M, 0);
}

// Unsteady Navier–Stokes from rest under a constant p_in, backward Euler: the SPEC's semi-implicit
// step and the fully implicit (Newton) step agree to O(dt); mass in = out every step; the flow
// accelerates.
TEST(BodyFitted, UnsteadyNavierStokesFromRest) {
  std::vector<BodyFittedLoads> last;
  for (bool semi : {true, false}) {
    BodyFittedCase c;
    c.mesh = leaflet_mesh(20.0, 1.0 / 8);
    c.convection = true;
    c.t_end = 0.02;
    c.dt = 2e-3;
    c.semi_implicit = semi;
    const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
    ASSERT_EQ(r.history.size(), 10u);
    for (std::size_t k = 0; k < r.history.size(); ++k) {
      EXPECT_NEAR(r.history[k].Q, r.history[k].Q_out, 1e-9 * std::abs(r.history[k].Q));
      if (k) EXPECT_GT(r.history[k].Q, r.history[k - 1].Q);
    }
    std::printf("unsteady NS 20°, h 1/8, dt 2e-3, t = 0.02 (%s): Q %.5f, F_x %.5f, M %.5f\n",
                semi ? "semi-implicit" : "implicit", r.loads.Q, r.loads.F_x, r.loads.M);
    last.push_back(r.loads);
  }
  EXPECT_NEAR(last[0].Q, last[1].Q, 0.02 * last[1].Q);
  EXPECT_NEAR(last[0].M, last[1].M, 0.02 * std::abs(last[1].M));
}

// The time schemes' orders: a smooth start p_in = 25 (1 - cos(2 pi t / 0.04)) from rest, Navier–Stokes
// semi-implicit, 20° leaflet, h = 1/8; Q, M at t = 0.04 for dt = 1e-3, 5e-4, 2.5e-4. The ratio of
// successive differences is 2^p: backward Euler p ~ 1, BDF2 (its first step an Euler step, its
// convection advected by the extrapolation 2 u^n - u^{n-1}) p ~ 2. Measured: Euler 1.00 (Q, M),
// BDF2 2.16 (Q), 1.95 (M); at dt = 4e-3 .. 1e-3 BDF2's M order is 1.68, not yet asymptotic.
// Tolerance: p within 0.3 of the scheme's order.
TEST(BodyFitted, TheTimeSchemesConvergeAtTheirOrders) {
  using engine::TimeScheme;
  for (TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2}) {
    std::vector<double> q, m;
    for (double dt : {1e-3, 5e-4, 2.5e-4}) {
      BodyFittedCase c;
      c.mesh = leaflet_mesh(20.0, 1.0 / 8);
      c.convection = true;
      c.inlet_pressure_t = [](double t) { return 25.0 * (1.0 - std::cos(2.0 * std::numbers::pi * t / 0.04)); };
      c.t_end = 0.04;
      c.dt = dt;
      c.time_scheme = scheme;
      const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
      q.push_back(r.loads.Q);
      m.push_back(r.loads.M);
    }
    const double order = scheme == TimeScheme::euler ? 1.0 : 2.0;
    const double pq = std::log2((q[0] - q[1]) / (q[1] - q[2])), pm = std::log2((m[0] - m[1]) / (m[1] - m[2]));
    std::printf("%s: Q %.8f %.8f %.8f (order %.2f), M %.8f %.8f %.8f (order %.2f)\n",
                scheme == TimeScheme::euler ? "Euler" : "BDF2", q[0], q[1], q[2], pq, m[0], m[1], m[2], pm);
    EXPECT_NEAR(pq, order, 0.3);
    EXPECT_NEAR(pm, order, 0.3);
  }
}

}  // namespace

// The unsteady solves on an aged LU (FactorisationReuse): GMRES to 1e-12 on the LU of an earlier
// step's Jacobian gives the fresh-LU run's loads within 1e-9 of their scale (measured at h = 1/32
// in bench/reference_step: at most 1.5e-12), with fewer factorisations than steps; a GMRES
// allowed too few iterations falls back to a fresh LU and still gives them. Tolerance 1e-9: the
// GMRES residual 1e-12 relative, amplified by the step's conditioning and accumulated over 40 steps.
TEST(BodyFitted, AnAgedFactorisationGivesTheFreshOnesLoads) {
  auto run = [](double cost, int max_iterations) {
    BodyFittedCase c;
    c.mesh = leaflet_mesh(45.0, 1.0 / 8);
    c.convection = true;
    c.inlet_pressure_t = [](double t) { return 500.0 * std::sin(2.0 * std::numbers::pi * t / 0.16); };
    c.t_end = 0.08;
    c.dt = 2e-3;
    c.time_scheme = engine::TimeScheme::bdf2;
    c.reuse.factorisation_cost = cost;
    c.reuse.max_iterations = max_iterations;
    return solve_body_fitted_fixed_leaflet(c);
  };
  const BodyFittedResult fresh = run(0, 80), aged = run(30, 80), starved = run(30, 2);
  EXPECT_EQ(fresh.linear.factorisations, 40);
  EXPECT_EQ(fresh.linear.gmres_iterations, 0);
  EXPECT_LT(aged.linear.factorisations, 20);
  EXPECT_GT(aged.linear.gmres_iterations, 0);
  EXPECT_EQ(aged.linear.fallbacks, 0);
  EXPECT_GT(starved.linear.fallbacks, 0);
  for (const BodyFittedResult* r : {&aged, &starved}) {
    ASSERT_EQ(r->history.size(), fresh.history.size());
    double q = 0, m = 0, p = 0, fx = 0;
    for (const BodyFittedLoads& l : fresh.history)
      q = std::max(q, std::abs(l.Q)), m = std::max(m, std::abs(l.M)), p = std::max(p, l.P_visc),
      fx = std::max(fx, std::abs(l.F_x));
    for (std::size_t k = 0; k < fresh.history.size(); ++k) {
      EXPECT_NEAR(r->history[k].Q, fresh.history[k].Q, 1e-9 * q) << k;
      EXPECT_NEAR(r->history[k].M, fresh.history[k].M, 1e-9 * m) << k;
      EXPECT_NEAR(r->history[k].F_x, fresh.history[k].F_x, 1e-9 * fx) << k;
      EXPECT_NEAR(r->history[k].P_visc, fresh.history[k].P_visc, 1e-9 * p) << k;
    }
  }
  std::printf("40 steps at h 1/8: fresh %ld factorisations; aged %ld (%ld GMRES iterations); starved %ld, %ld "
              "fallbacks\n",
              fresh.linear.factorisations, aged.linear.factorisations, aged.linear.gmres_iterations,
              starved.linear.factorisations, starved.linear.fallbacks);
}
