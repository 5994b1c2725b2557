#pragma once
// Heaviside enrichment of the pressure across an embedded surface (issue 10; docs/numerics.md
// "Pressure enrichment"). On each cut triangle K the pressure gets, for every enriched vertex a
// of K, the function psi_a = (H - H_a) phi_a (shifted Heaviside, H in {0, 1}: psi_a vanishes at
// its own vertex, so nodal values stay the pressure on the node's own side, and the enriched
// unknown e_a is the jump p(side 1) - p(side 0) continued to the vertex). Every term the pressure
// enters is integrated on the sub-triangles of K (cut_geometry.hpp), exactly:
//   -(p, div v), (q, div u)      P1 velocity: div constant on K, int_T psi = (s_T - H_a) |T| phi_a(c_T)
//   S(p, q) per side             alpha h_K^2/eta sum_T |T| grad p_T . grad q_T (never across the surface)
//   SUPG pressure gradient       tau sum_T |T| (w(c_T) . grad phi_a) grad p_T (w linear: exact)
// The fluid block (u, p on the mesh) is unchanged: on K the standard functions have the same
// integrals summed over the pieces. The enriched unknowns form a border beside the multipliers:
//   [ A  B  K~^T ]   fluid rows (B: enriched columns; Dirichlet rows dropped, as K~^T)
//   [ C  D  0    ]   enriched rows (q = psi_a)
//   [ K  0  0    ]   multiplier rows
// Rebuilt whenever the surface moves and for each assembly (the SUPG part depends on u^n).
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "engine/fluid/energy_budget.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/cut_geometry.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

enum class PressureJump {
  none,       // the paper's method: a continuous P1 pressure
  heaviside,  // the enrichment above
};

struct EnrichmentParams {
  PressureJump jump = PressureJump::heaviside;
  TipRule tip_rule = TipRule::extended;  // measured best (docs/validation.md)
};

// The local terms of one cut triangle (vertex a, b of the triangle; c = alpha h_K^2 / eta).
struct CutElementTerms {
  std::array<double, 3> integral{};  // int_K psi_b
  Eigen::Matrix3d stab_mixed;        // (a, b): S_K(phi_a, psi_b), per side
  Eigen::Matrix3d stab_enriched;     // (a, b): S_K(psi_a, psi_b), per side
  std::array<std::array<Vector2, 3>, 3> supg{};  // [a][b]: tau int_K (w . grad phi_a) grad psi_b
};
CutElementTerms cut_element_terms(const P1Triangle& k, const CutElement& e, const std::array<Vector2, 3>& w,
                                  const KernelParams& params);

class PressureEnrichment {
 public:
  PressureEnrichment() = default;  // no enrichment (size 0)
  // The enrichment of the surface at this position for the fluid's current assembly
  // (FluidSolver::assemble / assemble_steady must have run: the SUPG part uses its u^n and dt).
  PressureEnrichment(const FluidSolver& fluid, const std::vector<Point>& surface, bool closed,
                     const EnrichmentParams& params);

  int size() const { return cut_.size(); }
  const CutMesh& cut() const { return cut_; }
  // One matrix entry; the lists are sorted by (column, row) without duplicates.
  struct Entry {
    int column, row;
    double value;
  };
  // B: (enriched column k, fluid row), Dirichlet rows left out.
  const std::vector<Entry>& b() const { return b_; }
  // C: (fluid column, enriched row k).
  const std::vector<Entry>& c() const { return c_; }
  // D: (enriched column, enriched row).
  const std::vector<Entry>& d() const { return d_; }
  // The projected pressure stabilisation per side of the cut triangles (zero with the full form):
  // on each piece T of side s, S_T = c (grad p_T - xi_s, grad q_T), with xi_s the mean of xi at
  // the triangle's vertices on side s (a vertex no projected triangle touches takes the mean of
  // its side's neighbours in the cut triangles; none at all: xi_s = 0, the full form). Its
  // right-hand side: fluid_rhs() replaces the fluid's whole-triangle c (xi_K, grad q)_K in the
  // continuity rows (to add to the fluid's b), enriched_rhs() is that of the enriched rows
  // (q = psi_a). Only the step's right-hand side holds them, not a response to
  // surface motion alone.
  const std::vector<std::pair<int, double>>& fluid_rhs() const { return fluid_rhs_; }
  const Eigen::VectorXd& enriched_rhs() const { return enriched_rhs_; }
  // The same enriched vertices in the same order (a factorisation of the bordered system is a
  // good preconditioner only for the same border).
  bool same_unknowns(const PressureEnrichment& other) const {
    return cut_.enriched_vertices == other.cut_.enriched_vertices;
  }

  // What the enriched pressure adds to the step's energy budget, evaluated pointwise from the
  // formulas (independently of B, C, D): the per-side stabilisation of the cut triangles replacing
  // the fluid's whole-triangle c (grad p - xi_K, grad p)_K, the SUPG pressure work of the jump, and the work of the
  // Dirichlet reactions' enriched part. u_new: the solved fluid state; enriched: e.
  EnergyCorrection energy_correction(const FluidSolver& fluid, const Eigen::VectorXd& u_new,
                                     const Eigen::VectorXd& enriched) const;

  // The enriched pressure at x (on the side where the level set of its triangle says it is, side 0
  // on the surface): P1 nodal part plus the jump. nullopt outside the mesh.
  std::optional<double> pressure_at(const Mesh& mesh, const PointLocator& locator, const Eigen::VectorXd& state,
                                    const Eigen::VectorXd& enriched, const Point& x) const;

 private:
  CutMesh cut_;
  std::vector<int> element_of_triangle_;  // triangle -> index into cut_.elements, or -1
  std::vector<Entry> b_, c_, d_;
  std::vector<std::array<Vector2, 2>> xi_side_;  // per cut element: xi_s of each side
  std::vector<std::pair<int, double>> fluid_rhs_;
  Eigen::VectorXd enriched_rhs_;
};

}  // namespace engine
