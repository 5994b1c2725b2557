// FieldProbe on structured meshes with hand-made P1 states: point samples, sections, and the
// exact section integrals. No solver: the fields are known, so every expectation is a closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "engine/common/errors.hpp"
#include "engine/fem/dof_layout.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/probes/line_probe.hpp"

namespace engine {
namespace {

// Rounding tolerance for O(1-10) values built from a few tens of O(1) operations.
constexpr double exact = 1e-12;

// Linear fields u_x = a + b x + c y, u_y, p of the same form: in the P1 space, so their
// interpolant is themselves and every sample and integral must be exact to rounding.
struct Linear {
  double a, b, c;
  double operator()(double x, double y) const { return a + b * x + c * y; }
};
const Linear linear_ux{0.7, 0.3, -1.1}, linear_uy{-0.4, 0.2, 0.9}, linear_p{120.0, -15.0, 4.0};

Eigen::VectorXd nodal_state(const Mesh& mesh, const std::function<double(double, double)>& ux,
                            const std::function<double(double, double)>& uy,
                            const std::function<double(double, double)>& p) {
  Eigen::VectorXd state(dof::per_vertex * mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double x = mesh.vertices[v].x(), y = mesh.vertices[v].y();
    state[dof::index(v, dof::ux)] = ux(x, y);
    state[dof::index(v, dof::uy)] = uy(x, y);
    state[dof::index(v, dof::p)] = p(x, y);
  }
  return state;
}

Eigen::VectorXd linear_state(const Mesh& mesh) {
  return nodal_state(mesh, linear_ux, linear_uy, linear_p);
}

// Polynomials in y, coefficients from degree 0: closed-form integrals of the linear fields.
using Polynomial = std::vector<double>;
Polynomial in_y(const Linear& f, double x) { return {f.a + f.b * x, f.c}; }
Polynomial operator*(const Polynomial& f, const Polynomial& g) {
  Polynomial product(f.size() + g.size() - 1, 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (std::size_t j = 0; j < g.size(); ++j) product[i + j] += f[i] * g[j];
  }
  return product;
}
Polynomial operator+(Polynomial f, const Polynomial& g) {
  f.resize(std::max(f.size(), g.size()), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) f[i] += g[i];
  return f;
}
double integral(const Polynomial& f, double lower, double upper) {
  double sum = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum += f[i] * (std::pow(upper, i + 1) - std::pow(lower, i + 1)) / static_cast<double>(i + 1);
  }
  return sum;
}

// Every integral of the linear fields on the section [lower, upper] at x.
void expect_linear_integrals(const SectionIntegrals& sums, double x, double lower, double upper) {
  const Polynomial ux = in_y(linear_ux, x), uy = in_y(linear_uy, x), p = in_y(linear_p, x);
  EXPECT_NEAR(sums.width, upper - lower, exact);
  EXPECT_NEAR(sums.flow_rate, integral(ux, lower, upper), exact);
  // 1e-9 for the pressure terms: p ~ 100 and p u_x ~ 300, the same relative rounding.
  EXPECT_NEAR(sums.pressure_integral, integral(p, lower, upper), 1e3 * exact);
  EXPECT_NEAR(sums.mean_pressure, integral(p, lower, upper) / (upper - lower), 1e3 * exact);
  EXPECT_NEAR(sums.momentum_flux, integral(ux * ux, lower, upper), exact);
  EXPECT_NEAR(sums.pressure_work, integral(p * ux, lower, upper), 1e3 * exact);
  const Polynomial half_speed_squared = Polynomial{0.5} * (ux * ux + uy * uy);
  EXPECT_NEAR(sums.kinetic_energy_flux, integral(half_speed_squared * ux, lower, upper), exact);
  // (2 D(u) e_x) . u = 2 du_x/dx u_x + (du_x/dy + du_y/dx) u_y, the gradient being constant.
  const Polynomial strain = Polynomial{2.0 * linear_ux.b} * ux + Polynomial{linear_ux.c + linear_uy.b} * uy;
  EXPECT_NEAR(sums.strain_work, integral(strain, lower, upper), exact);
}

// [0, 2] x [0, 1] with spacing h.
Mesh rectangle_mesh(double h, DiagonalPattern pattern = DiagonalPattern::alternating) {
  RectangleMeshParams params;
  params.x1 = 2.0;
  params.h = h;
  params.pattern = pattern;
  return make_rectangle(params);
}

Mesh sinus_channel_mesh(double h) {
  ChannelMeshParams params;
  params.h = h;
  params.wall_profile = sinus_wall();
  return make_half_channel(params);
}

// Wall height of the mesh at x from the wall-tagged edges: the polygon through the wall vertices.
double polygon_wall(const Mesh& mesh, double x) {
  for (const auto& edge : mesh.boundary_edges) {
    if (edge.tag != mesh.tag("wall")) continue;
    const Point& right = mesh.vertices[edge.v[0]];
    const Point& left = mesh.vertices[edge.v[1]];
    if (x >= left.x() && x <= right.x()) {
      return left.y() + (right.y() - left.y()) * (x - left.x()) / (right.x() - left.x());
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The abscissa of the mesh column nearest to x (exactly a vertex x), and whether the mesh has a
// vertical edge there, so the tests really exercise edges lying on the section.
double column_near(const Mesh& mesh, double x) {
  double best = mesh.vertices[0].x();
  for (const Point& vertex : mesh.vertices) {
    if (std::abs(vertex.x() - x) < std::abs(best - x)) best = vertex.x();
  }
  return best;
}
bool has_vertical_edge_at(const Mesh& mesh, double x) {
  for (const auto& triangle : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.vertices[triangle[k]].x() == x && mesh.vertices[triangle[(k + 1) % 3]].x() == x) {
        return true;
      }
    }
  }
  return false;
}

TEST(FieldProbe, LinearFieldsAreReproducedAtRandomPoints) {
  for (const Mesh& mesh : {rectangle_mesh(0.05), sinus_channel_mesh(1.0 / 16.0)}) {
    const FieldProbe probe(mesh);
    const Eigen::VectorXd state = linear_state(mesh);
    std::mt19937 generator(20240611);
    // y <= 1 lies inside both meshes (the sinus wall vertices are all at y >= 1).
    std::uniform_real_distribution<double> x(0.0, mesh.vertices.back().x()), y(0.0, 1.0);
    std::vector<Point> points;
    for (int k = 0; k < 2000; ++k) points.emplace_back(x(generator), y(generator));
    for (const Point& vertex : mesh.vertices) points.push_back(vertex);
    const ProbeSamples samples = probe.sample_points(state, points);
    ASSERT_EQ(samples.points.size(), points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Point& p = points[k];
      ASSERT_EQ(samples.inside[k], 1) << p.transpose();
      // 1e-12 (values O(1)), 1e-10 for the pressure of O(100).
      EXPECT_NEAR(samples.ux[k], linear_ux(p.x(), p.y()), exact);
      EXPECT_NEAR(samples.uy[k], linear_uy(p.x(), p.y()), exact);
      EXPECT_NEAR(samples.p[k], linear_p(p.x(), p.y()), 1e2 * exact);
    }
  }
}

TEST(FieldProbe, PointsOutsideAreFlaggedWithNaN) {
  const Mesh mesh = sinus_channel_mesh(1.0 / 16.0);
  const FieldProbe probe(mesh);
  // Left of the inlet, right of the outlet, above the flat wall, above the sinus, below the
  // axis, far away, NaN; and one point inside (the sinus bulges to 1.35 at x = 2.8).
  const std::vector<Point> points = {Point(-0.1, 0.5),         Point(6.1, 0.5),   Point(1.0, 1.01),
                                     Point(2.8, 1.36),         Point(3.0, -0.01), Point(50.0, 50.0),
                                     Point(std::nan(""), 0.5), Point(2.8, 1.3)};
  const ProbeSamples samples = probe.sample_points(linear_state(mesh), points);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    EXPECT_EQ(samples.inside[k], 0) << points[k].transpose();
    EXPECT_TRUE(std::isnan(samples.ux[k]));
    EXPECT_TRUE(std::isnan(samples.uy[k]));
    EXPECT_TRUE(std::isnan(samples.p[k]));
  }
  EXPECT_EQ(samples.inside.back(), 1);
  EXPECT_NEAR(samples.ux.back(), linear_ux(2.8, 1.3), exact);
}

TEST(FieldProbe, SectionsOfLinearFieldsAreExact) {
  const Mesh mesh = sinus_channel_mesh(1.0 / 16.0);
  const FieldProbe probe(mesh);
  const Eigen::VectorXd state = linear_state(mesh);
  // In the flat part, in the sinus off and on a column, and on the inlet and outlet.
  for (const double x : {1.0 + 1.0 / 3.0, 2.7123, column_near(mesh, 2.8), 0.0, 6.0}) {
    const SectionSample section = probe.sample_section(state, x, 17);
    EXPECT_EQ(section.x, x);
    EXPECT_EQ(section.lower, 0.0);  // the axis
    // The upper end is on the polygonal wall of the mesh (below the curve between nodes).
    EXPECT_NEAR(section.upper, polygon_wall(mesh, x), exact) << x;
    ASSERT_EQ(section.y.size(), 17u);
    EXPECT_EQ(section.y.front(), section.lower);
    EXPECT_EQ(section.y.back(), section.upper);
    for (std::size_t k = 0; k < section.y.size(); ++k) {
      ASSERT_EQ(section.inside[k], 1) << x << " " << section.y[k];
      EXPECT_NEAR(section.y[k], section.upper * k / 16.0, exact);
      EXPECT_NEAR(section.ux[k], linear_ux(x, section.y[k]), exact);
      EXPECT_NEAR(section.uy[k], linear_uy(x, section.y[k]), exact);
      EXPECT_NEAR(section.p[k], linear_p(x, section.y[k]), 1e2 * exact);
    }
  }
}

TEST(FieldProbe, IntegralsOfLinearFieldsOnARectangleOnAndOffMeshColumns) {
  for (const DiagonalPattern pattern : {DiagonalPattern::alternating, DiagonalPattern::right}) {
    const Mesh mesh = rectangle_mesh(0.1, pattern);
    const FieldProbe probe(mesh);
    const Eigen::VectorXd state = linear_state(mesh);
    const double column = column_near(mesh, 0.7);
    ASSERT_TRUE(has_vertical_edge_at(mesh, column));
    // A column (vertical edges, counted once), between columns, and the two ends of the mesh
    // (vertical boundary edges with triangles on one side only).
    for (const double x : {column, 0.7 + 0.0123, 0.0, 2.0}) {
      SCOPED_TRACE("x = " + std::to_string(x));
      expect_linear_integrals(probe.integrate_section(state, x), x, 0.0, 1.0);
    }
  }
}

TEST(FieldProbe, IntegralsOfLinearFieldsOnTheSinusChannel) {
  const double h = 1.0 / 32.0;
  const Mesh mesh = sinus_channel_mesh(h);
  const FieldProbe probe(mesh);
  const Eigen::VectorXd state = linear_state(mesh);
  const auto wall = sinus_wall();
  const double column = column_near(mesh, 2.6);
  ASSERT_TRUE(has_vertical_edge_at(mesh, column));
  for (const double x : {2.6123, column, 2.0 + 0.8 + h / 3.0, 4.5, 6.0}) {
    SCOPED_TRACE("x = " + std::to_string(x));
    const double height = polygon_wall(mesh, x);
    const auto sums = probe.integrate_section(state, x);
    expect_linear_integrals(sums, x, 0.0, height);
    // The section height is the wall interpolated on the mesh, within the chord error
    // h_x^2 / 8 max|y_wall''| (<= 2 a (pi / l_s)^2 = 2.7, h_x <= h) of the curve.
    EXPECT_NEAR(sums.width, wall(x), h * h / 8.0 * 2.7);
  }
}

TEST(FieldProbe, FlowRateOfAQuadraticProfileIsTheIntegralOfItsInterpolant) {
  // u_x = 1 - y^2 on [0, 2] x [0, 1]: the exact profile integrates to 2/3, but the probe
  // integrates the P1 field the solver holds, i.e. the interpolant. Every column of the
  // rectangle has the same nodes y_j and the field depends on y only, so along any vertical line
  // the interpolant is the 1D piecewise-linear interpolant through (y_j, 1 - y_j^2): its
  // integral is the trapezoid sum, 2/3 - h^2/6 on a uniform grid (the chords lie below the
  // concave profile: 1.7e-3 below 2/3, far above the 1e-12 rounding tolerance), and its powers
  // integrate piece by piece in closed form. Off a column the section crosses the diagonals:
  // those breaks must not change the result.
  const double h = 0.1;
  const Mesh mesh = rectangle_mesh(h);
  const FieldProbe probe(mesh);
  const auto profile = [](double, double y) { return 1.0 - y * y; };
  const auto zero = [](double, double) { return 0.0; };
  const Eigen::VectorXd state = nodal_state(mesh, profile, zero, zero);
  std::vector<double> nodes;
  for (const Point& vertex : mesh.vertices) {
    if (vertex.x() == 0.0) nodes.push_back(vertex.y());
  }
  std::sort(nodes.begin(), nodes.end());
  double trapezoid = 0.0, square = 0.0, half_cube = 0.0;
  for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
    const double length = nodes[j + 1] - nodes[j];
    const double f0 = profile(0.0, nodes[j]), f1 = profile(0.0, nodes[j + 1]);
    trapezoid += 0.5 * length * (f0 + f1);
    square += length / 3.0 * (f0 * f0 + f0 * f1 + f1 * f1);
    half_cube += length / 8.0 * (f0 + f1) * (f0 * f0 + f1 * f1);  // int (f^3 / 2) of a linear f
  }
  EXPECT_NEAR(trapezoid, 2.0 / 3.0 - h * h / 6.0, exact);  // the grid is uniform with h = 0.1
  for (const double x : {column_near(mesh, 1.0), 1.0 + 0.037, 0.0, 2.0}) {
    SCOPED_TRACE("x = " + std::to_string(x));
    const auto sums = probe.integrate_section(state, x);
    EXPECT_NEAR(sums.flow_rate, trapezoid, exact);          // the interpolant's integral, exactly
    EXPECT_GT(std::abs(sums.flow_rate - 2.0 / 3.0), 1e-3);  // not the quadratic's
    EXPECT_NEAR(sums.momentum_flux, square, exact);
    EXPECT_NEAR(sums.kinetic_energy_flux, half_cube, exact);  // u_y = 0: int u_x^3 / 2
  }
}

TEST(FieldProbe, BadInputThrowsNamingTheParameter) {
  const Mesh mesh = sinus_channel_mesh(1.0 / 8.0);
  const FieldProbe probe(mesh);
  const Eigen::VectorXd state = linear_state(mesh);
  for (const double x : {-0.01, 6.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      probe.integrate_section(state, x);
      ADD_FAILURE() << "integrate_section accepted x = " << x;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.parameter(), "section x");
      EXPECT_NE(std::string(error.what()).find("outside the mesh"), std::string::npos)
          << error.what();
    }
    try {
      probe.sample_section(state, x, 5);
      ADD_FAILURE() << "sample_section accepted x = " << x;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.parameter(), "section x");
    }
  }
  EXPECT_THROW(probe.sample_section(state, 3.0, 1), InvalidInput);
  const Eigen::VectorXd short_state = Eigen::VectorXd::Zero(state.size() - 1);
  EXPECT_THROW(probe.sample_points(short_state, {Point(1.0, 0.5)}), InvalidInput);
  EXPECT_THROW(probe.integrate_section(short_state, 1.0), InvalidInput);
}

}  // namespace
}  // namespace engine
