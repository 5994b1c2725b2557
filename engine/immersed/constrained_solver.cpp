#include "engine/immersed/constrained_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/common/stopwatch.hpp"
#include "engine/fem/dof_layout.hpp"
#include "engine/fem/gmres.hpp"

namespace engine {

void ConstrainedSolver::build(const FluidSolver& fluid, const SurfaceInterpolation& k,
                              const PressureEnrichment* enrichment) {
  const SparseMatrix& a = fluid.matrix();
  const auto& dirichlet = fluid.is_dirichlet();
  const int n = static_cast<int>(a.rows());
  const int ne = enrichment ? enrichment->size() : 0;
  const int m = 2 * k.size();
  const int first_multiplier = n + ne;
  fluid_size_ = n;
  static const std::vector<PressureEnrichment::Entry> none;
  const auto& b_block = enrichment ? enrichment->b() : none;
  const auto& c_block = enrichment ? enrichment->c() : none;
  const auto& d_block = enrichment ? enrichment->d() : none;

  // K's entries per fluid column: (row of the multiplier, weight), rows ascending.
  std::vector<std::vector<std::pair<int, double>>> k_columns(n);
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c)
      for (int v = 0; v < 3; ++v)
        k_columns[dof::index(k.vertices[i][v], c)].push_back(
            {first_multiplier + SurfaceInterpolation::row(i, c), k.weights[i][v]});

  std::size_t nonzeros = static_cast<std::size_t>(a.nonZeros()) + b_block.size() + c_block.size() + d_block.size();
  for (const auto& column : k_columns) nonzeros += column.size();
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c)
      for (int v = 0; v < 3; ++v) nonzeros += dirichlet[dof::index(k.vertices[i][v], c)] ? 0 : 1;

  augmented_.resize(n + ne + m, n + ne + m);
  augmented_.resizeNonZeros(static_cast<Eigen::Index>(nonzeros));
  int* outer = augmented_.outerIndexPtr();
  int* inner = augmented_.innerIndexPtr();
  double* values = augmented_.valuePtr();
  int position = 0;
  std::size_t c_next = 0;
  for (int j = 0; j < n; ++j) {
    outer[j] = position;
    for (int p = a.outerIndexPtr()[j]; p < a.outerIndexPtr()[j + 1]; ++p) {
      inner[position] = a.innerIndexPtr()[p];
      values[position++] = a.valuePtr()[p];
    }
    for (; c_next < c_block.size() && c_block[c_next].column == j; ++c_next) {
      inner[position] = n + c_block[c_next].row;
      values[position++] = c_block[c_next].value;
    }
    for (const auto& [row, weight] : k_columns[j]) {
      inner[position] = row;
      values[position++] = weight;
    }
  }
  // Enriched columns: B (fluid rows), then D.
  std::size_t b_next = 0, d_next = 0;
  for (int e = 0; e < ne; ++e) {
    outer[n + e] = position;
    for (; b_next < b_block.size() && b_block[b_next].column == e; ++b_next) {
      inner[position] = b_block[b_next].row;
      values[position++] = b_block[b_next].value;
    }
    for (; d_next < d_block.size() && d_block[d_next].column == e; ++d_next) {
      inner[position] = n + d_block[d_next].row;
      values[position++] = d_block[d_next].value;
    }
  }
  // Multiplier columns: K~^T, the point's free velocity dofs of that component, rows ascending.
  for (int i = 0; i < k.size(); ++i)
    for (int c = 0; c < 2; ++c) {
      outer[first_multiplier + SurfaceInterpolation::row(i, c)] = position;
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
  outer[n + ne + m] = position;
}

void ConstrainedSolver::prepare(const FluidSolver& fluid, const SurfaceInterpolation& k, Refactorise refactorise,
                                const PressureEnrichment* enrichment) {
  build(fluid, k, enrichment);
  fluid_matrix_ = &fluid.matrix();
  const auto start = Clock::now();
  struct AddTime {  // the factorisation share of prepare(), whichever branch returns
    double& total;
    Clock::time_point start;
    ~AddTime() { total += seconds_since(start); }
  } add_time{counts_.factorisation_seconds, start};
  factorisation_is_current_ = false;
  active_ = method_;
  if (method_ == AugmentedSolve::adaptive) {
    const bool moving = k.points != last_points_;
    last_points_ = k.points;
    active_ = moving ? AugmentedSolve::bordered : AugmentedSolve::monolithic;
    if (!moving) {
      ++counts_.monolithic_prepares;
      border_is_current_ = false;  // its fluid LU misses this step's refactorisation, if any
      if (refactorise == Refactorise::if_needed) refactorise = Refactorise::if_moved;
    } else {
      // The augmented LU misses the fluid's refactorisations from here on: a return to rest, even
      // at the same points, factorises afresh (the symbolic analysis is kept if the pattern is).
      factorised_points_.clear();
      if (!border_is_current_) refactorise = Refactorise::always;  // as old as the last moving phase
    }
  }
  if (active_ == AugmentedSolve::bordered) {
    if (refactorise == Refactorise::always || !border_.has_fluid_factorisation()) {
      border_.factorise_fluid(fluid.matrix());
      ++counts_.factorisations;
    }
    border_.set_border(augmented_);
    border_is_current_ = true;
    return;
  }
  static const std::vector<int> no_vertices;
  const auto& border = enrichment ? enrichment->cut().enriched_vertices : no_vertices;
  prepared_points_ = k.points;
  const bool moved = refactorise == Refactorise::if_moved && k.points != factorised_points_;
  if (refactorise == Refactorise::always || moved || !lu_.factorised() || lu_.size() != augmented_.rows() ||
      border != factorised_enriched_vertices_) {
    lu_.factorise(augmented_);
    ++counts_.factorisations;
    factorisation_is_current_ = true;
    factorised_enriched_vertices_ = border;
    factorised_points_ = k.points;
  }
}

Eigen::VectorXd ConstrainedSolver::rhs_of(const Eigen::VectorXd& fluid_rhs, const Eigen::VectorXd& surface_velocity,
                                          const PressureEnrichment* enrichment) const {
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(augmented_.rows());
  rhs.head(fluid_size_) = fluid_rhs;
  rhs.tail(surface_velocity.size()) = surface_velocity;
  if (enrichment) {  // its fluid rows even without enriched unknowns (cut triangles, none enriched)
    if (fluid_size_ + enrichment->size() + surface_velocity.size() != rhs.size())
      throw LinearSolverError("rhs_of: the enrichment is not the one of the prepared system");
    for (const auto& [row, value] : enrichment->fluid_rhs()) rhs[row] += value;
    rhs.segment(fluid_size_, enrichment->size()) = enrichment->enriched_rhs();
  }
  return rhs;
}

Eigen::VectorXd ConstrainedSolver::solve_augmented(const Eigen::VectorXd& rhs, int sequence) {
  const auto start = Clock::now();
  Eigen::VectorXd& last = last_solutions_.at(static_cast<std::size_t>(sequence));
  Eigen::VectorXd x = params_.warm_start && last.size() == rhs.size() ? last : Eigen::VectorXd();
  if (active_ == AugmentedSolve::bordered)
    solve_bordered(rhs, x);
  else
    solve_monolithic(rhs, x);
  last = x;
  counts_.solve_seconds += seconds_since(start);  // a fallback's factorisation included
  return x;
}

void ConstrainedSolver::precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  if (active_ == AugmentedSolve::bordered)
    border_.apply(r, z);
  else
    lu_.solve(r, z);
}

void ConstrainedSolver::refactorise_after_failure() {
  ++counts_.krylov_fallbacks;
  ++counts_.factorisations;
  if (active_ == AugmentedSolve::bordered) {
    border_.factorise_fluid(*fluid_matrix_);
    border_.set_border(augmented_);
    return;
  }
  lu_.factorise(augmented_);
  factorisation_is_current_ = true;
  factorised_points_ = prepared_points_;
}

Eigen::VectorXd ConstrainedSolver::solve_augmented_with_scalar(const Eigen::VectorXd& rhs, const Eigen::VectorXd& g,
                                                               const Eigen::VectorXd& c, double alpha, double s_scale) {
  const auto start = Clock::now();
  const Eigen::Index n = augmented_.rows();
  if (rhs.size() != n || g.size() != n || c.size() != n)
    throw LinearSolverError("solve_augmented_with_scalar: vectors of the wrong size");
  // The scalar row weighed so that its residual counts like the fluid rows' (s ~ s_scale).
  const double rhs_norm = rhs.norm();
  const double scale = std::max(std::abs(s_scale), std::abs(alpha));
  const double weight = rhs_norm > 0.0 && scale > 0.0 ? rhs_norm / scale : 1.0;
  Eigen::VectorXd b(n + 1);
  b.head(n) = rhs;
  b[n] = weight * alpha;
  const LinearOperator bordered = [&](const Eigen::VectorXd& v, Eigen::VectorXd& y) {
    y.resize(n + 1);
    y.head(n).noalias() = augmented_ * v.head(n);
    y.head(n) -= v[n] * g;
    y[n] = weight * (v[n] - c.dot(v.head(n)));
  };
  // The exact inverse of [P, −g; −w c^T, w]: y = P^{-1} r_x, s = (r_s / w + c . y) / σ,
  // x = y + s P^{-1} g, with σ = 1 − c . P^{-1} g.
  Eigen::VectorXd pg;
  double sigma = 0.0;
  const auto eliminate = [&] {
    precondition(g, pg);
    sigma = 1.0 - c.dot(pg);
    if (!std::isfinite(sigma) || sigma == 0.0)
      throw LinearSolverError("solve_augmented_with_scalar: the scalar's Schur complement is " + std::to_string(sigma));
  };
  const Preconditioner preconditioner = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    Eigen::VectorXd y;
    precondition(r.head(n), y);
    const double s = (r[n] / weight + c.dot(y)) / sigma;
    z.resize(n + 1);
    z.head(n) = y + s * pg;
    z[n] = s;
  };
  eliminate();
  Eigen::VectorXd& last = last_solutions_[2];
  Eigen::VectorXd x = params_.warm_start && last.size() == n + 1 ? last : Eigen::VectorXd();
  gmres_or_refresh(bordered, b, x, preconditioner, "augmented solve with a scalar", eliminate);
  last = x;
  counts_.solve_seconds += seconds_since(start);
  return x;
}

void ConstrainedSolver::gmres_or_refresh(const LinearOperator& op, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                         const Preconditioner& preconditioner, const char* what,
                                         const std::function<void()>& after_refresh) {
  const Eigen::VectorXd guess = x;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) x = guess;
    const KrylovResult r = gmres(op, b, x, preconditioner, params_.krylov_tolerance, params_.max_krylov_iterations,
                                 x.size() == b.size());
    ++counts_.krylov_solves;
    counts_.krylov_iterations += r.iterations;
    if (r.converged) return;
    if (attempt == 1)
      throw LinearSolverError(std::string(what) + ": GMRES on fresh factors left the relative residual " +
                              to_text(r.relative_residual));
    // The factorisation is too old for this matrix: refresh it (and the border), then retry.
    refactorise_after_failure();
    if (after_refresh) after_refresh();
  }
}

void ConstrainedSolver::solve_bordered(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  gmres_or_refresh([this](const Eigen::VectorXd& v, Eigen::VectorXd& y) { y.noalias() = augmented_ * v; }, rhs, x,
                   [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { border_.apply(v, z); }, "bordered solve");
}

void ConstrainedSolver::solve_monolithic(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  if (!factorisation_is_current_) {
    const KrylovResult r =
        gmres(augmented_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
              params_.krylov_tolerance, params_.max_krylov_iterations, x.size() == rhs.size());
    ++counts_.krylov_solves;
    counts_.krylov_iterations += r.iterations;
    if (r.converged) return;
    refactorise_after_failure();
  }
  lu_.solve(rhs, x);
  ++counts_.direct_solves;
  refine(augmented_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
         params_.krylov_tolerance);
}

ConstrainedSolution ConstrainedSolver::split(const FluidSolver& fluid, const SurfaceInterpolation& k,
                                             const Eigen::VectorXd& x, const PressureEnrichment* enrichment) const {
  const int n = static_cast<int>(fluid.matrix().rows());
  const int ne = enrichment ? enrichment->size() : 0;
  ConstrainedSolution s;
  s.state = x.head(n);
  s.enriched_pressure = x.segment(n, ne);
  s.multipliers = x.tail(2 * k.size());
  if (enrichment) s.energy_correction = enrichment->energy_correction(fluid, s.state, s.enriched_pressure);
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
                                             const Eigen::VectorXd& surface_velocity, Refactorise refactorise,
                                             const PressureEnrichment* enrichment) {
  prepare(fluid, k, refactorise, enrichment);
  return split(fluid, k, solve_augmented(rhs_of(fluid.rhs(), surface_velocity, enrichment)), enrichment);
}

void ConstrainedSolver::request_refactorisation() {
  lu_.reset();
  border_.reset();
  factorised_enriched_vertices_.clear();
  factorised_points_.clear();
  factorisation_is_current_ = false;
  last_points_.clear();
  border_is_current_ = false;
  active_ = AugmentedSolve::monolithic;  // as in a fresh solver, which a restarted run has
  for (auto& last : last_solutions_) last.resize(0);  // a restarted run has none either
}

const ConstrainedSolverCounts& ConstrainedSolver::counts() const {
  counts_.symbolic_analyses = lu_.symbolic_analyses() + border_.symbolic_analyses();
  counts_.column_solves = border_.column_solves();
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
