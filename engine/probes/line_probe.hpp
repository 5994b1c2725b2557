#pragma once
// Sampling of the P1 fluid fields as plain arrays, for the clinical indices computed downstream
// (a study component hands these arrays to the indices library; no solver object crosses).
// Units are the engine's CGS: lengths in cm, velocities in cm/s, pressures in dyn/cm^2. The
// section integrals are per unit depth (2D) and carry no density: multiply by FluidParams::rho
// to get mass, momentum or energy fluxes.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/mesh/mesh.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

// u and p at given points. Points outside the mesh have inside = 0 and NaN values.
struct ProbeSamples {
  std::vector<Point> points;
  std::vector<double> ux, uy, p;
  std::vector<char> inside;  // 1 when the point lies in the mesh
};

// n equally spaced samples on the vertical section x = const, from its lowest to its highest point.
struct SectionSample {
  double x = 0.0;
  double lower = 0.0, upper = 0.0;  // ordinates of the section's ends (axis/bottom, wall/top)
  std::vector<double> y, ux, uy, p;
  std::vector<char> inside;  // 0 only where a non-convex mesh leaves a gap inside [lower, upper]
};

// Where the section x = const lies and how finely the mesh resolves it.
struct SectionExtent {
  double lower = 0.0, upper = 0.0;  // ordinates of the section's ends
  double smallest_cell = 0.0;       // the smallest Mesh::cell_size of the triangles it crosses [cm]
};

// Integrals over the section x = const, [cm^k per unit depth]. Exact (to rounding) for the P1
// fields: along the section they are piecewise linear between the crossings of triangle edges,
// and each piece is integrated exactly (trapezoid, Simpson for quadratics, 2-point Gauss for the
// cubic), never from samples.
struct SectionIntegrals {
  double width = 0.0;                // length of the section inside the mesh [cm]
  double flow_rate = 0.0;            // int u_x dy [cm^2/s]
  double pressure_integral = 0.0;    // int p dy [dyn/cm]
  double mean_pressure = 0.0;        // pressure_integral / width [dyn/cm^2]
  double momentum_flux = 0.0;        // int u_x^2 dy [cm^3/s^2]
  double kinetic_energy_flux = 0.0;  // int (|u|^2 / 2) u_x dy [cm^4/s^3]
  double pressure_work = 0.0;        // int p u_x dy [erg/(s cm)]
  // int (2 D(u) e_x) . u dy [cm^3/s^2]: times eta, the viscous traction work through the section
  // (the viscous part of the mechanical energy flux; D(u) is taken from the triangle the piece
  // lies in, averaged over both sides for a mesh edge on the line).
  double strain_work = 0.0;
};

// Probes of one fixed mesh; the state is the fluid vector of dof_layout.hpp (size 3 * vertices).
class FieldProbe {
 public:
  // Builds its own point locator and x-bucket indices; the mesh must outlive the probe.
  explicit FieldProbe(const Mesh& mesh);

  // P1 interpolation at each point (points on the boundary and within the locator's tolerance
  // are inside).
  ProbeSamples sample_points(const Eigen::VectorXd& state, const std::vector<Point>& points) const;

  // n >= 2 equally spaced samples from the lowest to the highest point of the mesh at x, found by
  // intersecting x = const with the boundary edges (so the ends lie on the polygonal wall, e.g.
  // of the sinus). Throws InvalidInput("section x", ...) when x is outside the mesh,
  // InvalidInput("section n", ...) when n < 2.
  SectionSample sample_section(const Eigen::VectorXd& state, double x, int n) const;

  // The ends of the section x = const and the size of the cells it crosses. Throws as
  // sample_section for an x outside the mesh.
  SectionExtent section_extent(double x) const;

  // Integrals over every piece of x = const inside the mesh (clipped triangle by triangle; a mesh
  // edge lying on the line is counted once). Throws InvalidInput("section x", ...) when x is
  // outside the mesh. Cost: the triangles of one x bucket, about sqrt(triangles).
  SectionIntegrals integrate_section(const Eigen::VectorXd& state, double x) const;

 private:
  // Items (triangles or boundary edges) whose x-range overlaps each of a few uniform x buckets.
  struct XBuckets {
    double lower = 0.0, width = 1.0;
    int count = 1;
    std::vector<int> start;  // CSR offsets, size count + 1
    std::vector<int> items;
    int bucket(double x) const;
  };
  static XBuckets build_buckets(const std::vector<std::array<double, 2>>& ranges, double lower,
                                double upper);

  void check_state(const Eigen::VectorXd& state) const;
  // The lowest and highest crossing of x = const with the boundary; throws when there is none.
  std::array<double, 2> section_ends(double x) const;

  const Mesh& mesh_;
  PointLocator locator_;
  double lower_x_ = 0.0, upper_x_ = 0.0;  // x-range of the mesh
  XBuckets triangle_buckets_, boundary_buckets_;
};

}  // namespace engine
