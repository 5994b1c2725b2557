#include "engine/probes/line_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/errors.hpp"
#include "engine/fem/dof_layout.hpp"
#include "engine/fem/p1_triangle.hpp"

namespace engine {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// A point of the section with the P1 fields there.
struct SectionNode {
  double y = 0.0;
  double ux = 0.0, uy = 0.0, p = 0.0;
};

SectionNode vertex_node(const Mesh& mesh, const Eigen::VectorXd& state, int v) {
  return {mesh.vertices[v].y(), state[dof::index(v, dof::ux)], state[dof::index(v, dof::uy)],
          state[dof::index(v, dof::p)]};
}

// Whether the open segment between abscissae a and b strictly crosses x.
bool strictly_crosses(double a, double b, double x) { return (a < x && x < b) || (b < x && x < a); }

// The crossing of x = const with the edge (v, w), which strictly crosses it. The end points are
// taken in index order so that the two triangles sharing the edge compute the same node bitwise.
SectionNode edge_crossing(const Mesh& mesh, const Eigen::VectorXd& state, int v, int w, double x) {
  const int from = std::min(v, w), to = std::max(v, w);
  const SectionNode a = vertex_node(mesh, state, from), b = vertex_node(mesh, state, to);
  const double s =
      (x - mesh.vertices[from].x()) / (mesh.vertices[to].x() - mesh.vertices[from].x());
  return {a.y + s * (b.y - a.y), a.ux + s * (b.ux - a.ux), a.uy + s * (b.uy - a.uy),
          a.p + s * (b.p - a.p)};
}

// Adds the integrals over the piece [bottom.y, top.y], on which the fields are linear in y:
// trapezoid for the linear integrands, Simpson for the quadratic ones, 2-point Gauss for the
// cubic kinetic-energy flux, all exact.
void add_piece(const SectionNode& bottom, const SectionNode& top, SectionIntegrals& sums) {
  const double length = top.y - bottom.y;
  const auto at = [&](double s) {
    return SectionNode{bottom.y + s * length, bottom.ux + s * (top.ux - bottom.ux),
                       bottom.uy + s * (top.uy - bottom.uy), bottom.p + s * (top.p - bottom.p)};
  };
  const SectionNode middle = at(0.5);
  sums.width += length;
  sums.flow_rate += 0.5 * length * (bottom.ux + top.ux);
  sums.pressure_integral += 0.5 * length * (bottom.p + top.p);
  sums.momentum_flux +=
      length / 6.0 * (bottom.ux * bottom.ux + 4.0 * middle.ux * middle.ux + top.ux * top.ux);
  sums.pressure_work +=
      length / 6.0 * (bottom.p * bottom.ux + 4.0 * middle.p * middle.ux + top.p * top.ux);
  const double offset = 0.5 / std::sqrt(3.0);
  for (const double s : {0.5 - offset, 0.5 + offset}) {
    const SectionNode node = at(s);
    sums.kinetic_energy_flux +=
        0.5 * length * 0.5 * (node.ux * node.ux + node.uy * node.uy) * node.ux;
  }
}

// int (2 D(u) e_x) . u dy over one piece: D(u) is constant on the triangle, u linear along it.
double strain_work_piece(const Mesh& mesh, const Eigen::VectorXd& state, int t, const SectionNode& bottom,
                         const SectionNode& top) {
  const P1Triangle k = P1Triangle::of(mesh, t);
  Eigen::Matrix2d grad = Eigen::Matrix2d::Zero();  // grad(i, j) = d u_i / d x_j
  for (int a = 0; a < 3; ++a) {
    const int v = mesh.triangles[t][a];
    grad.row(0) += state[dof::index(v, dof::ux)] * k.gradient[a].transpose();
    grad.row(1) += state[dof::index(v, dof::uy)] * k.gradient[a].transpose();
  }
  const double mean_ux = 0.5 * (bottom.ux + top.ux), mean_uy = 0.5 * (bottom.uy + top.uy);
  return (top.y - bottom.y) * (2.0 * grad(0, 0) * mean_ux + (grad(0, 1) + grad(1, 0)) * mean_uy);
}

}  // namespace

int FieldProbe::XBuckets::bucket(double x) const {
  const double index = std::floor((x - lower) / width);
  return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
}

FieldProbe::XBuckets FieldProbe::build_buckets(const std::vector<std::array<double, 2>>& ranges,
                                               double lower, double upper) {
  XBuckets buckets;
  const int num_items = static_cast<int>(ranges.size());
  // About sqrt(items) buckets: a vertical line crosses about sqrt(triangles) of a 2D mesh.
  buckets.count = std::max(1, static_cast<int>(std::round(std::sqrt(num_items))));
  buckets.lower = lower;
  buckets.width = upper > lower ? (upper - lower) / buckets.count : 1.0;
  // The bucket index is monotone in x, so an item holding x is registered in x's bucket.
  std::vector<int> counts(buckets.count, 0);
  for (const auto& range : ranges) {
    for (int b = buckets.bucket(range[0]); b <= buckets.bucket(range[1]); ++b) ++counts[b];
  }
  buckets.start.assign(buckets.count + 1, 0);
  for (int b = 0; b < buckets.count; ++b) buckets.start[b + 1] = buckets.start[b] + counts[b];
  buckets.items.resize(buckets.start.back());
  std::vector<int> next(buckets.start.begin(), buckets.start.end() - 1);
  for (int item = 0; item < num_items; ++item) {
    for (int b = buckets.bucket(ranges[item][0]); b <= buckets.bucket(ranges[item][1]); ++b) {
      buckets.items[next[b]++] = item;
    }
  }
  return buckets;
}

FieldProbe::FieldProbe(const Mesh& mesh) : mesh_(mesh), locator_(mesh) {
  const auto x_range = [&](auto begin, auto end) {
    std::array<double, 2> range{std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
    for (auto it = begin; it != end; ++it) {
      range[0] = std::min(range[0], mesh.vertices[*it].x());
      range[1] = std::max(range[1], mesh.vertices[*it].x());
    }
    return range;
  };
  std::vector<std::array<double, 2>> triangle_ranges, edge_ranges;
  for (const auto& triangle : mesh.triangles) {
    triangle_ranges.push_back(x_range(triangle.begin(), triangle.end()));
  }
  for (const auto& edge : mesh.boundary_edges)
    edge_ranges.push_back(x_range(edge.v.begin(), edge.v.end()));
  if (!triangle_ranges.empty()) {
    lower_x_ = std::numeric_limits<double>::infinity();
    upper_x_ = -std::numeric_limits<double>::infinity();
    for (const auto& range : triangle_ranges) {
      lower_x_ = std::min(lower_x_, range[0]);
      upper_x_ = std::max(upper_x_, range[1]);
    }
  }
  triangle_buckets_ = build_buckets(triangle_ranges, lower_x_, upper_x_);
  boundary_buckets_ = build_buckets(edge_ranges, lower_x_, upper_x_);
}

void FieldProbe::check_state(const Eigen::VectorXd& state) const {
  const long expected = static_cast<long>(dof::per_vertex) * mesh_.num_vertices();
  if (state.size() != expected) {
    throw InvalidInput("probe state size", std::to_string(state.size()),
                       "must be 3 x " + std::to_string(mesh_.num_vertices()) +
                           " vertices = " + std::to_string(expected));
  }
}

ProbeSamples FieldProbe::sample_points(const Eigen::VectorXd& state,
                                       const std::vector<Point>& points) const {
  check_state(state);
  ProbeSamples samples;
  samples.points = points;
  const std::size_t count = points.size();
  samples.ux.assign(count, not_a_number);
  samples.uy.assign(count, not_a_number);
  samples.p.assign(count, not_a_number);
  samples.inside.assign(count, 0);
  for (std::size_t k = 0; k < count; ++k) {
    const auto location = locator_.locate(points[k]);
    if (!location) continue;
    double ux = 0.0, uy = 0.0, p = 0.0;
    for (int corner = 0; corner < 3; ++corner) {
      const int v = mesh_.triangles[location->triangle][corner];
      const double weight = location->barycentric[corner];
      ux += weight * state[dof::index(v, dof::ux)];
      uy += weight * state[dof::index(v, dof::uy)];
      p += weight * state[dof::index(v, dof::p)];
    }
    samples.ux[k] = ux;
    samples.uy[k] = uy;
    samples.p[k] = p;
    samples.inside[k] = 1;
  }
  return samples;
}

std::array<double, 2> FieldProbe::section_ends(double x) const {
  const std::string range =
      "outside the mesh (x in [" + to_text(lower_x_) + ", " + to_text(upper_x_) + "])";
  require(std::isfinite(x) && x >= lower_x_ && x <= upper_x_, "section x", x, range);
  double lower = std::numeric_limits<double>::infinity();
  double upper = -std::numeric_limits<double>::infinity();
  const auto include = [&](double y) {
    lower = std::min(lower, y);
    upper = std::max(upper, y);
  };
  const int b = boundary_buckets_.bucket(x);
  for (int k = boundary_buckets_.start[b]; k < boundary_buckets_.start[b + 1]; ++k) {
    const auto& edge = mesh_.boundary_edges[boundary_buckets_.items[k]];
    const Point& first = mesh_.vertices[edge.v[0]];
    const Point& second = mesh_.vertices[edge.v[1]];
    if (first.x() == x) include(first.y());
    if (second.x() == x) include(second.y());
    if (strictly_crosses(first.x(), second.x(), x)) {
      const int from = std::min(edge.v[0], edge.v[1]), to = std::max(edge.v[0], edge.v[1]);
      const Point& a = mesh_.vertices[from];
      const Point& c = mesh_.vertices[to];
      include(a.y() + (x - a.x()) / (c.x() - a.x()) * (c.y() - a.y()));
    }
  }
  // No crossing, or a single touching vertex: the line misses the mesh.
  require(upper > lower, "section x", x, range);
  return {lower, upper};
}

SectionSample FieldProbe::sample_section(const Eigen::VectorXd& state, double x, int n) const {
  check_state(state);
  require(n >= 2, "section n", n, "must be at least 2 (the two ends of the section)");
  const auto [lower, upper] = section_ends(x);
  std::vector<Point> points(n);
  for (int k = 0; k < n; ++k) {
    // The last point is the upper end exactly, not lower + (upper - lower) rounded.
    const double y = k == n - 1 ? upper : lower + (upper - lower) * k / (n - 1);
    points[k] = Point(x, y);
  }
  ProbeSamples samples = sample_points(state, points);
  SectionSample section;
  section.x = x;
  section.lower = lower;
  section.upper = upper;
  section.y.resize(n);
  for (int k = 0; k < n; ++k) section.y[k] = points[k].y();
  section.ux = std::move(samples.ux);
  section.uy = std::move(samples.uy);
  section.p = std::move(samples.p);
  section.inside = std::move(samples.inside);
  return section;
}

SectionExtent FieldProbe::section_extent(double x) const {
  const auto [lower, upper] = section_ends(x);
  SectionExtent e{lower, upper, std::numeric_limits<double>::infinity()};
  const int b = triangle_buckets_.bucket(x);
  for (int k = triangle_buckets_.start[b]; k < triangle_buckets_.start[b + 1]; ++k) {
    const int t = triangle_buckets_.items[k];
    const auto& v = mesh_.triangles[t];
    const double x0 = std::min({mesh_.vertices[v[0]].x(), mesh_.vertices[v[1]].x(), mesh_.vertices[v[2]].x()});
    const double x1 = std::max({mesh_.vertices[v[0]].x(), mesh_.vertices[v[1]].x(), mesh_.vertices[v[2]].x()});
    if (x0 <= x && x <= x1) e.smallest_cell = std::min(e.smallest_cell, mesh_.cell_size(t));
  }
  return e;
}

SectionIntegrals FieldProbe::integrate_section(const Eigen::VectorXd& state, double x) const {
  check_state(state);
  section_ends(x);  // validates x
  SectionIntegrals sums;
  // Mesh edges lying on the line are shared by the triangles on both sides (or belong to one
  // boundary triangle): the fields on them depend on their end points only, so each is
  // integrated once, by the first triangle met.
  std::vector<std::array<int, 2>> edges_on_line;
  // The velocity gradient jumps across a mesh edge on the line: its strain work is the mean of
  // the triangles on both sides (one side on the boundary).
  std::vector<std::pair<double, int>> edge_strain_work;  // sum and count, parallel to edges_on_line
  const int b = triangle_buckets_.bucket(x);
  for (int k = triangle_buckets_.start[b]; k < triangle_buckets_.start[b + 1]; ++k) {
    const auto& triangle = mesh_.triangles[triangle_buckets_.items[k]];
    SectionNode nodes[3];
    int num_nodes = 0;
    std::array<int, 2> on_line{};
    int num_on_line = 0;
    for (int corner = 0; corner < 3 && num_nodes < 3; ++corner) {
      const int v = triangle[corner], w = triangle[(corner + 1) % 3];
      if (mesh_.vertices[v].x() == x) {
        nodes[num_nodes++] = vertex_node(mesh_, state, v);
        if (num_on_line < 2) on_line[num_on_line] = v;
        ++num_on_line;
      } else if (strictly_crosses(mesh_.vertices[v].x(), mesh_.vertices[w].x(), x)) {
        nodes[num_nodes++] = edge_crossing(mesh_, state, v, w, x);
      }
    }
    if (num_nodes < 2) continue;  // missed, or touched at one vertex
    const auto [bottom, top] =
        std::minmax_element(nodes, nodes + num_nodes,
                            [](const SectionNode& a, const SectionNode& c) { return a.y < c.y; });
    const int t = triangle_buckets_.items[k];
    const double strain_work = strain_work_piece(mesh_, state, t, *bottom, *top);
    if (num_on_line == 2) {
      const std::array<int, 2> key{std::min(on_line[0], on_line[1]),
                                   std::max(on_line[0], on_line[1])};
      const auto found = std::find(edges_on_line.begin(), edges_on_line.end(), key);
      if (found != edges_on_line.end()) {
        auto& [sum, count] = edge_strain_work[found - edges_on_line.begin()];
        sum += strain_work;
        ++count;
        continue;
      }
      edges_on_line.push_back(key);
      edge_strain_work.emplace_back(strain_work, 1);
      add_piece(*bottom, *top, sums);
      continue;
    }
    add_piece(*bottom, *top, sums);
    sums.strain_work += strain_work;
  }
  for (const auto& [sum, count] : edge_strain_work) sums.strain_work += sum / count;
  sums.mean_pressure = sums.pressure_integral / sums.width;
  return sums;
}

}  // namespace engine
