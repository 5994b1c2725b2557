// The pressure enrichment's geometry and forms (issue 10): the sub-triangles of the cut triangles
// partition them and integrate linear functions exactly; a manufactured pressure, linear on each
// side of a segment with a jump across it, lies in the enriched space (reproduced exactly at any
// point), and the discrete forms the pressure enters — (q, div u), -(p, div v) and the per-side
// stabilisation S(p, p) — equal their exact values for it, computed here independently by
// clipping each triangle with the half-plane and Green's formula. A piecewise-constant jump has
// S = 0: the stabilisation never acts across the surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/fem/dof_layout.hpp"
#include "engine/fem/p1_triangle.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/pressure_enrichment.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace {

using namespace engine;

// The line through a -> b; level > 0 on its left (the enrichment's side 1).
struct Line {
  Point a, b;
  double level(const Point& x) const {
    const Point t = (b - a).normalized();
    return Point(-t.y(), t.x()).dot(x - a);
  }
};

// Area and centroid of the part of triangle x where sign * level >= 0 (Sutherland-Hodgman
// clipping, then the shoelace formula): an independent check of split_triangle.
std::pair<double, Point> clipped(const std::array<Point, 3>& x, const Line& line, double sign) {
  std::vector<Point> polygon;
  for (int a = 0; a < 3; ++a) {
    const Point& p = x[a];
    const Point& q = x[(a + 1) % 3];
    const double dp = sign * line.level(p), dq = sign * line.level(q);
    if (dp >= 0) polygon.push_back(p);
    if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) polygon.push_back(p + dp / (dp - dq) * (q - p));
  }
  double area = 0;
  Point moment = Point::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& p = polygon[i];
    const Point& q = polygon[(i + 1) % polygon.size()];
    const double c = p.x() * q.y() - q.x() * p.y();
    area += 0.5 * c;
    moment += c * (p + q) / 6.0;
  }
  return {area, area > 0 ? Point(moment / area) : Point(Point::Zero())};
}

Mesh unit_square(double h) {
  RectangleMeshParams mp;
  mp.h = h;
  return make_rectangle(mp);
}

std::array<Point, 3> corners(const Mesh& mesh, int t) {
  const auto& tri = mesh.triangles[t];
  return {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
}

// Steady Stokes on the unit square with the projected stabilisation, traction on every side (the
// continuity rows then hold only S and its right-hand side when u = 0).
FluidSolver projected_stokes_solver(const Mesh& mesh) {
  FluidParams fluid;
  fluid.convection = false;
  fluid.pressure_stabilisation_form = PressureStabilisationForm::projected;
  return FluidSolver(mesh, fluid,
                     {{"left", TractionBoundary{}}, {"right", TractionBoundary{}}, {"bottom", TractionBoundary{}},
                      {"top", TractionBoundary{}}});
}

// The residuals of the bordered system's rows for (state, e), the enrichment's right-hand side
// included: A x + B e - b - fluid_rhs (fluid rows), C x + D e - enriched_rhs (enriched rows).
std::pair<Eigen::VectorXd, Eigen::VectorXd> row_residuals(const FluidSolver& solver,
                                                          const PressureEnrichment& enrichment,
                                                          const Eigen::VectorXd& state, const Eigen::VectorXd& jump) {
  Eigen::VectorXd fluid = solver.matrix() * state - solver.rhs();
  for (const auto& b : enrichment.b()) fluid[b.row] += b.value * jump[b.column];
  for (const auto& [row, value] : enrichment.fluid_rhs()) fluid[row] -= value;
  Eigen::VectorXd enriched = -enrichment.enriched_rhs();
  for (const auto& c : enrichment.c()) enriched[c.row] += c.value * state[c.column];
  for (const auto& d : enrichment.d()) enriched[d.row] += d.value * jump[d.column];
  return {fluid, enriched};
}

}  // namespace

TEST(CutGeometry, SubTrianglesPartitionAndIntegrateLinearFunctionsExactly) {
  const Mesh mesh = unit_square(0.1);
  const Line line{Point(0.23, 0.0), Point(0.71, 1.0)};  // spans the square: no free end
  const CutMesh cut = cut_mesh(mesh, {line.a, line.b}, false, TipRule::extended);
  EXPECT_TRUE(cut.end_triangles.empty());
  std::vector<char> is_cut(mesh.num_triangles(), 0);
  double area = 0, first_x = 0, first_y = 0;  // of side 1 (left of a -> b) over the square
  for (const CutElement& e : cut.elements) {
    is_cut[e.triangle] = 1;
    double sum = 0;
    for (const SubTriangle& t : e.pieces) {
      sum += t.area;
      EXPECT_GT(t.area, 0.0);
      for (const Point& x : t.x) EXPECT_GE((t.side == 1 ? 1 : -1) * line.level(x), -1e-12);
      if (t.side == 1) {
        area += t.area;
        first_x += t.area * t.centroid.x();
        first_y += t.area * t.centroid.y();
      }
    }
    EXPECT_NEAR(sum, mesh.area(e.triangle), 1e-14);
  }
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    if (is_cut[t]) continue;
    const auto x = corners(mesh, t);
    const double d = line.level((x[0] + x[1] + x[2]) / 3.0);
    for (const Point& p : x) EXPECT_GT(d * line.level(p), 0.0) << "an uncut triangle straddles the line";
    if (d > 0) {
      area += mesh.area(t);
      first_x += mesh.area(t) * (x[0] + x[1] + x[2]).x() / 3.0;
      first_y += mesh.area(t) * (x[0] + x[1] + x[2]).y() / 3.0;
    }
  }
  // Left of x = 0.23 + 0.48 y: area int x dy = 0.47, int int x = int x^2/2 dy, int int y = int x y dy.
  std::printf("side 1: area %.15f, int x %.15f, int y %.15f; %zu cut triangles, %d enriched vertices\n", area, first_x,
              first_y, cut.elements.size(), cut.size());
  EXPECT_NEAR(area, 0.47, 1e-14);
  EXPECT_NEAR(first_x, 0.5 * (0.23 * 0.23 + 0.23 * 0.48 + 0.48 * 0.48 / 3.0), 1e-14);
  EXPECT_NEAR(first_y, 0.23 / 2.0 + 0.48 / 3.0, 1e-14);
}

TEST(CutGeometry, ASurfaceAlongMeshEdgesAndTheTipRules) {
  // The closed leaflet's situation: the segment x = 0.5, y in [0.25, 1] lies on mesh edges; its
  // vertices have level 0 (side 0) and get the other side's pressure through the enrichment.
  const Mesh mesh = unit_square(0.1);
  const std::vector<Point> segment{Point(0.5, 1.0), Point(0.5, 0.25)};  // tip mid-edge
  const CutMesh tip = cut_mesh(mesh, segment, false, TipRule::tip_element);
  const CutMesh extended = cut_mesh(mesh, segment, false, TipRule::extended);
  const CutMesh crack = cut_mesh(mesh, segment, false, TipRule::crack);
  for (const CutElement& e : extended.elements) {
    double sum = 0;
    for (const SubTriangle& t : e.pieces) sum += t.area;
    EXPECT_NEAR(sum, mesh.area(e.triangle), 1e-14);
  }
  const auto on_line = [&](const CutMesh& c, double y_min) {
    int count = 0;
    for (int v : c.enriched_vertices) {
      EXPECT_EQ(mesh.vertices[v].x(), 0.5);
      count += mesh.vertices[v].y() >= y_min - 1e-12;
    }
    return count;
  };
  std::printf("enriched: tip_element %d, extended %d, crack %d; end triangles %zu\n", tip.size(), extended.size(),
              crack.size(), tip.end_triangles.size());
  // The tip at y = 0.25 lies on the edge (0.5, 0.2)-(0.5, 0.3): the two triangles on that edge hold it.
  EXPECT_EQ(tip.end_triangles.size(), 2u);
  EXPECT_EQ(tip.size(), 8);           // y = 0.3 .. 1.0
  EXPECT_EQ(on_line(tip, 0.3), 8);
  EXPECT_EQ(extended.size(), 9);      // and y = 0.2, through the tip triangles
  EXPECT_EQ(on_line(extended, 0.2), 9);
  EXPECT_EQ(crack.size(), 7);         // not the tip triangles' vertices (y = 0.2, 0.3)
  EXPECT_EQ(on_line(crack, 0.4), 7);
}

TEST(ManufacturedJump, LinearPressuresOnEachSideAreReproducedAndTheirFormsAreExact) {
  const Mesh mesh = unit_square(1.0 / 16);
  const Line line{Point(0.23, 0.0), Point(0.71, 1.0)};
  FluidParams fluid;
  fluid.convection = false;
  FluidSolver solver(mesh, fluid,
                     {{"left", TractionBoundary{}}, {"right", TractionBoundary{}}, {"bottom", TractionBoundary{}},
                      {"top", TractionBoundary{}}});
  solver.assemble_steady();
  const PressureEnrichment enrichment(solver, {line.a, line.b}, false, {PressureJump::heaviside, TipRule::extended});
  ASSERT_GT(enrichment.size(), 0);

  const auto p_minus = [](const Point& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y(); };
  const auto p_plus = [](const Point& x) { return 4.0 - x.x() + 0.5 * x.y(); };
  // A vertex on the line (|level| <= 1e-9 of the surface's size: (0.5, 0.5625) here) is on side 0.
  const auto exact = [&](const Point& x) { return line.level(x) > 1e-9 ? p_plus(x) : p_minus(x); };
  // The enriched interpolant: nodal value on the node's side, e = the jump continued to the node.
  Eigen::VectorXd state = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  Eigen::VectorXd jump(enrichment.size());
  for (int v = 0; v < mesh.num_vertices(); ++v) state[dof::index(v, dof::p)] = exact(mesh.vertices[v]);
  for (int k = 0; k < enrichment.size(); ++k) {
    const Point& x = mesh.vertices[enrichment.cut().enriched_vertices[k]];
    jump[k] = p_plus(x) - p_minus(x);
  }

  // 1. Reproduced at any point.
  const PointLocator locator(mesh);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point x(unit(random), unit(random));
    if (std::abs(line.level(x)) < 1e-9) continue;
    worst = std::max(worst, std::abs(*enrichment.pressure_at(mesh, locator, state, jump, x) - exact(x)));
  }
  std::printf("max |p_h - p| at 5000 points: %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);

  // 2. The divergence forms against a random P1 velocity v.
  Eigen::VectorXd velocity = Eigen::VectorXd::Zero(state.size()), pressure = Eigen::VectorXd::Zero(state.size());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    velocity[dof::index(v, dof::ux)] = unit(random) - 0.5;
    velocity[dof::index(v, dof::uy)] = unit(random) - 0.5;
    pressure[dof::index(v, dof::p)] = state[dof::index(v, dof::p)];
  }
  double exact_b = 0, exact_s = 0;
  const double alpha = fluid.pressure_stabilisation, eta = fluid.eta;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto x = corners(mesh, t);
    const P1Triangle k = P1Triangle::of(mesh, t);
    double div = 0;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) div += velocity[dof::index(mesh.triangles[t][a], i)] * k.gradient[a][i];
    const auto [area_minus, centre_minus] = clipped(x, line, -1.0);
    const auto [area_plus, centre_plus] = clipped(x, line, 1.0);
    exact_b += div * (area_minus * p_minus(centre_minus) + area_plus * p_plus(centre_plus));
    // |grad p-| = |(2, -3)|, |grad p+| = |(-1, 0.5)|.
    exact_s += alpha * k.diameter * k.diameter / eta * (area_minus * 13.0 + area_plus * 1.25);
  }
  const SparseMatrix& a = solver.matrix();
  const Eigen::VectorXd av = a * velocity, ap = a * pressure;
  double continuity = 0, momentum = 0, stabilisation = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    continuity += pressure[dof::index(v, dof::p)] * av[dof::index(v, dof::p)];  // sum_a p_a (phi_a, div v)
    stabilisation += pressure[dof::index(v, dof::p)] * ap[dof::index(v, dof::p)];
    for (int i = 0; i < 2; ++i) momentum += velocity[dof::index(v, i)] * ap[dof::index(v, i)];  // -(p_std, div v)
  }
  for (const auto& c : enrichment.c())
    if (c.column % dof::per_vertex != dof::p) continuity += jump[c.row] * c.value * velocity[c.column];
  for (const auto& b : enrichment.b()) {
    if (b.row % dof::per_vertex != dof::p) momentum += velocity[b.row] * b.value * jump[b.column];
    else stabilisation += 2.0 * pressure[b.row] * b.value * jump[b.column];
  }
  for (const auto& d : enrichment.d()) stabilisation += jump[d.row] * d.value * jump[d.column];
  std::printf("(p_h, div v) = %.15e (exact %.15e), -(p_h, div v) = %.15e, S(p_h, p_h) = %.15e (exact %.15e)\n",
              continuity, exact_b, momentum, stabilisation, exact_s);
  EXPECT_NEAR(continuity, exact_b, 1e-12 * std::abs(exact_b) + 1e-13);
  EXPECT_NEAR(momentum, -exact_b, 1e-12 * std::abs(exact_b) + 1e-13);
  EXPECT_NEAR(stabilisation, exact_s, 1e-12 * exact_s);

  // 3. The energy budget's pointwise S, through the correction, agrees with the exact value.
  const EnergyCorrection correction = enrichment.energy_correction(solver, state, jump);
  const EnergyBudget& e = solver.accept(state, 0.0, 0.0, &correction);
  std::printf("budget S = %.15e (uncut %.6e, cut -/+ %.6e %.6e)\n", e.pressure_stabilisation_total(),
              e.pressure_stabilisation, e.pressure_stabilisation_cut_minus, e.pressure_stabilisation_cut_plus);
  EXPECT_NEAR(e.pressure_stabilisation_total(), exact_s, 1e-12 * exact_s);
  EXPECT_GT(e.pressure_stabilisation_cut_minus, 0.0);
  EXPECT_GT(e.pressure_stabilisation_cut_plus, 0.0);
}

TEST(ManufacturedJump, AConstantJumpIsNotStabilisedAcrossTheSurface) {
  const Mesh mesh = unit_square(1.0 / 16);
  const Line line{Point(0.23, 0.0), Point(0.71, 1.0)};
  FluidParams fluid;
  fluid.convection = false;
  FluidSolver solver(mesh, fluid,
                     {{"left", TractionBoundary{}}, {"right", TractionBoundary{}}, {"bottom", TractionBoundary{}},
                      {"top", TractionBoundary{}}});
  solver.assemble_steady();
  const PressureEnrichment enrichment(solver, {line.a, line.b}, false, {});
  Eigen::VectorXd state = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    state[dof::index(v, dof::p)] = line.level(mesh.vertices[v]) > 1e-9 ? 0.0 : 500.0;
  const Eigen::VectorXd jump = Eigen::VectorXd::Constant(enrichment.size(), -500.0);
  const EnergyCorrection correction = enrichment.energy_correction(solver, state, jump);
  const double with_jump = solver.accept(state, 0.0, 0.0, &correction).pressure_stabilisation_total();
  const double continuous = solver.accept(state, 0.0, 0.0).pressure_stabilisation_total();
  std::printf("S of a 500 jump: %.3e enriched, %.3e as a continuous P1 pressure\n", with_jump, continuous);
  EXPECT_LT(with_jump, 1e-20 * continuous + 1e-18);
  EXPECT_GT(continuous, 1e3);
}

// The projected stabilisation on the cut triangles, per side (FluidParams::pressure_stabilisation_form
// = projected): for a pressure linear on each side with a jump across the surface, the projection
// of the uncut triangles' gradients is each side's own gradient at every vertex that touches an
// uncut triangle (the line misses the vertices); the wall vertex (0.6875, 1), whose triangles are
// all cut, takes it from its side's neighbours in the cut triangles. So
// c (grad p_T - xi_s, grad q_T) vanishes piece by piece. Then the continuity and enriched rows of
// the discrete system hold with u = 0 (matrix times state equals the right-hand side, the
// enrichment's included), and the budget's S vanishes, cut triangles included. Tolerance 1e-11 of
// the rows' size (rounding of O(100) terms of size c |grad p| |grad q| |K|). Before the cut
// triangles were projected per side their rows kept c |T| grad p_T . grad phi_a, the size of the
// rows; without the wall vertex's fill, 3.0e-5 against rows of 6.5e-4 (measured). Measured now:
// 6.3e-18 and 4.3e-18, S 8.4e-21 against 0.706 without the enrichment.
TEST(ManufacturedJump, TheProjectedFormVanishesOnLinearPressuresPerSide) {
  const Mesh mesh = unit_square(1.0 / 16);
  const Line line{Point(0.231, 0.0), Point(0.709, 1.0)};  // through no vertex
  FluidSolver solver = projected_stokes_solver(mesh);
  const auto p_minus = [](const Point& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y(); };
  const auto p_plus = [](const Point& x) { return 4.0 - x.x() + 0.5 * x.y(); };
  Eigen::VectorXd state = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Point& x = mesh.vertices[v];
    state[dof::index(v, dof::p)] = line.level(x) > 0 ? p_plus(x) : p_minus(x);
  }
  solver.set_state(state, 0.0);
  solver.exclude_from_pressure_projection(cut_triangle_flags(mesh, {line.a, line.b}, false));
  solver.assemble_steady();  // projects the state's pressure gradient
  const PressureEnrichment enrichment(solver, {line.a, line.b}, false, {});
  ASSERT_GT(enrichment.size(), 0);
  Eigen::VectorXd jump(enrichment.size());
  for (int k = 0; k < enrichment.size(); ++k) {
    const Point& x = mesh.vertices[enrichment.cut().enriched_vertices[k]];
    jump[k] = p_plus(x) - p_minus(x);
  }

  const auto [fluid_residual, enriched_residual] = row_residuals(solver, enrichment, state, jump);
  double worst = 0, size = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    worst = std::max(worst, std::abs(fluid_residual[dof::index(v, dof::p)]));
    size = std::max(size, std::abs(solver.rhs()[dof::index(v, dof::p)]));
  }
  for (const auto& [row, value] : enrichment.fluid_rhs()) size = std::max(size, std::abs(value));
  const double worst_enriched = enriched_residual.lpNorm<Eigen::Infinity>();
  std::printf("continuity rows: max residual %.2e, enriched rows %.2e, rows' size %.2e\n", worst, worst_enriched,
              size);
  ASSERT_GT(size, 0.0);
  EXPECT_LT(worst, 1e-11 * size);
  EXPECT_LT(worst_enriched, 1e-11 * size);

  // The budget's S; its scale: the same state's S without the enrichment's correction (the cut
  // triangles' nodal gradients span the jump there, and the full form acts on them).
  const EnergyCorrection correction = enrichment.energy_correction(solver, state, jump);
  const EnergyBudget e = solver.accept(state, 0.0, 0.0, &correction);
  const double across = solver.accept(state, 0.0, 0.0).pressure_stabilisation_total();
  std::printf("budget S = %.3e (uncut %.3e, cut -/+ %.3e %.3e); without the enrichment %.3e\n",
              e.pressure_stabilisation_total(), e.pressure_stabilisation, e.pressure_stabilisation_cut_minus,
              e.pressure_stabilisation_cut_plus, across);
  EXPECT_GT(across, 0.1);  // 0.706 measured
  EXPECT_LT(std::abs(e.pressure_stabilisation_total()), 1e-11 * across);
  EXPECT_LT(std::abs(e.pressure_stabilisation_cut_minus) + std::abs(e.pressure_stabilisation_cut_plus), 1e-11 * across);
}

// The projected form's equations are the ones its budget counts, for any pressure and jump, also
// where a cut triangle was not left out of the projection (as when the surface has moved into it
// since the mask was made): there the fluid assembled c |K| (xi_K, grad q), which the enrichment's
// right-hand side takes back, and the budget's correction replaces c |K| (grad p - xi_K, grad p).
// Tested with (p, e) itself, the continuity and enriched rows (u = 0: only S and its right-hand
// side are left in them) sum to the budget's S. Tolerance 1e-12 of S (round-off of sums of O(1000)
// terms of either sign). Measured: 0.77707102380345 both, 2e-15 apart; without the right-hand
// side's take-back of c |K| xi_K, or with the correction replacing c |K| |grad p|^2 instead, the
// two differ by 1.7 % (tried).
TEST(ManufacturedJump, TheProjectedFormsEquationsAreItsBudgetForAnyPressure) {
  const Mesh mesh = unit_square(1.0 / 16);
  const Line line{Point(0.231, 0.0), Point(0.709, 1.0)};
  FluidSolver solver = projected_stokes_solver(mesh);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) state[dof::index(v, dof::p)] = unit(random);
  solver.set_state(state, 0.0);
  solver.exclude_from_pressure_projection({});  // no triangle left out: xi_K != 0 on the cut ones
  solver.assemble_steady();
  const PressureEnrichment enrichment(solver, {line.a, line.b}, false, {});
  ASSERT_GT(enrichment.size(), 0);
  Eigen::VectorXd jump(enrichment.size());
  for (int k = 0; k < enrichment.size(); ++k) jump[k] = unit(random);

  const auto [fluid_residual, enriched_residual] = row_residuals(solver, enrichment, state, jump);
  double tested = jump.dot(enriched_residual);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    tested += state[dof::index(v, dof::p)] * fluid_residual[dof::index(v, dof::p)];

  const EnergyCorrection correction = enrichment.energy_correction(solver, state, jump);
  const EnergyBudget e = solver.accept(state, 0.0, 0.0, &correction);
  std::printf("rows tested with (p, e): %.15e; budget S: %.15e (cut -/+ %.3e %.3e)\n", tested,
              e.pressure_stabilisation_total(), e.pressure_stabilisation_cut_minus, e.pressure_stabilisation_cut_plus);
  EXPECT_NEAR(tested, e.pressure_stabilisation_total(), 1e-12 * std::abs(e.pressure_stabilisation_total()));
  EXPECT_GT(std::abs(e.pressure_stabilisation_cut_minus) + std::abs(e.pressure_stabilisation_cut_plus), 0.0);
}
