#pragma once
// The embedded surface of the fictitious-domain method (SPEC §2): a polyline immersed in the
// fixed mesh, carrying N_Σ Lagrange-multiplier points (Dirac masses). An open polyline (a
// leaflet) and a closed polygon (a rigid obstacle) are the same code. The number of points is
// fixed when the surface is created, so the multiplier system keeps its size while it moves.
#include <vector>

#include "engine/mesh/mesh.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

// Positions of the multiplier points along a surface, as fractions of its arc length. An open
// surface skips its first end (the hinge, on the wall: a point on a Dirichlet boundary makes the
// multiplier system singular, SPEC §2) and keeps its last (the tip): s_i = i/N, i = 1..N. A closed
// surface has s_i = i/N, i = 0..N-1.
struct SurfaceSampling {
  bool closed = false;
  std::vector<double> fractions;
};

// Samples N points with N = max(2, round(length / (spacing_factor * local_h))): spacing about
// spacing_factor local mesh sizes (default 1.5: about 1 h gave oscillating multipliers and once
// a singular system, SPEC §2 "What to expect"). local_h is the mean of sqrt(2 area) (the cell size
// of a structured mesh) of the triangles holding the polyline's vertices and midpoints. Throws InvalidInput if the polyline leaves the mesh.
SurfaceSampling sample_surface(const std::vector<Point>& polyline, bool closed, const Mesh& mesh,
                               const PointLocator& locator, double spacing_factor = 1.5);

// The points at the given fractions of the polyline's arc length.
std::vector<Point> place_points(const std::vector<Point>& polyline, const SurfaceSampling& sampling);

// A circle as a closed polygon with `segments` vertices (counter-clockwise), e.g. the DFG cylinder.
std::vector<Point> circle_polygon(const Point& centre, double radius, int segments);

}  // namespace engine
