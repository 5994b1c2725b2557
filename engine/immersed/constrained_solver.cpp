#include "engine/immersed/constrained_solver.hpp"

#include <algorithm>

#include "engine/fem/dof_layout.hpp"
#include "engine/fem/gmres.hpp"

namespace engine {

void ConstrainedSolver::build(const FluidSolver& fluid, const SurfaceInterpolation& k) {
  const SparseMatrix& a = fluid.matrix();
  const auto& dirichlet = fluid.is_dirichlet();
  const int n = static_cast<int>(a.rows());
  const int m = 2 * k.size();

  // K's entries per fluid column: (row of the multiplier, weight), rows ascending.
  std::vector<std::vector<std::pair<int, double>>> k_columns(n);
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c)
      for (int v = 0; v < 3; ++v)
        k_columns[dof::index(k.vertices[i][v], c)].push_back({n + SurfaceInterpolation::row(i, c), k.weights[i][v]});

  std::size_t nonzeros = static_cast<std::size_t>(a.nonZeros());
  for (const auto& column : k_columns) nonzeros += column.size();
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c)
      for (int v = 0; v < 3; ++v) nonzeros += dirichlet[dof::index(k.vertices[i][v], c)] ? 0 : 1;

  augmented_.resize(n + m, n + m);
  augmented_.resizeNonZeros(static_cast<Eigen::Index>(nonzeros));
  int* outer = augmented_.outerIndexPtr();
  int* inner = augmented_.innerIndexPtr();
  double* values = augmented_.valuePtr();
  int position = 0;
  for (int j = 0; j < n; ++j) {
    outer[j] = position;
    for (int p = a.outerIndexPtr()[j]; p < a.outerIndexPtr()[j + 1]; ++p) {
      inner[position] = a.innerIndexPtr()[p];
      values[position++] = a.valuePtr()[p];
    }
    for (const auto& [row, weight] : k_columns[j]) {
      inner[position] = row;
      values[position++] = weight;
    }
  }
  // Multiplier columns: K~^T, the point's free velocity dofs of that component, rows ascending.
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c) {
      outer[n + SurfaceInterpolation::row(i, c)] = position;
      std::array<std::pair<int, double>, 3> entries;
      int count = 0;
      for (int v = 0; v < 3; ++v) {
        const int row = dof::index(k.vertices[i][v], c);
        if (!dirichlet[row]) entries[count++] = {row, k.weights[i][v]};
      }
      for (int x = 1; x < count; ++x)  // at most 3 entries: insertion sort by row
        for (int y = x; y > 0 && entries[y].first < entries[y - 1].first; --y) std::swap(entries[y], entries[y - 1]);
      for (int e = 0; e < count; ++e) {
        inner[position] = entries[e].first;
        values[position++] = entries[e].second;
      }
    }
  outer[n + m] = position;
}

void ConstrainedSolver::prepare(const FluidSolver& fluid, const SurfaceInterpolation& k, bool refactorise) {
  build(fluid, k);
  factorisation_is_current_ = false;
  if (refactorise || !lu_.factorised() || lu_.size() != augmented_.rows()) {
    lu_.factorise(augmented_);
    ++counts_.factorisations;
    factorisation_is_current_ = true;
  }
}

Eigen::VectorXd ConstrainedSolver::solve_augmented(const Eigen::VectorXd& rhs) {
  Eigen::VectorXd x;
  if (!factorisation_is_current_) {
    const KrylovResult r =
        gmres(augmented_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
              params_.krylov_tolerance, params_.max_krylov_iterations);
    ++counts_.krylov_solves;
    counts_.krylov_iterations += r.iterations;
    if (r.converged) return x;
    ++counts_.krylov_fallbacks;
    lu_.factorise(augmented_);
    ++counts_.factorisations;
    factorisation_is_current_ = true;
  }
  lu_.solve(rhs, x);
  refine(augmented_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
         params_.krylov_tolerance);
  return x;
}

ConstrainedSolution ConstrainedSolver::split(const FluidSolver& fluid, const SurfaceInterpolation& k,
                                             const Eigen::VectorXd& x) const {
  const int n = static_cast<int>(fluid.matrix().rows());
  ConstrainedSolution s;
  s.state = x.head(n);
  s.multipliers = x.tail(2 * k.size());
  // λ . (K~ U) with K~ = K restricted to free dofs: what U^T K~^T λ adds to the energy budget.
  const auto& dirichlet = fluid.is_dirichlet();
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c) {
      double value = 0.0;
      for (int v = 0; v < 3; ++v) {
        const int dof = dof::index(k.vertices[i][v], c);
        if (!dirichlet[dof]) value += k.weights[i][v] * s.state[dof];
      }
      s.constraint_power += s.multipliers[SurfaceInterpolation::row(i, c)] * value;
    }
  return s;
}

ConstrainedSolution ConstrainedSolver::solve(const FluidSolver& fluid, const SurfaceInterpolation& k,
                                             const Eigen::VectorXd& surface_velocity, bool refactorise) {
  prepare(fluid, k, refactorise);
  const int n = static_cast<int>(fluid.matrix().rows());
  Eigen::VectorXd rhs(augmented_.rows());
  rhs.head(n) = fluid.rhs();
  rhs.tail(2 * k.size()) = surface_velocity;
  return split(fluid, k, solve_augmented(rhs));
}

void ConstrainedSolver::request_refactorisation() {
  lu_.reset();
  factorisation_is_current_ = false;
}

const ConstrainedSolverCounts& ConstrainedSolver::counts() const {
  counts_.symbolic_analyses = lu_.symbolic_analyses();
  return counts_;
}

SurfaceLoad surface_load(const SurfaceInterpolation& k, const Eigen::VectorXd& multipliers, const Point& centre) {
  SurfaceLoad load;
  for (int i = 0; i < k.size(); ++i) {
    const Vector2 f(multipliers[SurfaceInterpolation::row(i, 0)], multipliers[SurfaceInterpolation::row(i, 1)]);
    const Vector2 r = k.points[i] - centre;
    load.force += f;
    load.moment += r.x() * f.y() - r.y() * f.x();
  }
  return load;
}

}  // namespace engine
