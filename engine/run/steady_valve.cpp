#include "engine/run/steady_valve.hpp"

#include "engine/common/errors.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

namespace {
constexpr int kProjectionIterations = 200;
constexpr double kProjectionTolerance = 1e-10;  // on max|x^{k+1} - x^k| / max|x^{k+1}|, velocity and pressure
}  // namespace

SteadyValveSolution solve_steady_valve(FluidSolver& fluid, const Structure& structure, const FsiParams& params) {
  if (fluid.params().convection)
    throw InvalidInput("fluid.convection", "true", "the steady solve past a valve is Stokes flow: turn convection off");
  if (structure.responds_to_load())
    throw InvalidInput("valve.mode", "free", "a steady solve needs a leaflet at rest (fixed)");
  const Mesh& mesh = fluid.mesh();
  const PointLocator locator(mesh);
  const std::vector<Point> surface = structure.surface(structure.state());
  const SurfaceSampling sampling = sample_surface(surface, params.closed_surface, mesh, locator, params.spacing_factor);
  SteadyValveSolution s;
  s.interpolation = interpolate_at(place_points(surface, sampling), mesh, locator);
  s.multiplier_conditioning = check_multiplier_conditioning(s.interpolation, fluid.is_dirichlet());
  // The projected pressure stabilisation lags its projection by one solve: iterate until the state
  // settles (the matrix does not change, so the first factorisation serves every iterate).
  const bool projected = fluid.params().pressure_stabilisation_form == PressureStabilisationForm::projected;
  if (projected) fluid.exclude_from_pressure_projection(cut_triangle_flags(mesh, surface, params.closed_surface));
  ConstrainedSolver constrained;
  const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(2 * s.interpolation.size());
  const int max_iterations = projected ? kProjectionIterations : 1;
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    fluid.assemble_steady();
    const PressureEnrichment enrichment(fluid, surface, params.closed_surface, params.enrichment);
    const ConstrainedSolution solution = constrained.solve(
        fluid, s.interpolation, at_rest, iteration == 1 ? Refactorise::always : Refactorise::if_needed, &enrichment);
    const double change = (solution.state - fluid.state()).lpNorm<Eigen::Infinity>();
    const double size = solution.state.lpNorm<Eigen::Infinity>();
    fluid.accept(solution.state, fluid.time(), solution.constraint_power, &solution.energy_correction);
    s.enriched_unknowns = enrichment.size();
    s.multipliers = solution.multipliers;
    s.projection_iterations = iteration;
    if (!projected || change <= kProjectionTolerance * size) break;
    if (iteration == max_iterations)
      throw Error("steady solve past the valve: the projected pressure stabilisation did not settle in " +
                  std::to_string(max_iterations) + " iterations (last relative change " + to_text(change / size) + ")");
  }
  s.load = surface_load(s.interpolation, s.multipliers, params.moment_centre);
  return s;
}

}  // namespace engine
