#include "engine/immersed/embedded_surface.hpp"

#include <cmath>
#include <numbers>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

double polyline_length(const std::vector<Point>& polyline, bool closed) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) length += (polyline[i + 1] - polyline[i]).norm();
  if (closed) length += (polyline.front() - polyline.back()).norm();
  return length;
}

double local_size(const Point& x, const Mesh& mesh, const PointLocator& locator) {
  const auto found = locator.locate(x);
  if (!found)
    throw InvalidInput("embedded surface point", "(" + to_text(x.x()) + ", " + to_text(x.y()) + ")",
                       "lies outside the mesh");
  // The size of a structured cell: sqrt(2 area) (h for a right triangle with legs h).
  return std::sqrt(2.0 * mesh.area(found->triangle));
}

}  // namespace

SurfaceSampling sample_surface(const std::vector<Point>& polyline, bool closed, const Mesh& mesh,
                               const PointLocator& locator, double spacing_factor) {
  require(polyline.size() >= 2, "embedded surface vertices", static_cast<double>(polyline.size()),
          "a surface needs at least 2 vertices");
  require(spacing_factor > 0.0, "surface.spacing_factor", spacing_factor, "must be positive");
  // Mean local mesh size over the vertices and segment midpoints (all inside the mesh).
  double size_sum = 0.0;
  int samples = 0;
  const std::size_t segments = closed ? polyline.size() : polyline.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Point& a = polyline[i];
    const Point& b = polyline[(i + 1) % polyline.size()];
    size_sum += local_size(a, mesh, locator) + local_size(0.5 * (a + b), mesh, locator);
    samples += 2;
  }
  if (!closed) {
    size_sum += local_size(polyline.back(), mesh, locator);
    ++samples;
  }
  const double length = polyline_length(polyline, closed);
  require(length > 0.0, "embedded surface length", length, "must be positive");
  const int n = std::max(2, static_cast<int>(std::lround(length / (spacing_factor * size_sum / samples))));
  SurfaceSampling sampling;
  sampling.closed = closed;
  for (int i = closed ? 0 : 1; i < (closed ? n : n + 1); ++i) sampling.fractions.push_back(static_cast<double>(i) / n);
  return sampling;
}

std::vector<Point> place_points(const std::vector<Point>& polyline, const SurfaceSampling& sampling) {
  const double length = polyline_length(polyline, sampling.closed);
  std::vector<Point> vertices = polyline;
  if (sampling.closed) vertices.push_back(polyline.front());
  std::vector<Point> points;
  points.reserve(sampling.fractions.size());
  std::size_t segment = 0;
  double start = 0.0;  // arc length at the start of `segment`
  for (double fraction : sampling.fractions) {
    const double s = fraction * length;
    while (segment + 2 < vertices.size() && s > start + (vertices[segment + 1] - vertices[segment]).norm()) {
      start += (vertices[segment + 1] - vertices[segment]).norm();
      ++segment;
    }
    const Point d = vertices[segment + 1] - vertices[segment];
    const double t = std::clamp((s - start) / d.norm(), 0.0, 1.0);
    points.push_back(vertices[segment] + t * d);
  }
  return points;
}

std::vector<Point> circle_polygon(const Point& centre, double radius, int segments) {
  require(radius > 0.0, "circle radius", radius, "must be positive");
  require(segments >= 3, "circle segments", segments, "must be at least 3");
  std::vector<Point> polygon;
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / segments;
    polygon.push_back(centre + radius * Point(std::cos(phi), std::sin(phi)));
  }
  return polygon;
}

}  // namespace engine
