#include "engine/fluid/fluid_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "engine/common/errors.hpp"
#include "engine/fem/gmres.hpp"
#include "engine/common/stopwatch.hpp"
#include "engine/fluid/boundary_quadrature.hpp"

namespace engine {

namespace {


// Which velocity component is normal to a straight, axis-aligned boundary (0: x, 1: y).
int normal_component(const Mesh& mesh, int tag, const std::string& name) {
  int component = -1;
  for (const auto& e : mesh.boundary_edges) {
    if (e.tag != tag) continue;
    const Vector2 d = mesh.vertices[e.v[1]] - mesh.vertices[e.v[0]];
    const int c = std::abs(d.x()) <= 1e-12 * d.norm() ? 0 : (std::abs(d.y()) <= 1e-12 * d.norm() ? 1 : -2);
    if (c == -2 || (component >= 0 && c != component))
      throw InvalidInput("boundary '" + name + "'", "not axis-aligned",
                         "a symmetry or zero-tangential-velocity condition needs a straight boundary parallel to x or y");
    component = c;
  }
  return component;
}

}  // namespace

FluidSolver::FluidSolver(const Mesh& mesh, const FluidParams& params, std::vector<BoundarySpec> boundaries)
    : mesh_(mesh), params_(params), boundaries_(std::move(boundaries)), pattern_(mesh) {
  validate(params_, boundaries_, mesh_);
  boundary_of_tag_.assign(mesh_.tag_names.size(), -1);
  for (int k = 0; k < static_cast<int>(boundaries_.size()); ++k) boundary_of_tag_[mesh_.tag(boundaries_[k].tag)] = k;
  matrix_ = pattern_.make_matrix();
  state_ = Eigen::VectorXd::Zero(pattern_.size());
  previous_state_ = Eigen::VectorXd::Zero(pattern_.size());
  rhs_ = Eigen::VectorXd::Zero(pattern_.size());
  projected_gradient_ = Eigen::VectorXd::Zero(2 * mesh_.num_vertices());
  build_dirichlet_dofs();
}

void FluidSolver::exclude_from_pressure_projection(std::vector<char> triangles) {
  if (!triangles.empty() && static_cast<int>(triangles.size()) != mesh_.num_triangles())
    throw InvalidInput("pressure projection exclusion size", std::to_string(triangles.size()),
                       "expected one flag per triangle (" + std::to_string(mesh_.num_triangles()) + ")");
  projection_excluded_ = std::move(triangles);
}

void FluidSolver::project_pressure_gradient() {
  projected_gradient_.setZero();
  if (params_.pressure_stabilisation_form != PressureStabilisationForm::projected) return;
  projected_vertex_.assign(mesh_.num_vertices(), 0);
  // Weighted by the stabilisation's own weight c_K |K|, so that grad p - xi is nearly orthogonal
  // to xi in the inner product S uses.
  const KernelParams kp = kernel_params(assembled_inv_dt_);
  std::vector<double> weight(mesh_.num_vertices(), 0.0);
  for (int t = 0; t < mesh_.num_triangles(); ++t) {
    if (!projection_excluded_.empty() && projection_excluded_[t]) continue;
    const auto& tri = mesh_.triangles[t];
    const auto k = P1Triangle::of(mesh_, t);
    Vector2 grad_p = Vector2::Zero();
    for (int a = 0; a < 3; ++a) grad_p += state_[dof::index(tri[a], dof::p)] * k.gradient[a];
    const double w = pressure_stabilisation_weight(k, kp) * k.area;
    for (int a = 0; a < 3; ++a) {
      projected_gradient_.segment<2>(2 * tri[a]) += w * grad_p;
      weight[tri[a]] += w;
    }
  }
  for (int v = 0; v < mesh_.num_vertices(); ++v)
    if (weight[v] > 0.0) {
      projected_gradient_.segment<2>(2 * v) /= weight[v];
      projected_vertex_[v] = 1;
    }
}

std::optional<Vector2> FluidSolver::projected_gradient_at(int vertex) const {
  if (projected_vertex_.empty() || !projected_vertex_[vertex]) return std::nullopt;
  return Vector2(projected_gradient_.segment<2>(2 * vertex));
}

Vector2 FluidSolver::projected_gradient_on(int t) const {
  if (params_.pressure_stabilisation_form != PressureStabilisationForm::projected ||
      (!projection_excluded_.empty() && projection_excluded_[t]))
    return Vector2::Zero();
  const auto& tri = mesh_.triangles[t];
  return (projected_gradient_.segment<2>(2 * tri[0]) + projected_gradient_.segment<2>(2 * tri[1]) +
          projected_gradient_.segment<2>(2 * tri[2])) / 3.0;
}

void FluidSolver::build_dirichlet_dofs() {
  // Priority where conditions meet at a corner: no-slip > prescribed velocity > one component.
  const int n = pattern_.size();
  std::vector<int> priority(n, 0), source(n, -1);
  auto constrain = [&](int dof, int level, int boundary) {
    if (level > priority[dof]) {
      priority[dof] = level;
      source[dof] = boundary;
    }
  };
  for (int k = 0; k < static_cast<int>(boundaries_.size()); ++k) {
    const auto& spec = boundaries_[k];
    const int tag = mesh_.tag(spec.tag);
    const auto vertices = mesh_.boundary_vertices(tag);
    int level = 0, component = -1;  // component -1: both
    if (std::holds_alternative<NoSlipBoundary>(spec.condition)) {
      level = 3;
    } else if (std::holds_alternative<VelocityBoundary>(spec.condition)) {
      level = 2;
    } else if (std::holds_alternative<SymmetryBoundary>(spec.condition)) {
      level = 1;
      component = normal_component(mesh_, tag, spec.tag);
    } else if (std::get<TractionBoundary>(spec.condition).zero_tangential_velocity) {
      level = 1;
      component = 1 - normal_component(mesh_, tag, spec.tag);
    }
    if (level == 0) continue;
    for (int v : vertices)
      for (int c = 0; c < 2; ++c)
        if (component < 0 || component == c) constrain(dof::index(v, c), level, k);
  }
  is_dirichlet_.assign(n, 0);
  dirichlet_slot_.assign(n, -1);
  dirichlet_.clear();
  for (int i = 0; i < n; ++i)
    if (source[i] >= 0) {
      is_dirichlet_[i] = 1;
      dirichlet_slot_[i] = static_cast<int>(dirichlet_.size());
      dirichlet_.push_back({i, source[i]});
    }
  dirichlet_rhs_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dirichlet_.size()));

  dirichlet_rows_.clear();
  const int* outer = matrix_.outerIndexPtr();
  const int* inner = matrix_.innerIndexPtr();
  for (int column = 0; column < matrix_.cols(); ++column)
    for (int k = outer[column]; k < outer[column + 1]; ++k)
      if (is_dirichlet_[inner[k]]) dirichlet_rows_.push_back({k, dirichlet_slot_[inner[k]], column, inner[k] == column, 0.0});
}

double FluidSolver::dirichlet_value(const DirichletDof& d, double t) const {
  const auto* velocity = std::get_if<VelocityBoundary>(&boundaries_[d.boundary].condition);
  if (!velocity) return 0.0;
  const int vertex = d.dof / dof::per_vertex;
  return velocity->velocity(mesh_.vertices[vertex], t)[d.dof % dof::per_vertex];
}

KernelParams FluidSolver::kernel_params(double inv_dt) const {
  KernelParams k;
  k.rho = params_.rho;
  k.eta = params_.eta;
  k.inv_dt = inv_dt;
  k.viscous_form = params_.viscous_form;
  k.convection = params_.convection;
  k.supg = params_.supg;
  k.supg_time_scale = params_.supg_time_scale;
  k.pressure_stabilisation = params_.pressure_stabilisation;
  return k;
}

void FluidSolver::set_state(const Eigen::VectorXd& state, double time) {
  if (state.size() != state_.size())
    throw InvalidInput("fluid state size", std::to_string(state.size()),
                       "expected " + std::to_string(state_.size()) + " (3 per vertex)");
  state_ = state;
  time_ = time;
  previous_dt_ = 0.0;
}

void FluidSolver::set_velocity(const std::function<Vector2(const Point&)>& u0, double time) {
  state_.setZero();
  for (int v = 0; v < mesh_.num_vertices(); ++v) {
    const Vector2 u = u0(mesh_.vertices[v]);
    state_[dof::index(v, dof::ux)] = u.x();
    state_[dof::index(v, dof::uy)] = u.y();
  }
  time_ = time;
  previous_dt_ = 0.0;
}

void FluidSolver::set_time_history(double dt) {
  // BDF2 needs u^{n-1} one step of the same dt back; otherwise (first step, new dt, steady) Euler.
  const bool second_order = params_.time_scheme == TimeScheme::bdf2 && dt > 0.0 && previous_dt_ > 0.0 &&
                            std::abs(dt - previous_dt_) <= 1e-12 * dt;
  assembled_step_dt_ = dt;
  assembled_time_coefficient_ = second_order ? 1.5 : 1.0;
  if (!second_order) return;  // w = h = u^n: state_ itself (advection_velocity(), time_history())
  extrapolated_ = 2.0 * state_ - previous_state_;
  history_ = 2.0 * state_ - 0.5 * previous_state_;
}

void FluidSolver::assemble_system(double t_new, double inv_dt) {
  const auto start = Clock::now();
  time_of_assembly_ = t_new;
  project_pressure_gradient();
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
  rhs_.setZero();
  KernelParams kp = kernel_params(inv_dt);
  kp.time_coefficient = assembled_time_coefficient_;
  Matrix9 local;
  Vector9 b;
  const Eigen::VectorXd& w_field = advection_velocity();
  const Eigen::VectorXd& h_field = time_history();
  const bool projected = params_.pressure_stabilisation_form == PressureStabilisationForm::projected;
  for (int t = 0; t < mesh_.num_triangles(); ++t) {
    const auto& tri = mesh_.triangles[t];
    std::array<Vector2, 3> w, h;
    for (int a = 0; a < 3; ++a) {
      w[a] = Vector2(w_field[dof::index(tri[a], dof::ux)], w_field[dof::index(tri[a], dof::uy)]);
      h[a] = Vector2(h_field[dof::index(tri[a], dof::ux)], h_field[dof::index(tri[a], dof::uy)]);
    }
    const P1Triangle k = P1Triangle::of(mesh_, t);
    element_system(k, w, h, kp, local, b);
    pattern_.add(matrix_, t, local);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 2; ++c) rhs_[dof::index(tri[a], c)] += b[3 * a + c];
    if (!projected) continue;
    // The continuity rows' c_K (xi, grad q)_K, exact for linear xi.
    const Vector2 xi = projected_gradient_on(t);
    const double c = pressure_stabilisation_weight(k, kp) * k.area;
    for (int a = 0; a < 3; ++a) rhs_[dof::index(tri[a], dof::p)] += c * xi.dot(k.gradient[a]);
  }

  for (const auto& edge : mesh_.boundary_edges) {
    const auto* traction = std::get_if<TractionBoundary>(&boundaries_[boundary_of_tag_[edge.tag]].condition);
    if (!traction) continue;
    const EdgeQuadrature q(mesh_, edge);
    const double pressure = traction->pressure ? traction->pressure(t_new) : 0.0;
    for (const auto& g : q.points) {
      Vector2 h = -pressure * q.normal;
      if (traction->traction) h += traction->traction(g.x, t_new);
      for (int a = 0; a < 2; ++a)
        for (int i = 0; i < 2; ++i) rhs_[dof::index(edge.v[a], i)] += g.weight * g.shape[a] * h[i];
      if (traction->backflow_stabilisation && params_.convection) {
        const double inflow = std::min(q.value(w_field, g, edge).dot(q.normal), 0.0);
        const double coefficient = -0.5 * params_.rho * inflow * g.weight;
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b)
            for (int i = 0; i < 2; ++i)
              matrix_.coeffRef(dof::index(edge.v[a], i), dof::index(edge.v[b], i)) +=
                  coefficient * g.shape[a] * g.shape[b];
      }
    }
  }
  times_.assembly += seconds_since(start);
}

void FluidSolver::apply_dirichlet(double t_new) {
  const auto start = Clock::now();
  // Save the original Dirichlet rows (their residual is the reaction force), then replace
  // each by an identity row. The entries' positions are fixed with the pattern.
  double* values = matrix_.valuePtr();
  for (auto& entry : dirichlet_rows_) {
    entry.value = values[entry.position];
    values[entry.position] = entry.diagonal ? 1.0 : 0.0;
  }
  for (int s = 0; s < static_cast<int>(dirichlet_.size()); ++s) {
    dirichlet_rhs_[s] = rhs_[dirichlet_[s].dof];
    rhs_[dirichlet_[s].dof] = dirichlet_value(dirichlet_[s], t_new);
  }
  times_.assembly += seconds_since(start);
}

void FluidSolver::assemble(double t_new, double dt) {
  require(dt > 0.0, "time step dt", dt, "must be positive");
  set_time_history(dt);
  assemble_system(t_new, 1.0 / dt);
  apply_dirichlet(t_new);
  assembled_inv_dt_ = 1.0 / dt;
  factorisation_is_current_ = false;
}

void FluidSolver::assemble_steady() {
  set_time_history(0.0);
  assemble_system(time_, 0.0);
  apply_dirichlet(time_);
  assembled_inv_dt_ = 0.0;
  factorisation_is_current_ = false;
}

void FluidSolver::factorise() {
  const auto start = Clock::now();
  lu_.factorise(matrix_);
  factorisation_is_current_ = true;
  ++counts_.factorisations;
  times_.factorisation += seconds_since(start);
}

Eigen::VectorXd FluidSolver::solve(const Eigen::VectorXd& rhs) {
  const auto start = Clock::now();
  Eigen::VectorXd x;
  if (!factorisation_is_current_ && lu_.factorised()) {
    const auto& ls = params_.linear_solver;
    const KrylovResult r = gmres(matrix_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
                                 ls.krylov_tolerance, ls.max_krylov_iterations);
    ++counts_.krylov_solves;
    counts_.krylov_iterations += r.iterations;
    if (r.converged) {
      times_.solve += seconds_since(start);
      return x;
    }
    ++counts_.krylov_fallbacks;
  }
  if (!factorisation_is_current_) factorise();
  lu_.solve(rhs, x);
  refine(matrix_, rhs, x, [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.solve(v, z); },
         params_.linear_solver.krylov_tolerance);
  ++counts_.direct_solves;
  times_.solve += seconds_since(start);
  return x;
}

std::vector<double> FluidSolver::checkpoint_data() const {
  std::vector<double> data;
  data.reserve(2 * static_cast<std::size_t>(state_.size()) + 3);
  data.push_back(time_);
  data.push_back(static_cast<double>(steps_));
  data.insert(data.end(), state_.data(), state_.data() + state_.size());
  if (params_.time_scheme == TimeScheme::bdf2) {
    data.push_back(previous_dt_);
    data.insert(data.end(), previous_state_.data(), previous_state_.data() + previous_state_.size());
  }
  return data;
}

void FluidSolver::restore_checkpoint_data(std::span<const double> data) {
  const bool bdf2 = params_.time_scheme == TimeScheme::bdf2;
  const std::size_t size = static_cast<std::size_t>(state_.size());
  const std::size_t expected = bdf2 ? 2 * size + 3 : size + 2;
  if (data.size() != expected)
    throw InvalidInput("fluid checkpoint size", std::to_string(data.size()),
                       "expected " + std::to_string(expected) + " (time, steps and 3 values per vertex of a " +
                           std::to_string(mesh_.num_vertices()) + "-vertex mesh" +
                           (bdf2 ? "; BDF2: and the last dt with the state before it)" : ")"));
  if (bdf2 && !(data[size + 2] >= 0.0 && std::isfinite(data[size + 2])))
    throw InvalidInput("fluid checkpoint last dt", to_text(data[size + 2]), "must be finite and non-negative");
  const double steps = data[1];
  if (!(steps >= 0.0 && steps <= 9.0e15 && steps == std::floor(steps)))
    throw InvalidInput("fluid checkpoint steps", to_text(steps), "must be a non-negative integer");
  if (!std::isfinite(data[0])) throw InvalidInput("fluid checkpoint time", to_text(data[0]), "must be finite");
  time_ = data[0];
  steps_ = static_cast<long>(steps);
  const auto begin = data.begin() + 2;
  std::copy(begin, begin + static_cast<std::ptrdiff_t>(size), state_.data());
  previous_dt_ = 0.0;
  if (bdf2) {
    previous_dt_ = data[size + 2];
    std::copy(begin + static_cast<std::ptrdiff_t>(size) + 1, data.end(), previous_state_.data());
  }
}

void FluidSolver::request_refactorisation() {
  lu_.reset();
  factorisation_is_current_ = false;
}

bool FluidSolver::refactorises_at(long n) const {
  return (n - 1) % params_.linear_solver.refactorisation_interval == 0;
}

void FluidSolver::check_finite_and_bounded(const Eigen::VectorXd& solution, double t_new) const {
  const auto where = [&](int v) {
    const Point& x = mesh_.vertices[v];
    return " at vertex " + std::to_string(v) + " (" + to_text(x.x()) + ", " + to_text(x.y()) + ")";
  };
  double max_speed = 0.0;
  int max_vertex = 0;
  for (int v = 0; v < mesh_.num_vertices(); ++v) {
    const double ux = solution[dof::index(v, dof::ux)], uy = solution[dof::index(v, dof::uy)];
    if (!std::isfinite(ux) || !std::isfinite(uy)) throw Divergence(t_new, steps_ + 1, "velocity is not finite" + where(v));
    if (!std::isfinite(solution[dof::index(v, dof::p)]))
      throw Divergence(t_new, steps_ + 1, "pressure is not finite" + where(v));
    const double speed = std::hypot(ux, uy);
    if (speed > max_speed) {
      max_speed = speed;
      max_vertex = v;
    }
  }
  if (max_speed > params_.blowup_velocity)
    throw Divergence(t_new, steps_ + 1,
                     "max |u| = " + to_text(max_speed) + " cm/s" + where(max_vertex) +
                         " exceeds the blow-up limit fluid.blowup_velocity = " + to_text(params_.blowup_velocity));
}

const EnergyBudget& FluidSolver::accept(const Eigen::VectorXd& solution, double t_new, double constraint_power,
                                        const EnergyCorrection* correction) {
  check_finite_and_bounded(solution, t_new);
  const auto start = Clock::now();
  energy_ = evaluate_energy(solution, assembled_inv_dt_, constraint_power);
  if (correction) {
    energy_.pressure_stabilisation -= correction->stabilisation_replaced;
    energy_.pressure_stabilisation_cut_minus = correction->stabilisation_cut_minus;
    energy_.pressure_stabilisation_cut_plus = correction->stabilisation_cut_plus;
    energy_.supg_work += correction->supg_work;
    for (const auto& [boundary, power] : correction->reaction_power) energy_.boundaries[boundary].reaction_power += power;
  }
  times_.diagnostics += seconds_since(start);
  if (params_.time_scheme == TimeScheme::bdf2) {
    previous_state_ = state_;
    previous_dt_ = assembled_step_dt_;  // 0 after a steady solve: no history
  }
  state_ = solution;
  time_ = t_new;
  ++steps_;
  return energy_;
}

const EnergyBudget& FluidSolver::step(double t_new, double dt) {
  assemble(t_new, dt);
  if (refactorises_at(steps_ + 1) || !lu_.factorised()) factorise();
  const Eigen::VectorXd solution = solve(rhs_);
  return accept(solution, t_new);
}

SteadyResult FluidSolver::solve_steady(const SteadyParams& params) {
  require(params.tolerance > 0.0, "steady.tolerance", params.tolerance, "must be positive");
  require(params.max_iterations >= 1, "steady.max_iterations", params.max_iterations, "must be at least 1");
  require(params.pseudo_dt >= 0.0, "steady.pseudo_dt", params.pseudo_dt, "must be non-negative");
  const double inv_dt = params.pseudo_dt > 0.0 ? 1.0 / params.pseudo_dt : 0.0;
  // The projected stabilisation lags xi by one iterate: a Stokes solve then iterates too.
  const bool same_matrix = !params_.convection && inv_dt == 0.0;  // Stokes: only the projection's rhs changes
  const bool linear = same_matrix && params_.pressure_stabilisation_form == PressureStabilisationForm::full;
  SteadyResult result;
  for (result.iterations = 1; result.iterations <= params.max_iterations; ++result.iterations) {
    if (inv_dt > 0.0) {
      set_time_history(0.0);  // pseudo time: Euler, and no history for a later step
      assemble_system(time_, inv_dt);
      apply_dirichlet(time_);
      assembled_inv_dt_ = inv_dt;
      factorisation_is_current_ = false;
    } else {
      assemble_steady();
    }
    // The first factors serve every iterate of a matrix that does not change: bit for bit the
    // same assembly, so they are the current matrix's factors.
    if (result.iterations == 1 || !same_matrix)
      factorise();
    else
      factorisation_is_current_ = true;
    const Eigen::VectorXd solution = solve(rhs_);
    double change = 0.0, size = 0.0;
    for (int v = 0; v < mesh_.num_vertices(); ++v)
      for (int c = 0; c < 2; ++c) {
        const int i = dof::index(v, c);
        change = std::max(change, std::abs(solution[i] - state_[i]));
        size = std::max(size, std::abs(solution[i]));
      }
    result.change = size > 0.0 ? change / size : change;
    accept(solution, time_);
    if (linear || result.change <= params.tolerance) return result;
  }
  throw Error("steady solve did not converge in steady.max_iterations = " + std::to_string(params.max_iterations) +
              " iterations (last relative change " + to_text(result.change) + ", tolerance " +
              to_text(params.tolerance) + ")");
}

double FluidSolver::flow_rate(const std::string& tag) const {
  const int id = mesh_.tag(tag);
  double q = 0.0;
  for (const auto& edge : mesh_.boundary_edges)
    if (edge.tag == id) q += EdgeQuadrature(mesh_, edge).flow_rate(state_, edge);
  return q;
}

Eigen::VectorXd FluidSolver::velocity_component(int component) const {
  Eigen::VectorXd u(mesh_.num_vertices());
  for (int v = 0; v < mesh_.num_vertices(); ++v) u[v] = state_[dof::index(v, component)];
  return u;
}

Eigen::VectorXd FluidSolver::pressure() const { return velocity_component(dof::p); }

std::vector<double> FluidSolver::velocity_field() const {
  std::vector<double> u(2 * static_cast<std::size_t>(mesh_.num_vertices()));
  for (int v = 0; v < mesh_.num_vertices(); ++v) {
    u[2 * v] = state_[dof::index(v, dof::ux)];
    u[2 * v + 1] = state_[dof::index(v, dof::uy)];
  }
  return u;
}

std::vector<double> FluidSolver::vorticity() const {
  std::vector<double> sum(mesh_.num_vertices(), 0.0), weight(mesh_.num_vertices(), 0.0);
  for (int t = 0; t < mesh_.num_triangles(); ++t) {
    const auto k = P1Triangle::of(mesh_, t);
    const auto& tri = mesh_.triangles[t];
    double omega = 0.0;
    for (int a = 0; a < 3; ++a)
      omega += k.gradient[a].x() * state_[dof::index(tri[a], dof::uy)] -
               k.gradient[a].y() * state_[dof::index(tri[a], dof::ux)];
    for (int a = 0; a < 3; ++a) {
      sum[tri[a]] += k.area * omega;
      weight[tri[a]] += k.area;
    }
  }
  for (int v = 0; v < mesh_.num_vertices(); ++v) sum[v] /= weight[v];
  return sum;
}

}  // namespace engine
