#include "engine/immersed/surface_interpolation.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/fem/dof_layout.hpp"

namespace engine {

namespace {

std::string describe(const Point& x) { return "(" + to_text(x.x()) + ", " + to_text(x.y()) + ")"; }

}  // namespace

SurfaceInterpolation interpolate_at(const std::vector<Point>& points, const Mesh& mesh, const PointLocator& locator) {
  SurfaceInterpolation k;
  k.points = points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto found = locator.locate(points[i]);
    if (!found)
      throw InvalidInput("embedded surface point " + std::to_string(i), describe(points[i]), "lies outside the mesh");
    k.triangles.push_back(found->triangle);
    k.vertices.push_back(mesh.triangles[found->triangle]);
    k.weights.push_back(found->barycentric);
  }
  return k;
}

double check_multiplier_conditioning(const SurfaceInterpolation& k, const std::vector<char>& is_dirichlet,
                                     double limit) {
  const int n = k.size();
  double worst = 1.0;
  for (int c = 0; c < 2; ++c) {
    // Gram matrix G = K_f K_f^T of component c: entry (i, j) sums w_ia w_jb over shared free vertices.
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) {
        double sum = 0.0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            if (k.vertices[i][a] == k.vertices[j][b] && !is_dirichlet[dof::index(k.vertices[i][a], c)])
              sum += k.weights[i][a] * k.weights[j][b];
        gram(i, j) = gram(j, i) = sum;
      }
    for (int i = 0; i < n; ++i)
      if (gram(i, i) <= 1e-14)
        throw EmbeddedSurfaceError("embedded surface point " + std::to_string(i) + " at " + describe(k.points[i]) +
                                   " has no free velocity unknown of component " + std::to_string(c) +
                                   ": it lies on a Dirichlet boundary; leave such points out");
    const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues();
    const double condition = eigenvalues.maxCoeff() / std::max(eigenvalues.minCoeff(), 0.0);
    if (!(condition <= limit)) {
      // Name the most correlated pair: the points that over-constrain an element.
      int best_i = 0, best_j = 1;
      double best = -1.0;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const double correlation = gram(i, j) / std::sqrt(gram(i, i) * gram(j, j));
          if (correlation > best) {
            best = correlation;
            best_i = i;
            best_j = j;
          }
        }
      throw EmbeddedSurfaceError("multiplier system is singular (condition " + to_text(condition) + " > " +
                                 to_text(limit) + "): points " + std::to_string(best_i) + " at " +
                                 describe(k.points[best_i]) + " and " + std::to_string(best_j) + " at " +
                                 describe(k.points[best_j]) +
                                 " over-constrain the mesh there; increase surface.spacing_factor (about 1.5 mesh sizes)");
    }
    worst = std::max(worst, condition);
  }
  return worst;
}

}  // namespace engine
