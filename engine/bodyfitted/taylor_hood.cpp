#include "engine/bodyfitted/taylor_hood.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/common/stopwatch.hpp"
#include "engine/fem/gmres.hpp"

namespace engine::bodyfitted {

namespace {

// Dunavant's 7-point rule, degree 5 (exact for the convection term u . grad u .
// v of P2).
struct TriQuad {
  double l[3];
  double w;
};
constexpr double a1 = 0.059715871789770, b1 = 0.470142064105115, w1 = 0.132394152788506;
constexpr double a2 = 0.797426985353087, b2 = 0.101286507323456, w2 = 0.125939180544827;
constexpr std::array<TriQuad, 7> kTri{{{{1.0 / 3, 1.0 / 3, 1.0 / 3}, 0.225},
                                       {{a1, b1, b1}, w1},
                                       {{b1, a1, b1}, w1},
                                       {{b1, b1, a1}, w1},
                                       {{a2, b2, b2}, w2},
                                       {{b2, a2, b2}, w2},
                                       {{b2, b2, a2}, w2}}};
// 3-point Gauss on [0, 1] (degree 5).
constexpr double g0 = 0.1127016653792583;
constexpr std::array<std::array<double, 2>, 3> kEdge{{{g0, 5.0 / 18}, {0.5, 8.0 / 18}, {1 - g0, 5.0 / 18}}};

// 4-point Gauss on [0, 1] (degree 7): the kinetic flux (u . n)|u|^2 of P2 exactly.
constexpr std::array<std::array<double, 2>, 4> kEdge4{{{0.0694318442029737, 0.1739274225687269},
                                                       {0.3300094782075719, 0.3260725774312731},
                                                       {0.6699905217924281, 0.3260725774312731},
                                                       {0.9305681557970263, 0.1739274225687269}}};

// P2 on an edge a (t=0), b (t=1), midpoint m.
void edge_basis(double t, double n[3]) {
  n[0] = (1 - t) * (1 - 2 * t);
  n[1] = t * (2 * t - 1);
  n[2] = 4 * t * (1 - t);
}

struct Element {
  std::array<int, 6> nodes;
  std::array<int, 3> vertices;
  Vec2 grad_l[3];
  double area;
};

Element element(const SlitMesh& m, int t) {
  Element e;
  e.nodes = m.triangles[t];
  e.vertices = {e.nodes[0], e.nodes[1], e.nodes[2]};
  const Point& x0 = m.nodes[e.nodes[0]];
  const Point& x1 = m.nodes[e.nodes[1]];
  const Point& x2 = m.nodes[e.nodes[2]];
  e.area = m.area(t);
  const double inv = 1.0 / (2 * e.area);
  e.grad_l[0] = Vec2(x1.y() - x2.y(), x2.x() - x1.x()) * inv;
  e.grad_l[1] = Vec2(x2.y() - x0.y(), x0.x() - x2.x()) * inv;
  e.grad_l[2] = Vec2(x0.y() - x1.y(), x1.x() - x0.x()) * inv;
  return e;
}

Vec2 outward_normal(const Point& a, const Point& b) {
  const Vec2 d = b - a;
  return Vec2(d.y(), -d.x()) / d.norm();
}

}  // namespace

void p2_basis(const double l[3], const Vec2 gl[3], double n[6], Vec2 g[6]) {
  for (int i = 0; i < 3; ++i) {
    n[i] = l[i] * (2 * l[i] - 1);
    g[i] = (4 * l[i] - 1) * gl[i];
  }
  const int pairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int k = 0; k < 3; ++k) {
    const int i = pairs[k][0], j = pairs[k][1];
    n[3 + k] = 4 * l[i] * l[j];
    g[3 + k] = 4 * (l[i] * gl[j] + l[j] * gl[i]);
  }
}

TaylorHood::TaylorHood(const SlitMesh& mesh, TaylorHoodProblem problem) : mesh_(mesh), problem_(std::move(problem)) {
  condition_of_tag_.assign(mesh_.tag_names.size(), -1);
  for (std::size_t i = 0; i < problem_.conditions.size(); ++i) {
    const int tag = problem_.conditions[i].tag;
    if (tag < 0 || tag >= static_cast<int>(mesh_.tag_names.size()))
      throw InvalidInput("bodyfitted condition tag", std::to_string(tag), "not a tag of the mesh");
    condition_of_tag_[tag] = static_cast<int>(i);
  }
  dirichlet_.assign(num_unknowns(), 0);
  for (const auto& e : mesh_.edges) {
    const int c = condition_of_tag_[e.tag];
    if (c < 0) continue;
    const auto& bc = problem_.conditions[c];
    for (int n : e.n) {
      if (bc.fix_x) dirichlet_[velocity_dof(n, 0)] = 1;
      if (bc.fix_y) dirichlet_[velocity_dof(n, 1)] = 1;
    }
  }
}

void TaylorHood::impose(Eigen::VectorXd& u) const {
  if (u.size() != num_unknowns()) u = Eigen::VectorXd::Zero(num_unknowns());
  // Fully fixed conditions win at shared corners (a wall node is also an inlet
  // end node).
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& e : mesh_.edges) {
      const int c = condition_of_tag_[e.tag];
      if (c < 0) continue;
      const auto& bc = problem_.conditions[c];
      const bool full = bc.fix_x && bc.fix_y;
      if ((pass == 0) == full) continue;
      for (int n : e.n) {
        const Vec2 g = bc.value ? bc.value(mesh_.nodes[n]) : Vec2::Zero();
        if (bc.fix_x) u[velocity_dof(n, 0)] = g.x();
        if (bc.fix_y) u[velocity_dof(n, 1)] = g.y();
      }
    }
}

Eigen::VectorXd TaylorHood::residual(const Eigen::VectorXd& u, const Eigen::VectorXd& old, LongSparse* jac) const {
  const TaylorHoodProblem& pb = problem_;
  const int nu = num_unknowns();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(nu);
  std::vector<Eigen::Triplet<double, long>> trip;
  if (jac) trip.reserve(static_cast<std::size_t>(mesh_.triangles.size()) * 225);
  const bool newton = pb.convection == Convection::newton;
  const bool convect = pb.convection != Convection::none;
  const Eigen::VectorXd& wsrc = newton ? u : (pb.advecting.size() ? pb.advecting : old);

  for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
    const Element e = element(mesh_, t);
    int dof[15];
    for (int a = 0; a < 6; ++a) {
      dof[2 * a] = velocity_dof(e.nodes[a], 0);
      dof[2 * a + 1] = velocity_dof(e.nodes[a], 1);
    }
    for (int k = 0; k < 3; ++k) dof[12 + k] = pressure_dof(e.vertices[k]);
    double ul[12], uo[12], wl[12], pl[3];
    for (int i = 0; i < 12; ++i) {
      ul[i] = u[dof[i]];
      uo[i] = pb.inv_dt > 0 ? old[dof[i]] : 0.0;
      wl[i] = convect ? wsrc[dof[i]] : 0.0;
    }
    for (int k = 0; k < 3; ++k) pl[k] = u[dof[12 + k]];
    double rl[15] = {0};
    double jl[15][15] = {{0}};
    for (const auto& q : kTri) {
      double n[6];
      Vec2 g[6];
      p2_basis(q.l, e.grad_l, n, g);
      const double wq = q.w * e.area;
      Vec2 uq = Vec2::Zero(), uoq = Vec2::Zero(), wq_ = Vec2::Zero();
      Eigen::Matrix2d du = Eigen::Matrix2d::Zero(),
                      dw = Eigen::Matrix2d::Zero();  // du(c, j) = d_j u_c
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 2; ++c) {
          uq[c] += n[a] * ul[2 * a + c];
          uoq[c] += n[a] * uo[2 * a + c];
          wq_[c] += n[a] * wl[2 * a + c];
          du.row(c) += ul[2 * a + c] * g[a].transpose();
          dw.row(c) += wl[2 * a + c] * g[a].transpose();
        }
      double pq = 0;
      for (int k = 0; k < 3; ++k) pq += q.l[k] * pl[k];
      const double divu = du.trace(), divw = dw.trace();
      Vec2 force = Vec2::Zero();
      if (pb.body_force) {
        Point x = Point::Zero();
        for (int k = 0; k < 3; ++k) x += q.l[k] * mesh_.nodes[e.vertices[k]];
        force = pb.body_force(x);
      }
      const Eigen::Matrix2d stress_v =
          pb.symmetric ? Eigen::Matrix2d(pb.eta * (du + du.transpose())) : Eigen::Matrix2d(pb.eta * du);
      Vec2 conv = Vec2::Zero();
      if (convect) conv = pb.rho * (du * wq_ + 0.5 * divw * uq);
      const Vec2 pointwise = pb.rho * pb.inv_dt * (uq - uoq) + conv - force;
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 2; ++c)
          rl[2 * a + c] += wq * (pointwise[c] * n[a] + stress_v.row(c).dot(g[a]) - pq * g[a][c]);
      for (int k = 0; k < 3; ++k) rl[12 + k] += wq * (-q.l[k] * divu);
      if (!jac) continue;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          const double mass = pb.rho * pb.inv_dt * n[a] * n[b];
          const double lap = pb.eta * g[a].dot(g[b]);
          double adv = 0;
          if (convect) adv = pb.rho * (wq_.dot(g[b]) + 0.5 * divw * n[b]) * n[a];
          for (int c = 0; c < 2; ++c)
            for (int d = 0; d < 2; ++d) {
              double v = 0;
              if (c == d) v += mass + lap + adv;
              if (pb.symmetric) v += pb.eta * g[a][d] * g[b][c];
              if (newton) v += pb.rho * (n[b] * du(c, d) + 0.5 * g[b][d] * uq[c]) * n[a];
              jl[2 * a + c][2 * b + d] += wq * v;
            }
        }
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 2; ++c)
          for (int k = 0; k < 3; ++k) {
            jl[2 * a + c][12 + k] -= wq * q.l[k] * g[a][c];
            jl[12 + k][2 * a + c] -= wq * q.l[k] * g[a][c];
          }
    }
    for (int i = 0; i < 15; ++i) {
      r[dof[i]] += rl[i];
      if (jac)
        for (int j = 0; j < 15; ++j)
          if (jl[i][j] != 0) trip.emplace_back(dof[i], dof[j], jl[i][j]);
    }
  }

  // Boundary terms: traction data and the backflow term.
  for (const auto& e : mesh_.edges) {
    const int ci = condition_of_tag_[e.tag];
    if (ci < 0) continue;
    const auto& bc = pb.conditions[ci];
    const bool traction = (bc.pressure != 0 || bc.traction) && !(bc.fix_x && bc.fix_y);
    const bool backflow = bc.backflow && convect;
    if (!traction && !backflow) continue;
    const Point& xa = mesh_.nodes[e.n[0]];
    const Point& xb = mesh_.nodes[e.n[1]];
    const double len = (xb - xa).norm();
    const Vec2 nrm = outward_normal(xa, xb);
    for (const auto& [s, w] : kEdge) {
      double n[3];
      edge_basis(s, n);
      const Point x = (1 - s) * xa + s * xb;
      const double wq = w * len;
      if (traction) {
        Vec2 tr = -bc.pressure * nrm;
        if (bc.traction) tr += bc.traction(x);
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 2; ++c)
            if (!(c == 0 ? bc.fix_x : bc.fix_y)) r[velocity_dof(e.n[a], c)] -= wq * tr[c] * n[a];
      }
      if (backflow) {
        Vec2 uq = Vec2::Zero(), wv = Vec2::Zero();
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 2; ++c) {
            uq[c] += n[a] * u[velocity_dof(e.n[a], c)];
            wv[c] += n[a] * wsrc[velocity_dof(e.n[a], c)];
          }
        const double wn = wv.dot(nrm);
        if (wn >= 0) continue;
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 2; ++c) {
            r[velocity_dof(e.n[a], c)] += wq * (-0.5 * pb.rho * wn * uq[c] * n[a]);
            if (!jac) continue;
            for (int b = 0; b < 3; ++b) {
              trip.emplace_back(velocity_dof(e.n[a], c), velocity_dof(e.n[b], c),
                                wq * (-0.5 * pb.rho * wn * n[b] * n[a]));
              if (newton)
                for (int d = 0; d < 2; ++d)
                  trip.emplace_back(velocity_dof(e.n[a], c), velocity_dof(e.n[b], d),
                                    wq * (-0.5 * pb.rho * n[b] * nrm[d] * uq[c] * n[a]));
            }
          }
      }
    }
  }
  if (jac) {
    jac->resize(nu, nu);
    jac->setFromTriplets(trip.begin(), trip.end());
    jac->makeCompressed();
  }
  return r;
}

NewtonReport TaylorHood::solve(Eigen::VectorXd& u, const Eigen::VectorXd& old, int max_iterations, double tolerance) {
  impose(u);
  NewtonReport rep;
  const int nu = num_unknowns();
  auto free_norm = [&](const Eigen::VectorXd& r) {
    double m = 0;
    for (int i = 0; i < nu; ++i)
      if (!dirichlet_[i]) m = std::max(m, std::abs(r[i]));
    return m;
  };
  // The scale of the residual: the data (tractions, body force, inertia of old)
  // seen from u = 0.
  double scale = 0;
  {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(nu);
    impose(zero);
    scale = free_norm(residual(zero, old));
  }
  if (!(scale > 0)) scale = 1;
  // A linear problem (no Newton convection) converges in one exact step: its
  // check needs the residual, not a second Jacobian.
  const bool linear = problem_.convection != Convection::newton;
  for (int it = 0; it <= max_iterations; ++it) {
    LongSparse j;
    const auto assembly = Clock::now();
    Eigen::VectorXd r = residual(u, old, linear && it > 0 ? nullptr : &j);
    counts_.seconds_assemble += seconds_since(assembly);
    const double norm = free_norm(r);
    if (it == 0) rep.initial_residual = norm;
    rep.residual = norm;
    rep.iterations = it;
    if (!std::isfinite(norm)) throw Error("body-fitted Newton: the residual is not finite");
    if (norm <= tolerance * scale) {
      residual_at_solution_ = std::move(r);
      return rep;
    }
    if (it == max_iterations) break;
    if (j.rows() == 0) {  // a linear problem's check failed (round-off): iterate with its Jacobian
      const auto again = Clock::now();
      r = residual(u, old, &j);
      counts_.seconds_assemble += seconds_since(again);
    }
    // Dirichlet rows -> identity (u already holds the values: zero update
    // there).
    for (int col = 0; col < j.outerSize(); ++col)
      for (LongSparse::InnerIterator itr(j, col); itr; ++itr)
        if (dirichlet_[itr.row()]) itr.valueRef() = (itr.row() == itr.col()) ? 1.0 : 0.0;
    for (int i = 0; i < nu; ++i)
      if (dirichlet_[i]) {
        r[i] = 0;
        if (j.coeff(i, i) != 1.0) j.coeffRef(i, i) = 1.0;
      }
    u -= solve_linear(j, r);
  }
  throw Error("body-fitted Newton did not converge in " + std::to_string(max_iterations) + " iterations (residual " +
              std::to_string(rep.residual / scale) + " of the data)");
}

Eigen::VectorXd TaylorHood::solve_linear(const LongSparse& j, const Eigen::VectorXd& r) {
  ++counts_.solves;
  auto direct = [&] {
    const auto f = Clock::now();
    lu_.factorise(j);
    counts_.seconds_factorise += seconds_since(f);
    ++counts_.factorisations;
    lu_age_ = 1;
    lu_iterations_ = 0;
    refactorise_ = false;
    const auto s = Clock::now();
    Eigen::VectorXd x = lu_.solve(r);
    counts_.seconds_solve += seconds_since(s);
    return x;
  };
  if (!(reuse_.factorisation_cost > 0) || refactorise_ || !lu_.factorised() || lu_age_ >= reuse_.max_age)
    return direct();
  const auto s = Clock::now();
  Eigen::VectorXd x;
  const KrylovResult k = gmres([&j](const Eigen::VectorXd& v, Eigen::VectorXd& y) { y.noalias() = j * v; }, r, x,
                               [this](const Eigen::VectorXd& v, Eigen::VectorXd& z) { lu_.apply(v, z); },
                               reuse_.tolerance, reuse_.max_iterations);
  counts_.seconds_solve += seconds_since(s);
  counts_.gmres_iterations += k.iterations;
  if (!k.converged) {
    ++counts_.fallbacks;
    return direct();
  }
  ++lu_age_;
  lu_iterations_ += k.iterations;
  if (static_cast<double>(k.iterations) * lu_age_ >= reuse_.factorisation_cost + lu_iterations_) refactorise_ = true;
  return x;
}

double TaylorHood::viscous_dissipation(const Eigen::VectorXd& u) const {
  double sum = 0;
  for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
    const Element e = element(mesh_, t);
    for (const auto& q : kTri) {
      double n[6];
      Vec2 g[6];
      p2_basis(q.l, e.grad_l, n, g);
      Eigen::Matrix2d du = Eigen::Matrix2d::Zero();
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 2; ++c) du.row(c) += u[velocity_dof(e.nodes[a], c)] * g[a].transpose();
      // 2 |D|^2 = |du + du^T|^2 / 2
      const double d = problem_.symmetric ? 0.5 * (du + du.transpose()).squaredNorm() : du.squaredNorm();
      sum += q.w * e.area * problem_.eta * d;
    }
  }
  return sum;
}

double TaylorHood::flux(const Eigen::VectorXd& u, int tag) const {
  double sum = 0;
  for (const auto& e : mesh_.edges) {
    if (e.tag != tag) continue;
    const Point& xa = mesh_.nodes[e.n[0]];
    const Point& xb = mesh_.nodes[e.n[1]];
    const Vec2 nrm = outward_normal(xa, xb);
    const double len = (xb - xa).norm();
    // Simpson is exact for the P2 trace
    const double w[3] = {1.0 / 6, 1.0 / 6, 4.0 / 6};
    for (int a = 0; a < 3; ++a)
      sum += len * w[a] * (u[velocity_dof(e.n[a], 0)] * nrm.x() + u[velocity_dof(e.n[a], 1)] * nrm.y());
  }
  return sum;
}

double TaylorHood::kinetic_flux(const Eigen::VectorXd& u, int tag) const {
  double sum = 0;
  for (const auto& e : mesh_.edges) {
    if (e.tag != tag) continue;
    const Point& xa = mesh_.nodes[e.n[0]];
    const Point& xb = mesh_.nodes[e.n[1]];
    const Vec2 nrm = outward_normal(xa, xb);
    const double len = (xb - xa).norm();
    for (const auto& [s, w] : kEdge4) {  // (u.n)|u|^2 is of degree 6 on an edge
      double n[3];
      edge_basis(s, n);
      Vec2 uq = Vec2::Zero();
      for (int a = 0; a < 3; ++a) uq += n[a] * Vec2(u[velocity_dof(e.n[a], 0)], u[velocity_dof(e.n[a], 1)]);
      sum += w * len * 0.5 * problem_.rho * uq.dot(nrm) * uq.squaredNorm();
    }
  }
  return sum;
}

double TaylorHood::backflow_dissipation(const Eigen::VectorXd& u, int tag) const {
  double sum = 0;
  for (const auto& e : mesh_.edges) {
    if (e.tag != tag) continue;
    const Point& xa = mesh_.nodes[e.n[0]];
    const Point& xb = mesh_.nodes[e.n[1]];
    const Vec2 nrm = outward_normal(xa, xb);
    const double len = (xb - xa).norm();
    for (const auto& [s, w] : kEdge) {
      double n[3];
      edge_basis(s, n);
      Vec2 uq = Vec2::Zero();
      for (int a = 0; a < 3; ++a) uq += n[a] * Vec2(u[velocity_dof(e.n[a], 0)], u[velocity_dof(e.n[a], 1)]);
      sum -= w * len * 0.5 * problem_.rho * std::min(uq.dot(nrm), 0.0) * uq.squaredNorm();
    }
  }
  return sum;
}

double TaylorHood::traction_power(const Eigen::VectorXd& u, int tag) const {
  const int ci = condition_of_tag_[tag];
  if (ci < 0) return 0;
  const auto& bc = problem_.conditions[ci];
  double sum = 0;
  for (const auto& e : mesh_.edges) {
    if (e.tag != tag) continue;
    const Point& xa = mesh_.nodes[e.n[0]];
    const Point& xb = mesh_.nodes[e.n[1]];
    const Vec2 nrm = outward_normal(xa, xb);
    const double len = (xb - xa).norm();
    for (const auto& [s, w] : kEdge) {
      double n[3];
      edge_basis(s, n);
      Vec2 tr = -bc.pressure * nrm;
      if (bc.traction) tr += bc.traction((1 - s) * xa + s * xb);
      Vec2 uq = Vec2::Zero();
      for (int a = 0; a < 3; ++a) uq += n[a] * Vec2(u[velocity_dof(e.n[a], 0)], u[velocity_dof(e.n[a], 1)]);
      sum += w * len * tr.dot(uq);
    }
  }
  return sum;
}

Vec2 TaylorHood::reaction_force(const Eigen::VectorXd& r, const std::vector<int>& nodes) const {
  Vec2 f = Vec2::Zero();
  for (int n : nodes) f -= Vec2(r[velocity_dof(n, 0)], r[velocity_dof(n, 1)]);
  return f;
}

double TaylorHood::reaction_moment(const Eigen::VectorXd& r, const std::vector<int>& nodes, const Point& c) const {
  double m = 0;
  for (int n : nodes) {
    const Vec2 d = mesh_.nodes[n] - c;
    m -= r[velocity_dof(n, 0)] * (-d.y()) + r[velocity_dof(n, 1)] * d.x();
  }
  return m;
}

// Visits the edge quadrature points of the edges tagged `tag`: (weight x edge length, the point,
// the traction -sigma n the fluid exerts there). One loop for the force and the moment.
template <class Visit>
void TaylorHood::for_each_traction(const Eigen::VectorXd& u, int tag, Visit&& visit) const {
  for (const auto& ed : mesh_.edges) {
    if (ed.tag != tag) continue;
    const Element e = element(mesh_, ed.triangle);
    const Point& xa = mesh_.nodes[ed.n[0]];
    const Point& xb = mesh_.nodes[ed.n[1]];
    const Vec2 nrm = outward_normal(xa, xb);
    const double len = (xb - xa).norm();
    for (const auto& [s, w] : kEdge) {
      double l[3] = {0, 0, 0};
      l[ed.local] = 1 - s;
      l[(ed.local + 1) % 3] = s;
      double n[6];
      Vec2 g[6];
      p2_basis(l, e.grad_l, n, g);
      Eigen::Matrix2d du = Eigen::Matrix2d::Zero();
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 2; ++c) du.row(c) += u[velocity_dof(e.nodes[a], c)] * g[a].transpose();
      double p = 0;
      for (int k = 0; k < 3; ++k) p += l[k] * u[pressure_dof(e.vertices[k])];
      const Eigen::Matrix2d sigma =
          -p * Eigen::Matrix2d::Identity() + (problem_.symmetric ? Eigen::Matrix2d(problem_.eta * (du + du.transpose()))
                                                                 : Eigen::Matrix2d(problem_.eta * du));
      visit(w * len, Vec2((1 - s) * xa + s * xb), Vec2(-sigma * nrm));
    }
  }
}

Vec2 TaylorHood::traction_force(const Eigen::VectorXd& u, int tag) const {
  Vec2 f = Vec2::Zero();
  for_each_traction(u, tag, [&](double wl, const Vec2&, const Vec2& t) { f += wl * t; });
  return f;
}

double TaylorHood::traction_moment(const Eigen::VectorXd& u, int tag, const Point& c) const {
  double m = 0;
  for_each_traction(u, tag, [&](double wl, const Vec2& x, const Vec2& t) {
    const Vec2 d = x - c;
    m += wl * (d.x() * t.y() - d.y() * t.x());
  });
  return m;
}

std::vector<int> TaylorHood::nodes_on(const std::vector<int>& tags) const {
  std::vector<int> out;
  for (const auto& e : mesh_.edges)
    if (std::find(tags.begin(), tags.end(), e.tag) != tags.end()) out.insert(out.end(), e.n.begin(), e.n.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace engine::bodyfitted
