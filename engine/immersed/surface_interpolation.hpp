#pragma once
// The interpolation matrix K of the embedded surface (SPEC §2): row (i, c) holds the P1 basis
// values at point x_i for velocity component c, so K U = U_Σ is the kinematic constraint
// u(x_i) = u_Σ(x_i). Rebuilt whenever the surface moves, with the mesh's point locator.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

// The multiplier system is singular or nearly so; the message names the cause and the fix.
class EmbeddedSurfaceError : public Error {
 public:
  using Error::Error;
};

struct SurfaceInterpolation {
  std::vector<Point> points;
  std::vector<int> triangles;
  std::vector<std::array<int, 3>> vertices;     // of the triangle holding each point
  std::vector<std::array<double, 3>> weights;   // barycentric coordinates
  int size() const { return static_cast<int>(points.size()); }
  // Multiplier unknown of point i, component c (0: x, 1: y).
  static int row(int point, int component) { return 2 * point + component; }
};

// Locates every point; throws InvalidInput naming the point if it is outside the mesh.
SurfaceInterpolation interpolate_at(const std::vector<Point>& points, const Mesh& mesh, const PointLocator& locator);

// Conditioning of the multiplier block: cond(K_f K_f^T) per velocity component, K_f the columns
// of free (non-Dirichlet) velocity dofs. Throws EmbeddedSurfaceError above `limit`, naming the
// point with no free dof (it lies on a Dirichlet boundary) or the pair of points that
// over-constrain an element (spacing too small for the mesh).
double check_multiplier_conditioning(const SurfaceInterpolation& k, const std::vector<char>& is_dirichlet,
                                     double limit = 1e10);

}  // namespace engine
