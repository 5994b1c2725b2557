// The UMFPACK factors extracted for sparse triangular solves (engine/fem/lu_factors) and the split
// solve (UmfpackLu::solve_lower, solve_upper), on the Oseen matrix of the channel at h = 1/16
// (unsymmetric, rows of very different scales: UMFPACK's row scaling R is exercised).
#include <gtest/gtest.h>

#include <memory>

#include "engine/fem/lu_factors.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace {

using namespace engine;

struct Channel {
  Mesh mesh;
  FluidSolver fluid;
  Channel()
      : mesh(make_half_channel([] {
          ChannelMeshParams p;
          p.h = 1.0 / 16;
          return p;
        }())),
        fluid(mesh, FluidParams{}, [] {
          ChannelBoundaryOptions bc;
          bc.inlet_pressure = [](double) { return 500.0; };
          return channel_boundaries(bc);
        }()) {
    fluid.set_velocity([](const Point& x) { return Vector2(30.0 * x.y() * (2.0 - x.y()), 0.0); }, 0.0);
    fluid.assemble(1e-3, 1e-3);
  }
};

// Both halves are UMFPACK's own triangular solves: composed they are its full solve, up to the
// rounding of the separate scaling (1e-13 relative).
TEST(LuFactors, TheSplitSolveComposesToTheFullSolve) {
  Channel c;
  UmfpackLu lu;
  lu.factorise(c.fluid.matrix());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(c.fluid.matrix().rows(), -1.0, 2.0);
  Eigen::VectorXd full, t, split;
  lu.solve(b, full);
  lu.solve_lower(b, t);
  lu.solve_upper(t, split);
  EXPECT_LT((full - split).lpNorm<Eigen::Infinity>(), 1e-13 * full.lpNorm<Eigen::Infinity>());
}

// e_c^T A^{-1} e_r from the sparse solves against the full solve's column (A^{-1} e_r)_c, for rows
// and columns spread over the matrix; the same factors, other summation orders: 1e-11 relative to
// the column's size. And the solves reach only part of the factors (the point of them).
TEST(LuFactors, SparseSolvesGiveTheEntriesOfTheInverse) {
  Channel c;
  UmfpackLu lu;
  lu.factorise(c.fluid.matrix());
  LuFactors factors(lu);
  const int n = factors.size();
  ASSERT_EQ(n, c.fluid.matrix().rows());
  std::vector<int> dofs;
  for (int k = 0; k < 12; ++k) dofs.push_back((k * 7919) % n);
  std::vector<SparseVector> upper;
  for (int column : dofs) upper.push_back(factors.upper_row(column));
  double reached = 0.0;
  for (int row : dofs) {
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(n), column_of_inverse;
    unit[row] = 1.0;
    lu.solve(unit, column_of_inverse);
    const SparseVector v = factors.lower_column(row);
    reached += double(v.index.size()) / dofs.size();
    std::vector<double> dense(n, 0.0);
    for (std::size_t k = 0; k < v.index.size(); ++k) dense[v.index[k]] = v.value[k];
    for (std::size_t j = 0; j < dofs.size(); ++j)
      EXPECT_NEAR(upper[j].dot(dense.data()), column_of_inverse[dofs[j]],
                  1e-11 * column_of_inverse.lpNorm<Eigen::Infinity>())
          << "row " << row << " column " << dofs[j];
  }
  std::printf("mean entries reached by L^{-1} e_r: %.0f of n = %d\n", reached, n);
  EXPECT_LT(reached, 0.5 * n);
}

// A refactorisation of another matrix of the same pattern (other values) keeps UMFPACK's symbolic
// analysis: a factor whose pattern is the same takes over the reaches found on the old one and
// skips the search. The vectors are those of factors
// built afresh, bit for bit (the same operations in the same order).
TEST(LuFactors, ARefactorisationOfTheSamePatternReusesTheReaches) {
  Channel c;
  UmfpackLu lu;
  lu.factorise(c.fluid.matrix());
  auto old_factors = std::make_unique<LuFactors>(lu);
  const int n = old_factors->size();
  std::vector<int> dofs;
  for (int k = 0; k < 12; ++k) dofs.push_back((k * 7919) % n);
  for (int dof : dofs) old_factors->lower_column(dof), old_factors->upper_row(dof);
  EXPECT_EQ(old_factors->reused_reaches(), 0);

  // Other values on the same pattern, near enough for UMFPACK to keep its pivots.
  SparseMatrix next = c.fluid.matrix();
  for (Eigen::Index k = 0; k < next.nonZeros(); ++k) next.valuePtr()[k] *= 1.0 + 1e-6 * double(k % 7);
  lu.factorise(next);
  ASSERT_EQ(lu.symbolic_analyses(), 1);
  LuFactors fresh(lu), reusing(lu);
  reusing.take_reaches_if_same_pattern(*old_factors);
  for (int dof : dofs) {
    const SparseVector a = fresh.lower_column(dof), b = reusing.lower_column(dof);
    EXPECT_EQ(a.index, b.index) << dof;
    EXPECT_EQ(a.value, b.value) << dof;
    const SparseVector u = fresh.upper_row(dof), w = reusing.upper_row(dof);
    EXPECT_EQ(u.index, w.index) << dof;
    EXPECT_EQ(u.value, w.value) << dof;
  }
  EXPECT_EQ(fresh.reused_reaches(), 0);
  // L keeps its pattern here (U does not, in this test: each factor is checked on its own).
  EXPECT_GE(reusing.reused_reaches(), static_cast<long>(dofs.size()));
}

}  // namespace
