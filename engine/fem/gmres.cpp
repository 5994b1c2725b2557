#include "engine/fem/gmres.hpp"

#include <cmath>
#include <vector>

namespace engine {

KrylovResult gmres(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   const Preconditioner& preconditioner, double tolerance, int max_iterations, bool from_guess) {
  return gmres([&a](const Eigen::VectorXd& v, Eigen::VectorXd& y) { y.noalias() = a * v; }, b, x, preconditioner,
               tolerance, max_iterations, from_guess);
}

KrylovResult gmres(const LinearOperator& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   const Preconditioner& preconditioner, double tolerance, int max_iterations, bool from_guess) {
  KrylovResult result;
  Eigen::VectorXd ax;
  const Eigen::Index n = b.size();
  if (!from_guess || x.size() != n) x = Eigen::VectorXd::Zero(n);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    result.converged = true;
    return result;
  }
  if (from_guess) a(x, ax);
  const Eigen::VectorXd r0 = from_guess ? Eigen::VectorXd(b - ax) : b;
  const double r0_norm = r0.norm();
  result.relative_residual = r0_norm / b_norm;
  if (result.relative_residual <= tolerance) {
    result.converged = true;
    return result;
  }
  const int m = max_iterations;
  std::vector<Eigen::VectorXd> v(m + 1), z(m);  // Arnoldi basis and preconditioned directions
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m), g = Eigen::VectorXd::Zero(m + 1);
  v[0] = r0 / r0_norm;
  g[0] = r0_norm;
  int k = 0;
  for (; k < m; ++k) {
    preconditioner(v[k], z[k]);
    Eigen::VectorXd w;
    a(z[k], w);
    for (int i = 0; i <= k; ++i) {  // modified Gram–Schmidt
      h(i, k) = w.dot(v[i]);
      w -= h(i, k) * v[i];
    }
    const double w_norm = w.norm();
    h(k + 1, k) = w_norm;
    for (int i = 0; i < k; ++i) {  // apply the previous Givens rotations to the new column
      const double t = cs[i] * h(i, k) + sn[i] * h(i + 1, k);
      h(i + 1, k) = -sn[i] * h(i, k) + cs[i] * h(i + 1, k);
      h(i, k) = t;
    }
    const double r = std::hypot(h(k, k), h(k + 1, k));
    cs[k] = h(k, k) / r;
    sn[k] = h(k + 1, k) / r;
    h(k, k) = r;
    h(k + 1, k) = 0.0;
    g[k + 1] = -sn[k] * g[k];
    g[k] *= cs[k];
    result.relative_residual = std::abs(g[k + 1]) / b_norm;
    if (result.relative_residual <= tolerance || w_norm == 0.0 || k + 1 == m) {
      ++k;
      break;
    }
    v[k + 1] = w / w_norm;
  }
  // Back substitution for y in H y = g, then x = x_0 + Z y.
  Eigen::VectorXd y = h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  for (int i = 0; i < k; ++i) x += y[i] * z[i];
  result.iterations = k;
  // Confirm with the true residual (the recurrence can drift by rounding).
  a(x, ax);
  result.relative_residual = (b - ax).norm() / b_norm;
  result.converged = result.relative_residual <= 10.0 * tolerance;
  return result;
}

double refine(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x, const Preconditioner& solve,
              double tolerance, int max_steps) {
  const double b_norm = b.norm();
  if (b_norm == 0.0) return 0.0;
  Eigen::VectorXd r = b - a * x, correction;
  double relative = r.norm() / b_norm;
  for (int k = 0; k < max_steps && relative > tolerance; ++k) {
    solve(r, correction);
    x += correction;
    r = b - a * x;
    relative = r.norm() / b_norm;
  }
  return relative;
}

}  // namespace engine
