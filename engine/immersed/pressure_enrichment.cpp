#include "engine/immersed/pressure_enrichment.hpp"

#include <algorithm>
#include <map>

#include "engine/fem/dof_layout.hpp"

namespace engine {

namespace {

// Centroid of the triangle the pieces partition.
Point centroid_of(const CutElement& e) {
  Point sum = Point::Zero();
  double area = 0.0;
  for (const SubTriangle& t : e.pieces) {
    sum += t.area * t.centroid;
    area += t.area;
  }
  return sum / area;
}

// phi_a(x) on a P1 triangle: 1/3 at the centroid, gradient g_a.
double shape(const P1Triangle& k, const Point& centroid, int a, const Point& x) {
  return 1.0 / 3.0 + k.gradient[a].dot(x - centroid);
}

double factor(const SubTriangle& t, const CutElement& e, int a) { return t.side - e.vertex_side[a]; }

void sort_and_merge(std::vector<PressureEnrichment::Entry>& entries) {
  std::sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) {
    return x.column != y.column ? x.column < y.column : x.row < y.row;
  });
  std::size_t out = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (out > 0 && entries[out - 1].column == entries[i].column && entries[out - 1].row == entries[i].row)
      entries[out - 1].value += entries[i].value;
    else
      entries[out++] = entries[i];
  }
  entries.resize(out);
}

std::array<Vector2, 3> velocities(const Eigen::VectorXd& state, const std::array<int, 3>& tri) {
  std::array<Vector2, 3> u;
  for (int a = 0; a < 3; ++a) u[a] = Vector2(state[dof::index(tri[a], dof::ux)], state[dof::index(tri[a], dof::uy)]);
  return u;
}

// xi at the vertices of the cut triangles: the fluid's where a projected triangle touches the
// vertex; elsewhere (a wall vertex whose triangles are all cut) the mean of the fluid's xi at the
// vertices that share a cut triangle with it on its side; none: absent.
std::map<int, Vector2> vertex_gradients(const FluidSolver& fluid, const CutMesh& cut) {
  const auto& triangles = fluid.mesh().triangles;
  std::map<int, Vector2> xi;
  std::map<int, std::pair<Vector2, int>> filled;  // vertex -> (sum, count)
  for (const CutElement& e : cut.elements) {
    const auto& tri = triangles[e.triangle];
    for (int a = 0; a < 3; ++a) {
      if (const auto at = fluid.projected_gradient_at(tri[a])) {
        xi[tri[a]] = *at;
        continue;
      }
      auto& [sum, count] = filled.try_emplace(tri[a], Vector2::Zero(), 0).first->second;
      for (int b = 0; b < 3; ++b)
        if (const auto at = fluid.projected_gradient_at(tri[b]); at && e.vertex_side[b] == e.vertex_side[a]) {
          sum += *at;
          ++count;
        }
    }
  }
  for (const auto& [vertex, sum_count] : filled)
    if (sum_count.second > 0) xi[vertex] = sum_count.first / sum_count.second;
  return xi;
}

// xi_s of each side of a cut triangle: the mean of xi at its vertices on side s (none: zero, the
// full form on that side).
std::array<Vector2, 2> side_gradients(const std::map<int, Vector2>& xi_at, const std::array<int, 3>& tri,
                                      const CutElement& e) {
  std::array<Vector2, 2> xi{Vector2::Zero(), Vector2::Zero()};
  std::array<int, 2> count{0, 0};
  for (int a = 0; a < 3; ++a) {
    const auto at = xi_at.find(tri[a]);
    if (at == xi_at.end()) continue;
    xi[e.vertex_side[a]] += at->second;
    ++count[e.vertex_side[a]];
  }
  for (int s = 0; s < 2; ++s)
    if (count[s] > 0) xi[s] /= count[s];
  return xi;
}

}  // namespace

CutElementTerms cut_element_terms(const P1Triangle& k, const CutElement& e, const std::array<Vector2, 3>& w,
                                  const KernelParams& params) {
  CutElementTerms terms;
  terms.stab_mixed.setZero();
  terms.stab_enriched.setZero();
  for (auto& row : terms.supg)
    for (auto& entry : row) entry.setZero();  // Eigen vectors are not zero-initialised
  const Point centre = centroid_of(e);
  const double c = pressure_stabilisation_weight(k, params);
  const bool supg = params.convection && params.supg;
  const double tau = supg ? supg_tau(k, (w[0] + w[1] + w[2]) / 3.0, params) : 0.0;
  const auto& g = k.gradient;
  for (const SubTriangle& t : e.pieces) {
    Vector2 w_t = Vector2::Zero();
    for (int a = 0; a < 3; ++a) w_t += shape(k, centre, a, t.centroid) * w[a];
    for (int b = 0; b < 3; ++b) {
      const double fb = factor(t, e, b);
      if (fb == 0.0) continue;
      terms.integral[b] += fb * t.area * shape(k, centre, b, t.centroid);
      for (int a = 0; a < 3; ++a) {
        terms.stab_mixed(a, b) += c * t.area * fb * g[a].dot(g[b]);
        terms.stab_enriched(a, b) += c * t.area * factor(t, e, a) * fb * g[a].dot(g[b]);
        if (supg) terms.supg[a][b] += tau * t.area * fb * w_t.dot(g[a]) * g[b];
      }
    }
  }
  return terms;
}

PressureEnrichment::PressureEnrichment(const FluidSolver& fluid, const std::vector<Point>& surface, bool closed,
                                       const EnrichmentParams& params) {
  if (params.jump == PressureJump::none) return;
  const Mesh& mesh = fluid.mesh();
  cut_ = cut_mesh(mesh, surface, closed, params.tip_rule);
  element_of_triangle_.assign(mesh.num_triangles(), -1);
  const KernelParams kp = fluid.assembled_kernel_params();
  const auto& dirichlet = fluid.is_dirichlet();
  const bool projected = fluid.params().pressure_stabilisation_form == PressureStabilisationForm::projected;
  enriched_rhs_ = Eigen::VectorXd::Zero(size());
  const std::map<int, Vector2> xi_at = projected ? vertex_gradients(fluid, cut_) : std::map<int, Vector2>{};
  xi_side_.assign(cut_.elements.size(), {Vector2::Zero(), Vector2::Zero()});
  for (std::size_t i = 0; i < cut_.elements.size(); ++i) {
    const CutElement& e = cut_.elements[i];
    element_of_triangle_[e.triangle] = static_cast<int>(i);
    const auto& tri = mesh.triangles[e.triangle];
    const P1Triangle k = P1Triangle::of(mesh, e.triangle);
    const CutElementTerms terms = cut_element_terms(k, e, velocities(fluid.advection_velocity(), tri), kp);
    if (projected) {
      // c sum_T |T| (xi_s(T), grad q_T) in place of the fluid's c |K| (xi_K, grad q).
      const auto xi = xi_side_[i] = side_gradients(xi_at, tri, e);
      const double c = pressure_stabilisation_weight(k, kp);
      Vector2 weighted_xi = -k.area * fluid.projected_gradient_on(e.triangle);
      for (const SubTriangle& t : e.pieces) {
        weighted_xi += t.area * xi[t.side];
        for (int b = 0; b < 3; ++b) {
          const int eb = cut_.enriched_index[tri[b]];
          if (eb >= 0) enriched_rhs_[eb] += c * t.area * factor(t, e, b) * xi[t.side].dot(k.gradient[b]);
        }
      }
      for (int a = 0; a < 3; ++a)  // continuity rows are never Dirichlet rows (B's p rows neither)
        fluid_rhs_.emplace_back(dof::index(tri[a], dof::p), c * weighted_xi.dot(k.gradient[a]));
    }
    for (int b = 0; b < 3; ++b) {
      const int eb = cut_.enriched_index[tri[b]];
      for (int a = 0; a < 3; ++a) {
        const int ea = cut_.enriched_index[tri[a]];
        // Column e_b: momentum rows -(psi_b, div v) + SUPG, continuity rows S(phi_a, psi_b).
        if (eb >= 0) {
          for (int i = 0; i < 2; ++i) {
            const int row = dof::index(tri[a], i);
            if (!dirichlet[row])
              b_.push_back({eb, row, -k.gradient[a][i] * terms.integral[b] + terms.supg[a][b][i]});
          }
          b_.push_back({eb, dof::index(tri[a], dof::p), terms.stab_mixed(a, b)});
          if (ea >= 0) d_.push_back({eb, ea, terms.stab_enriched(a, b)});
        }
        // Row e_a, fluid column (b, .): (psi_a, div u) and S(psi_a, phi_b).
        if (ea >= 0) {
          for (int i = 0; i < 2; ++i) c_.push_back({dof::index(tri[b], i), ea, k.gradient[b][i] * terms.integral[a]});
          c_.push_back({dof::index(tri[b], dof::p), ea, terms.stab_mixed(b, a)});
        }
      }
    }
  }
  sort_and_merge(b_);
  sort_and_merge(c_);
  sort_and_merge(d_);
}

EnergyCorrection PressureEnrichment::energy_correction(const FluidSolver& fluid, const Eigen::VectorXd& u_new,
                                                       const Eigen::VectorXd& enriched) const {
  EnergyCorrection correction;
  if (cut_.elements.empty()) return correction;
  const Mesh& mesh = fluid.mesh();
  const KernelParams kp = fluid.assembled_kernel_params();
  const bool supg = kp.convection && kp.supg;
  std::map<int, double> reaction;  // boundary index -> power
  for (std::size_t i = 0; i < cut_.elements.size(); ++i) {
    const CutElement& e = cut_.elements[i];
    const auto& tri = mesh.triangles[e.triangle];
    const P1Triangle k = P1Triangle::of(mesh, e.triangle);
    const Point centre = centroid_of(e);
    const double c = pressure_stabilisation_weight(k, kp);
    std::array<double, 3> jump{};
    Vector2 grad_p = Vector2::Zero();
    Eigen::Matrix2d grad_u = Eigen::Matrix2d::Zero();
    const std::array<Vector2, 3> u = velocities(u_new, tri), w = velocities(fluid.advection_velocity(), tri);
    for (int a = 0; a < 3; ++a) {
      const int ea = cut_.enriched_index[tri[a]];
      jump[a] = ea >= 0 ? enriched[ea] : 0.0;
      grad_p += u_new[dof::index(tri[a], dof::p)] * k.gradient[a];
      grad_u += u[a] * k.gradient[a].transpose();
    }
    // What the fluid counted on K, and per piece c |T| (grad p_T - xi_s, grad p_T) (xi = 0: full).
    correction.stabilisation_replaced += c * k.area * (grad_p - fluid.projected_gradient_on(e.triangle)).dot(grad_p);
    const double tau = supg ? supg_tau(k, (w[0] + w[1] + w[2]) / 3.0, kp) : 0.0;
    for (const SubTriangle& t : e.pieces) {
      Vector2 grad_jump = Vector2::Zero();
      for (int a = 0; a < 3; ++a) grad_jump += factor(t, e, a) * jump[a] * k.gradient[a];
      const Vector2 grad_p_t = grad_p + grad_jump;
      const double s = c * t.area * (grad_p_t - xi_side_[i][t.side]).dot(grad_p_t);
      (t.side == 0 ? correction.stabilisation_cut_minus : correction.stabilisation_cut_plus) += s;
      if (!supg) continue;
      Vector2 w_t = Vector2::Zero();
      for (int a = 0; a < 3; ++a) w_t += shape(k, centre, a, t.centroid) * w[a];
      correction.supg_work += tau * t.area * (grad_u * w_t).dot(grad_jump);
    }
    // Dirichlet rows: their original equations hold the enriched columns too (the reactions).
    bool any = false;
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) any = any || fluid.dirichlet_boundary(dof::index(tri[a], i)) >= 0;
    if (!any) continue;
    const CutElementTerms terms = cut_element_terms(k, e, w, kp);
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) {
        const int dof = dof::index(tri[a], i);
        const int boundary = fluid.dirichlet_boundary(dof);
        if (boundary < 0) continue;
        double row = 0.0;
        for (int b = 0; b < 3; ++b) row += (-k.gradient[a][i] * terms.integral[b] + terms.supg[a][b][i]) * jump[b];
        reaction[boundary] += u_new[dof] * row;
      }
  }
  correction.reaction_power.assign(reaction.begin(), reaction.end());
  return correction;
}

std::optional<double> PressureEnrichment::pressure_at(const Mesh& mesh, const PointLocator& locator,
                                                      const Eigen::VectorXd& state, const Eigen::VectorXd& enriched,
                                                      const Point& x) const {
  const auto found = locator.locate(x);
  if (!found) return std::nullopt;
  const auto& tri = mesh.triangles[found->triangle];
  double p = 0.0;
  for (int a = 0; a < 3; ++a) p += found->barycentric[a] * state[dof::index(tri[a], dof::p)];
  if (element_of_triangle_.empty() || element_of_triangle_[found->triangle] < 0) return p;
  const CutElement& e = cut_.elements[element_of_triangle_[found->triangle]];
  double level = 0.0;
  for (int a = 0; a < 3; ++a) level += found->barycentric[a] * e.level[a];
  const int side = level > 0.0 ? 1 : 0;
  for (int a = 0; a < 3; ++a) {
    const int ea = cut_.enriched_index[tri[a]];
    if (ea >= 0) p += found->barycentric[a] * (side - e.vertex_side[a]) * enriched[ea];
  }
  return p;
}

}  // namespace engine
