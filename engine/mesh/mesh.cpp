#include "engine/mesh/mesh.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

double cross(const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); }

std::string describe_point(const Point& p) {
  std::ostringstream os;
  os.precision(10);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

std::string describe_edge(const Mesh& mesh, int from, int to) {
  return "edge " + std::to_string(from) + " -> " + std::to_string(to) + " from " +
         describe_point(mesh.vertices[from]) + " to " + describe_point(mesh.vertices[to]);
}

std::string describe_triangle(const Mesh& mesh, int t) {
  const auto& triangle = mesh.triangles[t];
  std::string text = "triangle " + std::to_string(t) + " (vertices";
  for (int v : triangle) {
    text += " " + std::to_string(v);
    if (v >= 0 && v < mesh.num_vertices()) text += " " + describe_point(mesh.vertices[v]);
  }
  return text + ")";
}

// One side of a triangle, keyed by its sorted end points so that the two triangles sharing it
// sort next to each other; `from -> to` is the direction of the counter-clockwise triangle.
struct TriangleSide {
  int low, high;
  int from, to;
  int triangle;
  bool same_edge(const TriangleSide& other) const { return low == other.low && high == other.high; }
  bool operator<(const TriangleSide& other) const {
    return std::tie(low, high, triangle) < std::tie(other.low, other.high, other.triangle);
  }
};

std::vector<TriangleSide> sorted_sides(const Mesh& mesh) {
  std::vector<TriangleSide> sides;
  sides.reserve(3 * mesh.triangles.size());
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int from = mesh.triangles[t][k];
      const int to = mesh.triangles[t][(k + 1) % 3];
      sides.push_back({std::min(from, to), std::max(from, to), from, to, t});
    }
  }
  std::sort(sides.begin(), sides.end());
  return sides;
}

void check_triangles(const Mesh& mesh) {
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& triangle = mesh.triangles[t];
    for (int v : triangle) {
      if (v < 0 || v >= mesh.num_vertices()) {
        throw MeshError("invalid mesh: " + describe_triangle(mesh, t) + " refers to vertex " +
                        std::to_string(v) + " of " + std::to_string(mesh.num_vertices()));
      }
    }
    for (int v : triangle) {
      if (!mesh.vertices[v].allFinite()) {
        throw MeshError("invalid mesh: " + describe_triangle(mesh, t) + " has a non-finite vertex");
      }
    }
    if (!(mesh.area(t) > 0.0)) {
      throw MeshError("invalid mesh: " + describe_triangle(mesh, t) + " has area " +
                      to_text(mesh.area(t)) +
                      " (must be positive: counter-clockwise, not degenerate)");
    }
  }
}

// Two triangles sharing a side must traverse it in opposite directions, and no side may be
// shared by more than two triangles.
void check_interior_sides(const Mesh& mesh, const std::vector<TriangleSide>& sides) {
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    if (!sides[i].same_edge(sides[i + 1])) continue;
    if (i + 2 < sides.size() && sides[i].same_edge(sides[i + 2])) {
      throw MeshError("invalid mesh: " + describe_edge(mesh, sides[i].from, sides[i].to) +
                      " is a side of more than two triangles (" +
                      describe_triangle(mesh, sides[i + 2].triangle) + ")");
    }
    if (sides[i].from == sides[i + 1].from) {
      throw MeshError("invalid mesh: " + describe_triangle(mesh, sides[i].triangle) + " and " +
                      describe_triangle(mesh, sides[i + 1].triangle) +
                      " overlap: they traverse their common side in the same direction");
    }
  }
}

// Marks which entries of `sides` are matched by a boundary edge; throws on the first edge that
// is not a hull side, is oriented with the domain on its right, or is listed twice.
std::vector<bool> match_boundary_edges(const Mesh& mesh, const std::vector<TriangleSide>& sides) {
  std::vector<bool> tagged(sides.size(), false);
  const int num_tags = static_cast<int>(mesh.tag_names.size());
  for (std::size_t e = 0; e < mesh.boundary_edges.size(); ++e) {
    const BoundaryEdge& edge = mesh.boundary_edges[e];
    const std::string name = "invalid mesh: boundary edge " + std::to_string(e);
    for (int v : edge.v) {
      if (v < 0 || v >= mesh.num_vertices()) {
        throw MeshError(name + " refers to vertex " + std::to_string(v) + " of " +
                        std::to_string(mesh.num_vertices()));
      }
    }
    if (edge.tag < 0 || edge.tag >= num_tags) {
      throw MeshError(name + " (" + describe_edge(mesh, edge.v[0], edge.v[1]) + ") has tag " +
                      std::to_string(edge.tag) + " but the mesh has " + std::to_string(num_tags) +
                      " tag names");
    }
    const TriangleSide key{std::min(edge.v[0], edge.v[1]), std::max(edge.v[0], edge.v[1]), 0, 0,
                           -1};
    const auto found = std::lower_bound(sides.begin(), sides.end(), key);
    const bool on_a_triangle = found != sides.end() && found->same_edge(key);
    const bool on_two = on_a_triangle && found + 1 != sides.end() && (found + 1)->same_edge(key);
    if (!on_a_triangle || on_two) {
      throw MeshError(name + " (" + describe_edge(mesh, edge.v[0], edge.v[1]) + ") is a side of " +
                      (on_two ? "two triangles" : "no triangle") + ", not of exactly one");
    }
    if (found->from != edge.v[0]) {
      throw MeshError(name + " (" + describe_edge(mesh, edge.v[0], edge.v[1]) +
                      ") has the domain on its right: " + describe_triangle(mesh, found->triangle) +
                      " traverses it the other way");
    }
    const auto index = static_cast<std::size_t>(found - sides.begin());
    if (tagged[index]) {
      throw MeshError(name + " (" + describe_edge(mesh, edge.v[0], edge.v[1]) +
                      ") is listed twice");
    }
    tagged[index] = true;
  }
  return tagged;
}

void check_hull_tagged(const Mesh& mesh, const std::vector<TriangleSide>& sides,
                       const std::vector<bool>& tagged) {
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const bool shared = (i > 0 && sides[i - 1].same_edge(sides[i])) ||
                        (i + 1 < sides.size() && sides[i + 1].same_edge(sides[i]));
    if (!shared && !tagged[i]) {
      throw MeshError("invalid mesh: untagged boundary " +
                      describe_edge(mesh, sides[i].from, sides[i].to) + " of " +
                      describe_triangle(mesh, sides[i].triangle));
    }
  }
}

}  // namespace

int Mesh::tag(std::string_view name) const {
  const auto found = std::find(tag_names.begin(), tag_names.end(), name);
  if (found != tag_names.end()) return static_cast<int>(found - tag_names.begin());
  std::string present;
  for (const auto& tag_name : tag_names) present += (present.empty() ? "" : ", ") + tag_name;
  throw InvalidInput("boundary tag", std::string(name), "not in mesh (tags: " + present + ")");
}

bool Mesh::has_tag(std::string_view name) const {
  return std::find(tag_names.begin(), tag_names.end(), name) != tag_names.end();
}

double Mesh::area(int t) const {
  const auto& [a, b, c] = triangles[t];
  return 0.5 * cross(vertices[b] - vertices[a], vertices[c] - vertices[a]);
}

double Mesh::cell_size(int t) const { return std::sqrt(2.0 * std::abs(area(t))); }

double Mesh::smallest_edge(int tag) const {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : boundary_edges)
    if (e.tag == tag) shortest = std::min(shortest, (vertices[e.v[1]] - vertices[e.v[0]]).norm());
  return shortest;
}

double Mesh::diameter(int t) const {
  const auto& [a, b, c] = triangles[t];
  return std::max({(vertices[b] - vertices[a]).norm(), (vertices[c] - vertices[b]).norm(),
                   (vertices[a] - vertices[c]).norm()});
}

std::vector<int> Mesh::boundary_vertices(int tag) const {
  std::vector<int> result;
  for (const auto& edge : boundary_edges) {
    if (edge.tag == tag) result.insert(result.end(), edge.v.begin(), edge.v.end());
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

void validate(const Mesh& mesh) {
  check_triangles(mesh);
  const std::vector<TriangleSide> sides = sorted_sides(mesh);
  check_interior_sides(mesh, sides);
  const std::vector<bool> tagged = match_boundary_edges(mesh, sides);
  check_hull_tagged(mesh, sides, tagged);
}

double distance_to_segment(const Point& x, const Point& a, const Point& b) {
  const Point d = b - a;
  const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (x - (a + t * d)).norm();
}

}  // namespace engine
