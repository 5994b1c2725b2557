#include "engine/run/steady_valve.hpp"

#include "engine/common/errors.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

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
  fluid.assemble_steady();
  const PressureEnrichment enrichment(fluid, surface, params.closed_surface, params.enrichment);
  ConstrainedSolver constrained;
  const Eigen::VectorXd at_rest = Eigen::VectorXd::Zero(2 * s.interpolation.size());
  const ConstrainedSolution solution = constrained.solve(fluid, s.interpolation, at_rest, Refactorise::always, &enrichment);
  fluid.accept(solution.state, fluid.time(), solution.constraint_power, &solution.energy_correction);
  s.enriched_unknowns = enrichment.size();
  s.multipliers = solution.multipliers;
  s.load = surface_load(s.interpolation, s.multipliers, params.moment_centre);
  return s;
}

}  // namespace engine
