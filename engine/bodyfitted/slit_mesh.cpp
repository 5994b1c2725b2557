#include "engine/bodyfitted/slit_mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>

#include "engine/common/errors.hpp"
#include "engine/mesh/gmsh_session.hpp"

namespace engine::bodyfitted {

namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// size = base (r/R)^g inside R, floored where it would reach half the distance
// r (a fan of elements about as large as their distance to the point), base +
// growth (r - R) outside.
double graded(double r, double base, double radius, double grading, double growth) {
  if (r >= radius) return base + growth * (r - radius);
  // base (r*/R)^g = r*/2  ->  r* = (2 base R^-g)^(1/(1-g))
  const double r_floor = std::pow(2.0 * base * std::pow(radius, -grading), 1.0 / (1.0 - grading));
  const double rr = std::max(r, r_floor);
  return base * std::pow(rr / radius, grading);
}

void check_params(const SlitMeshParams& q) {
  auto positive = [](const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v)) throw InvalidInput(name, std::to_string(v), "must be positive");
  };
  positive("bodyfitted.length", q.length);
  positive("bodyfitted.height", q.height);
  positive("bodyfitted.h", q.h);
  positive("bodyfitted.tip_radius", q.tip_radius);
  positive("bodyfitted.hinge_radius", q.hinge_radius);
  positive("bodyfitted.corner_radius", q.corner_radius);
  if (q.far_factor < 1) throw InvalidInput("bodyfitted.far_factor", std::to_string(q.far_factor), "must be >= 1");
  if (!(q.grading > 0 && q.grading < 1))
    throw InvalidInput("bodyfitted.grading", std::to_string(q.grading), "must be in (0, 1)");
  if (q.h > q.height / 4) throw InvalidInput("bodyfitted.h", std::to_string(q.h), "must be at most height/4");
  if (!q.leaflet) return;
  positive("bodyfitted.leaflet_length", q.leaflet_length);
  if (!(q.theta_deg > 0 && q.theta_deg <= 90))
    throw InvalidInput("bodyfitted.theta_deg", std::to_string(q.theta_deg), "must be in (0, 90]");
  const double th = q.theta_deg * std::numbers::pi / 180;
  const Point tip(q.hinge_x + q.leaflet_length * std::cos(th), q.height - q.leaflet_length * std::sin(th));
  if (!(q.hinge_x > 0 && tip.x() < q.length && tip.y() > 0 && q.hinge_x < q.length))
    throw InvalidInput("bodyfitted.leaflet_length", std::to_string(q.leaflet_length),
                       "the leaflet must lie strictly inside the channel");
}

}  // namespace

int SlitMesh::tag(const std::string& name) const {
  for (std::size_t i = 0; i < tag_names.size(); ++i)
    if (tag_names[i] == name) return static_cast<int>(i);
  throw InvalidInput("boundary tag", name, "not a tag of the slit mesh");
}

double SlitMesh::area(int t) const {
  const auto& k = triangles[t];
  return 0.5 * cross(nodes[k[1]] - nodes[k[0]], nodes[k[2]] - nodes[k[0]]);
}

Mesh SlitMesh::p1() const {
  Mesh m;
  m.vertices.assign(nodes.begin(), nodes.begin() + num_vertices);
  for (const auto& t : triangles) m.triangles.push_back({t[0], t[1], t[2]});
  for (const auto& e : edges) m.boundary_edges.push_back({{e.n[0], e.n[1]}, e.tag});
  m.tag_names = tag_names;
  return m;
}

SlitMesh make_slit_mesh(const SlitMeshParams& q) {
  check_params(q);
  const double th = q.theta_deg * std::numbers::pi / 180;
  const Point hinge(q.hinge_x, q.height);
  const Point dir(std::cos(th), -std::sin(th));
  const Point tip = hinge + q.leaflet_length * dir;
  const double far = q.far_factor * q.h;
  const Point corner_in(0.0, q.height), corner_out(q.length, q.height);

  auto size_at = [&](double x, double y) {
    const Point p(x, y);
    double s = far;
    s = std::min(s, graded((p - corner_in).norm(), far, q.corner_radius, q.grading, 1.0));
    s = std::min(s, graded((p - corner_out).norm(), far, q.corner_radius, q.grading, 1.0));
    if (q.leaflet) {
      s = std::min(s, q.h + q.growth * distance_to_segment(p, hinge, tip));
      s = std::min(s, graded((p - tip).norm(), q.h, q.tip_radius, q.grading, q.growth));
      s = std::min(s, graded((p - hinge).norm(), q.h, q.hinge_radius, q.grading, q.growth));
    }
    return s;
  };

  SlitMesh out;
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  std::vector<std::size_t> tri_tags, tri_nodes, line_tags, line_nodes;
  std::unordered_map<std::size_t, int> index;
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> tris;
  std::string flat;
  auto vertex_of = [&](std::size_t tag) {
    const auto it = index.find(tag);
    if (it == index.end()) throw MeshError("a Gmsh element refers to a node of no triangle");
    return it->second;
  };
  // Gmsh's point perturbation (Mesh.RandomFactor, default 1e-9 of the domain)
  // is not small against the tip elements (2e-6 at h = 1/128): it left flat
  // triangles on the leaflet at h = 1/128. Too small a one (1e-12, 1e-13) made
  // Gmsh's initial Delaunay throw through a noexcept frame (the process
  // terminates), so only 1e-10, then 1e-11 and 1e-9, are tried.
  for (double random_factor : {1e-10, 1e-11, 1e-9}) {
    node_tags.clear();
    coords.clear();
    parametric.clear();
    tri_tags.clear();
    tri_nodes.clear();
    line_tags.clear();
    line_nodes.clear();
    index.clear();
    vertices.clear();
    tris.clear();
    flat.clear();
    {
      GmshSession session;
      gmsh::model::add("slit");
      namespace geo = gmsh::model::geo;
      const int a0 = geo::addPoint(0, 0, 0), a1 = geo::addPoint(q.length, 0, 0);
      const int w0 = geo::addPoint(q.length, q.height, 0), w1 = geo::addPoint(0, q.height, 0);
      std::vector<int> loop{geo::addLine(a0, a1), geo::addLine(a1, w0)};
      int leaflet_curve = -1;
      if (q.leaflet) {
        const int ph = geo::addPoint(hinge.x(), hinge.y(), 0), pt = geo::addPoint(tip.x(), tip.y(), 0);
        loop.push_back(geo::addLine(w0, ph));
        loop.push_back(geo::addLine(ph, w1));
        leaflet_curve = geo::addLine(ph, pt);
      } else {
        loop.push_back(geo::addLine(w0, w1));
      }
      loop.push_back(geo::addLine(w1, a0));
      const int surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
      geo::synchronize();
      if (q.leaflet) gmsh::model::mesh::embed(1, {leaflet_curve}, 2, surface);
      gmsh::option::setNumber("Mesh.RandomFactor", random_factor);
      generate_2d(size_at, far, q.algorithm, "the slit channel");
      gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, true, false);
      gmsh::model::mesh::getElementsByType(2, tri_tags, tri_nodes, surface);
      if (q.leaflet) gmsh::model::mesh::getElementsByType(1, line_tags, line_nodes, leaflet_curve);
    }

    // node tag -> position, so vertex_of does not search
    {
      std::unordered_map<std::size_t, std::size_t> position;
      for (std::size_t i = 0; i < node_tags.size(); ++i) position.emplace(node_tags[i], i);
      std::vector<std::size_t> used;
      for (std::size_t t : tri_nodes) used.push_back(t);
      std::sort(used.begin(), used.end());
      used.erase(std::unique(used.begin(), used.end()), used.end());
      for (std::size_t t : used) {
        const auto it = position.find(t);
        if (it == position.end()) throw MeshError("Gmsh triangle refers to an unknown node");
        index.emplace(t, static_cast<int>(vertices.size()));
        vertices.emplace_back(coords[3 * it->second], coords[3 * it->second + 1]);
      }
    }
    for (std::size_t e = 0; e + 2 < tri_nodes.size(); e += 3) {
      std::array<int, 3> t{vertex_of(tri_nodes[e]), vertex_of(tri_nodes[e + 1]), vertex_of(tri_nodes[e + 2])};
      const double a2 = cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]]);
      if (a2 < 0) std::swap(t[1], t[2]);
      const double d2 =
          std::max({(vertices[t[1]] - vertices[t[0]]).squaredNorm(), (vertices[t[2]] - vertices[t[1]]).squaredNorm(),
                    (vertices[t[0]] - vertices[t[2]]).squaredNorm()});
      if (std::abs(a2) < 1e-6 * d2) {  // Gmsh can leave flat triangles on an embedded curve
        flat = "Gmsh produced a flat triangle near (" + std::to_string(vertices[t[0]].x()) + ", " +
               std::to_string(vertices[t[0]].y()) + ") of size " + std::to_string(std::sqrt(d2));
        break;
      }
      tris.push_back(t);
    }
    if (flat.empty()) break;
  }
  if (!flat.empty()) throw MeshError(flat);

  const double eps = 1e-9 * std::max(q.length, q.height);
  std::vector<int> copy;  // leaflet vertex -> its copy (-1: none)
  std::vector<char> on_leaflet;
  if (q.leaflet) {
    on_leaflet.assign(vertices.size(), 0);
    for (std::size_t t : line_nodes) {
      const int v = vertex_of(t);
      if (distance_to_segment(vertices[v], hinge, tip) > eps) throw MeshError("a leaflet node is off the segment");
      on_leaflet[v] = 1;
    }
    auto nearest = [&](const Point& p) {
      int best = -1;
      for (int v = 0; v < static_cast<int>(vertices.size()); ++v)
        if (on_leaflet[v] && (best < 0 || (vertices[v] - p).norm() < (vertices[best] - p).norm())) best = v;
      if (best < 0 || (vertices[best] - p).norm() > eps) throw MeshError("no mesh vertex at the leaflet's end");
      return best;
    };
    out.tip = nearest(tip);
    out.hinge_up = nearest(hinge);
    const int nv0 = static_cast<int>(vertices.size());
    copy.assign(nv0, -1);
    for (int v = 0; v < nv0; ++v)
      if (on_leaflet[v] && v != out.tip) {
        copy[v] = static_cast<int>(vertices.size());
        vertices.push_back(vertices[v]);
      }
    out.hinge_down = copy[out.hinge_up];
    for (auto& t : tris) {
      bool touches = false;
      for (int v : t) touches |= (copy[v] >= 0);
      if (!touches) continue;
      const Point c = (vertices[t[0]] + vertices[t[1]] + vertices[t[2]]) / 3.0;
      const double side = cross(dir, c - hinge);
      if (std::abs(side) <
          1e-3 * std::sqrt(std::abs(cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]]))))
        throw MeshError("a triangle at the leaflet has no side (centroid " + std::to_string(c.x()) + ", " +
                        std::to_string(c.y()) + ", distance " + std::to_string(side) + ")");
      if (side > 0)  // downstream face
        for (int& v : t)
          if (copy[v] >= 0) v = copy[v];
    }
    on_leaflet.resize(vertices.size(), 1);
  }

  // P2 nodes: vertices first, then one midpoint per edge.
  out.num_vertices = static_cast<int>(vertices.size());
  out.nodes = vertices;
  std::map<std::pair<int, int>, int> midpoint;
  std::map<std::pair<int, int>, int> edge_use;
  auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    const int id = static_cast<int>(out.nodes.size());
    out.nodes.push_back(0.5 * (out.nodes[a] + out.nodes[b]));
    midpoint.emplace(key, id);
    return id;
  };
  for (const auto& t : tris) {
    out.triangles.push_back({t[0], t[1], t[2], mid(t[0], t[1]), mid(t[1], t[2]), mid(t[2], t[0])});
    for (int k = 0; k < 3; ++k) ++edge_use[std::minmax(t[k], t[(k + 1) % 3])];
  }
  for (int ti = 0; ti < static_cast<int>(out.triangles.size()); ++ti)
    for (int k = 0; k < 3; ++k) {
      const auto& t = out.triangles[ti];
      const int a = t[k], b = t[(k + 1) % 3];
      if (edge_use[std::minmax(a, b)] != 1) continue;
      const Point m = 0.5 * (out.nodes[a] + out.nodes[b]);
      int tag = -1;
      if (q.leaflet && m.y() < q.height - eps && distance_to_segment(m, hinge, tip) < eps) {
        // the copies (ids past the original vertices) make the downstream face;
        // the tip is shared
        const bool down = a >= static_cast<int>(copy.size()) || b >= static_cast<int>(copy.size());
        tag = down ? out.tag("leaflet_down") : out.tag("leaflet_up");
      } else if (m.y() < eps) {
        tag = out.tag("axis");
      } else if (m.y() > q.height - eps) {
        tag = out.tag("wall");
      } else if (m.x() < eps) {
        tag = out.tag("inlet");
      } else if (m.x() > q.length - eps) {
        tag = out.tag("outlet");
      } else {
        throw MeshError(
            "a boundary edge of the slit mesh is on no boundary "
            "(the slit does not cut cleanly)");
      }
      out.edges.push_back({{a, b, t[3 + k]}, tag, ti, k});
    }

  if (q.leaflet) {
    out.hinge = hinge;
    out.tip_point = tip;
    std::vector<int> up, down;
    for (int v = 0; v < static_cast<int>(copy.size()); ++v)
      if (copy[v] >= 0 || v == out.tip) {
        up.push_back(v);
        down.push_back(v == out.tip ? v : copy[v]);
      }
    auto by_distance = [&](std::vector<int>& list) {
      std::sort(list.begin(), list.end(),
                [&](int a, int b) { return (out.nodes[a] - hinge).norm() < (out.nodes[b] - hinge).norm(); });
    };
    by_distance(up);
    by_distance(down);
    out.leaflet_up_vertices = up;
    out.leaflet_down_vertices = down;
    // Each face is one chain of edges from the hinge to the tip.
    for (const char* face : {"leaflet_up", "leaflet_down"}) {
      const int tag = out.tag(face);
      double length = 0;
      int count = 0;
      for (const auto& e : out.edges)
        if (e.tag == tag) {
          length += (out.nodes[e.n[1]] - out.nodes[e.n[0]]).norm();
          ++count;
        }
      if (count + 1 != static_cast<int>(up.size()) || std::abs(length - q.leaflet_length) > 1e-9)
        throw MeshError(std::string("the slit face ") + face + " is not one chain from the hinge to the tip (" +
                        std::to_string(count) + " edges, " + std::to_string(up.size()) + " vertices, length " +
                        std::to_string(length) + ")");
    }
  }
  return out;
}

}  // namespace engine::bodyfitted
