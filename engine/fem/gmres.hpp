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
using LinearOperator = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;  // y = A x

// Solves A x = b until |b - A x| <= tolerance |b| or max_iterations: from x = 0, or, with
// `from_guess`, from the x passed in when it has b's size (a warm start from the solution of a
// neighbouring system: the previous coupling iteration's or time step's).
KrylovResult gmres(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   const Preconditioner& preconditioner, double tolerance, int max_iterations,
                   bool from_guess = false);
// The same for an operator given as a function (a matrix bordered by a few dense rows and columns).
KrylovResult gmres(const LinearOperator& a, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                   const Preconditioner& preconditioner, double tolerance, int max_iterations,
                   bool from_guess = false);

// Classical iterative refinement of a direct solve: x += M^{-1}(b - A x) until
// |b - A x| <= tolerance |b| or max_steps. A plain LU solve of the augmented (u, p, λ) system,
// whose λ block is zero, can leave a relative residual of 1e-7 on fine meshes; one or two steps
// bring it to round-off. Returns the final relative residual.
double refine(const SparseMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x, const Preconditioner& solve,
              double tolerance, int max_steps = 3);

}  // namespace engine
