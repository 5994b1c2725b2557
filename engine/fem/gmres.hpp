#pragma once
// Restarted-free GMRES with right preconditioning (Saad, "Iterative Methods for Sparse Linear
// Systems", Alg. 9.5): minimises the true residual |b - A x|, so the tolerance means what it says.
// Used with an earlier LU factorisation of the fluid matrix as the preconditioner.
#include <Eigen/Core>
#include <functional>

#include "engine/fem/block_pattern.hpp"

namespace engine {

struct KrylovResult {
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b|
  bool converged = false;
};

using Preconditioner = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;  // z = M^{-1} r

// Solves A x = b from x = 0 until |b - A x| <= tolerance |b| or max_iterations.
KrylovResult gmres(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   const Preconditioner& preconditioner, double tolerance, int max_iterations);

}  // namespace engine
