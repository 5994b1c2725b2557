#include "engine/fluid/fluid_params.hpp"

#include <cmath>
#include <set>

#include "engine/common/errors.hpp"

namespace engine {

void validate(const FluidParams& params, const std::vector<BoundarySpec>& boundaries, const Mesh& mesh) {
  require(params.rho > 0.0, "fluid.rho", params.rho, "density must be positive");
  require(params.eta > 0.0, "fluid.eta", params.eta, "viscosity must be positive");
  require(params.pressure_stabilisation >= 0.0, "fluid.pressure_stabilisation", params.pressure_stabilisation,
          "must be non-negative");
  require(params.blowup_velocity > 0.0, "fluid.blowup_velocity", params.blowup_velocity, "must be positive");

  const auto& ls = params.linear_solver;
  require(ls.refactorisation_interval >= 1, "linear_solver.refactorisation_interval", ls.refactorisation_interval,
          "must be at least 1");
  require(ls.refactorise_above_iterations >= 0, "linear_solver.refactorise_above_iterations",
          ls.refactorise_above_iterations, "must be non-negative (0: off)");
  require(ls.refactorisation_cost >= 0.0 && std::isfinite(ls.refactorisation_cost), "linear_solver.refactorisation_cost",
          ls.refactorisation_cost, "must be finite and non-negative (0: off)");
  require(ls.krylov_tolerance > 0.0 && ls.krylov_tolerance < 1.0, "linear_solver.krylov_tolerance",
          ls.krylov_tolerance, "must lie in (0, 1)");
  require(ls.max_krylov_iterations >= 1, "linear_solver.max_krylov_iterations", ls.max_krylov_iterations,
          "must be at least 1");
  std::set<std::string> seen;
  for (const auto& b : boundaries) {
    if (!mesh.has_tag(b.tag)) {
      std::string tags;
      for (const auto& name : mesh.tag_names) tags += (tags.empty() ? "" : ", ") + name;
      throw InvalidInput("boundary condition tag", b.tag, "no such boundary in the mesh (tags: " + tags + ")");
    }
    if (!seen.insert(b.tag).second) throw InvalidInput("boundary condition tag", b.tag, "given twice");
    if (const auto* v = std::get_if<VelocityBoundary>(&b.condition); v && !v->velocity)
      throw InvalidInput("boundary '" + b.tag + "' velocity", "empty", "a velocity boundary needs g(x, t)");
  }
  for (const auto& name : mesh.tag_names)
    if (!seen.count(name)) throw InvalidInput("boundary conditions", name, "mesh boundary has no condition");
}

}  // namespace engine
