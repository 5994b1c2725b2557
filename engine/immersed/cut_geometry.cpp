#include "engine/immersed/cut_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

bool inside_polygon(const Point& x, const std::vector<Point>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// Signed distance to a closed polygon (negative inside) at every vertex; vertices farther than
// `margin` from the polygon's bounding box get +-margin (only their sign matters).
std::vector<double> polygon_levels(const Mesh& mesh, const std::vector<Point>& polygon, double margin) {
  Point lo = polygon.front(), hi = polygon.front();
  for (const Point& p : polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<double> d(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Point& x = mesh.vertices[v];
    if (x.x() < lo.x() - margin || x.x() > hi.x() + margin || x.y() < lo.y() - margin || x.y() > hi.y() + margin) {
      d[v] = margin;
      continue;
    }
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < polygon.size(); ++i)
      distance = std::min(distance, distance_to_segment(x, polygon[i], polygon[(i + 1) % polygon.size()]));
    d[v] = inside_polygon(x, polygon) ? -distance : distance;
  }
  return d;
}

}  // namespace

std::vector<SubTriangle> split_triangle(const std::array<Point, 3>& x, const std::array<double, 3>& d) {
  const double whole = 0.5 * cross(x[1] - x[0], x[2] - x[0]);
  std::vector<SubTriangle> pieces;
  for (int side : {0, 1}) {
    const double sign = side == 1 ? 1.0 : -1.0;
    // The triangle clipped to the half-plane sign * d >= 0 (convex, counter-clockwise); vertices
    // with d = 0 belong to both.
    std::array<Point, 4> polygon;
    int count = 0;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3;
      if (sign * d[a] >= 0.0) polygon[count++] = x[a];
      if (d[a] * d[b] < 0.0) polygon[count++] = x[a] + d[a] / (d[a] - d[b]) * (x[b] - x[a]);
    }
    for (int k = 1; k + 1 < count; ++k) {
      SubTriangle t;
      t.x = {polygon[0], polygon[k], polygon[k + 1]};
      t.side = side;
      t.area = 0.5 * cross(t.x[1] - t.x[0], t.x[2] - t.x[0]);
      if (!(t.area > 1e-14 * whole)) continue;
      t.centroid = (t.x[0] + t.x[1] + t.x[2]) / 3.0;
      pieces.push_back(t);
    }
  }
  return pieces;
}

CutMesh cut_mesh(const Mesh& mesh, const std::vector<Point>& surface, bool closed, TipRule rule) {
  std::vector<double> level;
  double scale = 0.0;
  Point origin = surface.front(), tangent = Point::Zero();
  double length = 0.0;
  if (closed) {
    require(surface.size() >= 3, "closed surface vertices", static_cast<double>(surface.size()), "needs at least 3");
    double margin = 0.0;
    for (int t = 0; t < mesh.num_triangles(); ++t) margin = std::max(margin, mesh.diameter(t));
    level = polygon_levels(mesh, surface, 2.0 * margin);
    for (std::size_t i = 0; i < surface.size(); ++i) scale += (surface[(i + 1) % surface.size()] - surface[i]).norm();
  } else {
    require(surface.size() == 2, "open surface vertices", static_cast<double>(surface.size()),
            "the pressure enrichment of an open surface needs one straight segment (hinge, tip)");
    length = (surface[1] - surface[0]).norm();
    require(length > 0.0, "open surface length", length, "must be positive");
    tangent = (surface[1] - surface[0]) / length;
    const Point normal(-tangent.y(), tangent.x());
    level.resize(mesh.num_vertices());
    for (int v = 0; v < mesh.num_vertices(); ++v) level[v] = normal.dot(mesh.vertices[v] - origin);
    scale = length;
  }
  const double snap = 1e-9 * scale;
  for (double& d : level)
    if (std::abs(d) <= snap) d = 0.0;

  CutMesh cut;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::array<double, 3> d{level[tri[0]], level[tri[1]], level[tri[2]]};
    if ((d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0)) continue;
    const std::array<Point, 3> x{mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    if (!closed) {
      // Where the zero set (a chord, an edge or a vertex of the triangle) lies along the segment.
      double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min;
      const auto include = [&](const Point& p) {
        const double s = tangent.dot(p - origin);
        s_min = std::min(s_min, s);
        s_max = std::max(s_max, s);
      };
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3;
        if (d[a] == 0.0) include(x[a]);
        if (d[a] * d[b] < 0.0) include(x[a] + d[a] / (d[a] - d[b]) * (x[b] - x[a]));
      }
      const double tol = 1e-9 * length;
      if (s_max < -tol || s_min > length + tol) continue;  // the line beyond the surface
      if (s_min < -tol || s_max > length + tol) {  // holds an end of the surface
        cut.end_triangles.push_back(t);
        if (rule != TipRule::extended) continue;
      }
    }
    CutElement e;
    e.triangle = t;
    e.level = d;
    for (int a = 0; a < 3; ++a) e.vertex_side[a] = d[a] > 0.0 ? 1 : 0;
    e.pieces = split_triangle(x, d);
    cut.elements.push_back(std::move(e));
  }

  // Enriched vertices: the support of (H - H_a) phi_a must have positive area.
  std::vector<double> support(mesh.num_vertices(), 0.0), total(mesh.num_vertices(), 0.0);
  for (const CutElement& e : cut.elements)
    for (int a = 0; a < 3; ++a) {
      const int v = mesh.triangles[e.triangle][a];
      total[v] += mesh.area(e.triangle);
      for (const SubTriangle& piece : e.pieces)
        if (piece.side != e.vertex_side[a]) support[v] += piece.area;
    }
  std::vector<char> excluded(mesh.num_vertices(), 0);
  if (rule == TipRule::crack)
    for (int t : cut.end_triangles)
      for (int v : mesh.triangles[t]) excluded[v] = 1;
  cut.enriched_index.assign(mesh.num_vertices(), -1);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (total[v] > 0.0 && support[v] > 1e-12 * total[v] && !excluded[v]) {
      cut.enriched_index[v] = cut.size();
      cut.enriched_vertices.push_back(v);
    }
  return cut;
}

std::vector<char> cut_triangle_flags(const Mesh& mesh, const std::vector<Point>& surface, bool closed) {
  const CutMesh cut = cut_mesh(mesh, surface, closed, TipRule::extended);
  std::vector<char> flags(mesh.num_triangles(), 0);
  for (const CutElement& e : cut.elements) flags[e.triangle] = 1;
  for (int t : cut.end_triangles) flags[t] = 1;
  return flags;
}

}  // namespace engine
