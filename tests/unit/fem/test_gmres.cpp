// GMRES (engine/fem/gmres) preconditioned by a stale LU, as the solvers use it: from zero and
// warm-started from a guess, on the channel's Oseen matrix at h = 1/16.
#include <gtest/gtest.h>

#include "engine/fem/gmres.hpp"
#include "engine/fem/umfpack_lu.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace {

using namespace engine;

TEST(Gmres, AWarmStartMeetsTheSameToleranceInFewerIterations) {
  ChannelMeshParams p;
  p.h = 1.0 / 16;
  const Mesh mesh = make_half_channel(p);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = [](double) { return 500.0; };
  FluidSolver fluid(mesh, FluidParams{}, channel_boundaries(bc));
  // The preconditioner factorises the Oseen matrix about one flow, GMRES solves about another.
  fluid.set_velocity([](const Point& x) { return Vector2(20.0 * x.y() * (2.0 - x.y()), 0.0); }, 0.0);
  fluid.assemble(1e-3, 1e-3);
  UmfpackLu stale;
  stale.factorise(fluid.matrix());
  fluid.set_velocity([](const Point& x) { return Vector2(30.0 * x.y() * (2.0 - x.y()), 0.0); }, 0.0);
  fluid.assemble(1e-3, 1e-3);
  const SparseMatrix& a = fluid.matrix();
  const Eigen::VectorXd& b = fluid.rhs();
  const auto m = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { stale.solve(r, z); };
  const double tolerance = 1e-12;

  Eigen::VectorXd cold;
  const KrylovResult from_zero = gmres(a, b, cold, m, tolerance, 30);
  ASSERT_TRUE(from_zero.converged);
  EXPECT_LE((b - a * cold).norm(), 10 * tolerance * b.norm());  // the true residual, as claimed

  // A guess off by 1e-4 relative: the same tolerance on |b - A x| / |b|, fewer iterations.
  Eigen::VectorXd warm = cold + 1e-4 * cold.norm() / std::sqrt(double(cold.size())) * Eigen::VectorXd::Ones(cold.size());
  const KrylovResult from_guess = gmres(a, b, warm, m, tolerance, 30, true);
  ASSERT_TRUE(from_guess.converged);
  EXPECT_LE((b - a * warm).norm(), 10 * tolerance * b.norm());
  EXPECT_LT(from_guess.iterations, from_zero.iterations);
  std::printf("GMRES iterations: %d from zero, %d from a guess off by 1e-4\n", from_zero.iterations,
              from_guess.iterations);

  // The solution itself as the guess: nothing to do.
  Eigen::VectorXd exact = cold;
  const KrylovResult none = gmres(a, b, exact, m, tolerance, 30, true);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(exact, cold);
  // Without from_guess the x passed in is ignored.
  Eigen::VectorXd ignored = Eigen::VectorXd::Constant(cold.size(), 1e6);
  const KrylovResult ignoring = gmres(a, b, ignored, m, tolerance, 30);
  EXPECT_EQ(ignoring.iterations, from_zero.iterations);
}

}  // namespace
