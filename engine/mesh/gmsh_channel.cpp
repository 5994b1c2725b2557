#include "engine/mesh/gmsh_channel.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include "engine/common/errors.hpp"
#include "engine/mesh/gmsh_session.hpp"

namespace engine {

namespace {

void check_region(const ChannelMeshParams& params, const LeafletRegion& region,
                  const std::function<double(double)>& wall) {
  require(!params.x_refinement && !params.y_refinement, "mesh.x_refinement", 1.0,
          "the graded bands of the structured mesh do not apply with mesh.leaflet_region (leave them unset)");
  require(std::isfinite(region.length) && region.length > 0.0, "mesh.leaflet_region.length", region.length,
          "must be positive");
  require(std::isfinite(region.margin) && region.margin >= 0.0, "mesh.leaflet_region.margin", region.margin,
          "must be >= 0");
  require(std::isfinite(region.refinement) && region.refinement >= 1.0 && region.refinement <= 64.0,
          "mesh.leaflet_region.refinement", region.refinement, "must be in [1, 64]");
  require(std::isfinite(region.growth) && region.growth > 0.0, "mesh.leaflet_region.growth", region.growth,
          "must be positive");
  const double hx = region.hinge.x();
  require(hx > 0.0 && hx < params.length, "mesh.leaflet_region.hinge", hx,
          "x must lie inside the channel (0, " + to_text(params.length) + ")");
  require(std::abs(region.hinge.y() - wall(hx)) <= 1e-9 * std::max(1.0, wall(hx)), "mesh.leaflet_region.hinge",
          region.hinge.y(), "y must be the wall height at the hinge (" + to_text(wall(hx)) + ")");
}

// Gmsh point tags of the wall from x = a to x = b (either order), sampled every h / 2.
std::vector<int> wall_points(double a, double b, double h, const std::function<double(double)>& wall, int first,
                             int last) {
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(b - a) / (0.5 * h))));
  std::vector<int> tags{first};
  for (int i = 1; i < n; ++i) {
    const double x = a + (b - a) * i / n;
    tags.push_back(gmsh::model::geo::addPoint(x, wall(x), 0));
  }
  tags.push_back(last);
  return tags;
}

}  // namespace

double distance_to_sweep(const Point& p, const LeafletRegion& region) {
  const Point d = p - region.hinge;
  const double L = region.length;
  if (d.x() >= 0.0 && d.y() <= 0.0 && d.norm() <= L) return 0.0;
  // The quarter disc is convex: the distance is the one to the nearest of its three sides.
  const double phi = std::clamp(std::atan2(d.y(), d.x()), -0.5 * std::numbers::pi, 0.0);
  const Point on_arc = region.hinge + L * Point(std::cos(phi), std::sin(phi));
  return std::min({(p - on_arc).norm(), distance_to_segment(p, region.hinge, region.hinge + Point(L, 0.0)),
                   distance_to_segment(p, region.hinge, region.hinge - Point(0.0, L))});
}

double leaflet_region_size(const Point& p, double h, const LeafletRegion& region) {
  const double fine = h / region.refinement;
  const double beyond = std::max(0.0, distance_to_sweep(p, region) - region.margin);
  return std::min(h, fine + region.growth * beyond);
}

Mesh make_gmsh_channel(const ChannelMeshParams& params) {
  require(params.leaflet_region.has_value(), "mesh.leaflet_region", 0.0, "is required by the Gmsh channel");
  require(std::isfinite(params.length) && params.length > 0.0, "mesh.length", params.length, "must be positive");
  require(std::isfinite(params.height) && params.height > 0.0, "mesh.height", params.height, "must be positive");
  require(std::isfinite(params.h) && params.h > 0.0 && params.h <= params.height / 4, "mesh.h", params.h,
          "must be in (0, height / 4]");
  const LeafletRegion& region = *params.leaflet_region;
  const std::function<double(double)> wall =
      params.wall_profile ? params.wall_profile : std::function<double(double)>([&](double) { return params.height; });
  check_region(params, region, wall);
  for (double x : {0.0, region.hinge.x(), params.length})
    require(std::isfinite(wall(x)) && wall(x) > 0.0, "mesh.wall_profile", wall(x),
            "y_wall(x = " + to_text(x) + ") must be positive and finite");

  std::vector<std::size_t> node_tags, tri_tags, tri_nodes;
  std::vector<double> coords, parametric;
  std::map<std::pair<std::size_t, std::size_t>, int> edge_tag;  // Gmsh node pair -> boundary tag
  {
    GmshSession session;
    gmsh::model::add("channel");
    namespace geo = gmsh::model::geo;
    const double L = params.length, hx = region.hinge.x();
    const int a0 = geo::addPoint(0, 0, 0), a1 = geo::addPoint(L, 0, 0);
    const int w_out = geo::addPoint(L, wall(L), 0), hinge = geo::addPoint(hx, wall(hx), 0);
    const int w_in = geo::addPoint(0, wall(0.0), 0);
    const int axis = geo::addLine(a0, a1), outlet = geo::addLine(a1, w_out), inlet = geo::addLine(w_in, a0);
    int wall_down, wall_up;
    if (params.wall_profile) {
      wall_down = geo::addSpline(wall_points(L, hx, params.h, wall, w_out, hinge));
      wall_up = geo::addSpline(wall_points(hx, 0.0, params.h, wall, hinge, w_in));
    } else {
      wall_down = geo::addLine(w_out, hinge);
      wall_up = geo::addLine(hinge, w_in);
    }
    const int surface = geo::addPlaneSurface({geo::addCurveLoop({axis, outlet, wall_down, wall_up, inlet})});
    geo::synchronize();
    // Frontal-Delaunay (6): well-shaped triangles.
    generate_2d([&](double x, double y) { return leaflet_region_size(Point(x, y), params.h, region); }, params.h, 6,
                "the channel");
    gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, true, false);
    gmsh::model::mesh::getElementsByType(2, tri_tags, tri_nodes, surface);
    // Tag ids as the structured channel's: inlet 0, outlet 1, wall 2, axis 3.
    const std::vector<std::pair<int, int>> curves{{inlet, 0}, {outlet, 1}, {wall_down, 2}, {wall_up, 2}, {axis, 3}};
    for (const auto& [curve, tag] : curves) {
      std::vector<std::size_t> line_tags, line_nodes;
      gmsh::model::mesh::getElementsByType(1, line_tags, line_nodes, curve);
      for (std::size_t e = 0; e + 1 < line_nodes.size(); e += 2)
        edge_tag[std::minmax(line_nodes[e], line_nodes[e + 1])] = tag;
    }
  }

  Mesh mesh;
  mesh.tag_names = {"inlet", "outlet", "wall", "axis"};
  std::unordered_map<std::size_t, int> position, vertex;
  for (std::size_t i = 0; i < node_tags.size(); ++i) position.emplace(node_tags[i], static_cast<int>(i));
  std::vector<std::size_t> gmsh_of;  // vertex -> Gmsh node tag
  auto vertex_of = [&](std::size_t tag) {
    const auto [it, added] = vertex.emplace(tag, static_cast<int>(mesh.vertices.size()));
    if (added) {
      const auto found = position.find(tag);
      if (found == position.end()) throw MeshError("a Gmsh triangle refers to an unknown node");
      mesh.vertices.emplace_back(coords[3 * found->second], coords[3 * found->second + 1]);
      gmsh_of.push_back(tag);
    }
    return it->second;
  };
  std::map<std::pair<int, int>, int> uses;
  for (std::size_t e = 0; e + 2 < tri_nodes.size(); e += 3) {
    std::array<int, 3> t{vertex_of(tri_nodes[e]), vertex_of(tri_nodes[e + 1]), vertex_of(tri_nodes[e + 2])};
    const Point a = mesh.vertices[t[1]] - mesh.vertices[t[0]], b = mesh.vertices[t[2]] - mesh.vertices[t[0]];
    if (a.x() * b.y() - a.y() * b.x() < 0.0) std::swap(t[1], t[2]);
    mesh.triangles.push_back(t);
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  }
  // Boundary edges: the triangle edges used once, oriented as in their counter-clockwise triangle.
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (uses[std::minmax(a, b)] != 1) continue;
      const auto it = edge_tag.find(std::minmax(gmsh_of[a], gmsh_of[b]));
      if (it == edge_tag.end())
        throw MeshError("a boundary edge of the Gmsh channel near (" + to_text(mesh.vertices[a].x()) + ", " +
                        to_text(mesh.vertices[a].y()) + ") lies on no boundary curve");
      mesh.boundary_edges.push_back({{a, b}, it->second});
    }
  // Wall nodes onto the profile itself (the spline lies within ~1e-4 of it): the boundary is then
  // the profile's interpolant, as in the structured channel.
  if (params.wall_profile)
    for (const auto& e : mesh.boundary_edges)
      if (e.tag == 2)
        for (int v : e.v) mesh.vertices[v].y() = wall(mesh.vertices[v].x());
  validate(mesh);
  return mesh;
}

}  // namespace engine
