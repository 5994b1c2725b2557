// The sizes a case would allocate, computed from its configuration before anything is built:
// time steps, mesh cells, candidate sections and sampled points (limits: study/protocol_limits.hpp).
// A value accepted here cannot run the driver out of memory or overflow a step count later; the
// per-worker memory limit (limits.memory_mb) catches what these estimates do not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "study/config_rules.hpp"
#include "study/protocol.hpp"
#include "study/protocol_limits.hpp"
#include "study/schema.hpp"

namespace study::detail {

namespace {

std::string num(double v) { return format_number(v); }
// A count for a message: "4000000000001" or, past 1e15, "4e+300".
std::string count(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), std::abs(v) < 1e15 ? "%.0f" : "%.3g", v);
  return text;
}

// The first of the candidate keys the protocol gives (the one to change), else the last one.
std::pair<std::string, std::string> culprit(const Resolver& r,
                                            std::initializer_list<std::pair<std::string, std::string>> keys) {
  for (const auto& k : keys)
    if (r.given(k.first, k.second)) return k;
  return *(keys.end() - 1);
}

double widest_wall(const GeometryConfig& g) {
  const double base = std::max(g.height, g.aorta_height);
  return g.sinus ? base * (1.0 + g.sinus_amplitude) : base;
}

}  // namespace

// Cells of the structured half channel: length / h columns plus the refined region's extra ones
// (its blends of 0.5 cm on each side counted as refined), widest wall / h rows plus the refined
// rows' extra ones (their blend of a tenth of the height counted as refined), two triangles each.
// A leaflet-refined Gmsh mesh: about 2.3 triangles per h^2 of area (equilateral cells of side h),
// r^2 times that over the sweep widened by the margin and half the growth back to h (rate 0.2).
double estimated_triangles(const CaseConfig& c) {
  const MeshConfig& m = c.mesh;
  if (m.leaflet_refinement > 1) {
    const double r = m.leaflet_refinement, per_area = 4.0 / std::sqrt(3.0) / (m.h * m.h);
    const double reach = c.valve.length + m.leaflet_margin + 0.5 * (m.h - m.h / r) / 0.2;
    const double fine_area = std::numbers::pi * reach * reach / 4.0 + 2.0 * reach * (reach - c.valve.length);
    return per_area * (c.geometry.length * widest_wall(c.geometry) + fine_area * (r * r - 1.0));
  }
  double columns = c.geometry.length / m.h;
  double rows = std::ceil(widest_wall(c.geometry) / m.h);
  if (m.refinement > 1) {
    columns += (m.refine_end - m.refine_begin + 1.0) * (m.refinement - 1) / m.h;
    if (m.refine_y_end > 0) rows += std::min(1.0, m.refine_y_end + 0.1) * widest_wall(c.geometry) * (m.refinement - 1) / m.h;
  }
  return 2.0 * columns * rows;
}

void size_rules(const Resolver& r, const CaseConfig& c) {
  if (c.time.mode == TimeMode::transient) {
    const double steps = c.time.t_end / c.time.dt;
    if (!(steps <= ReaderLimits::steps)) {
      const auto [section, key] =
          culprit(r, {{"time", "dt"}, {"time", "t_end"}, {"inlet", "t4"}, {"time", "cycles"}, {"time", "dt"}});
      r.fail(section, key, find_parameter(section + "." + key)->get(c),
             "gives time.t_end / time.dt = " + num(c.time.t_end) + " / " + num(c.time.dt) + " = " + count(steps) +
                 " time steps: a case may have at most " + num(ReaderLimits::steps));
    }
  }
  if (c.time.mode == TimeMode::transient && periodic(c.inlet.kind) && !(c.inlet.t4 / c.time.dt >= 10))
    r.fail("inlet", "t4", c.inlet.t4,
           "holds " + num(c.inlet.t4 / c.time.dt) + " time steps of time.dt = " + num(c.time.dt) +
               ": a period needs at least 10 (the indices are computed over the last one)");
  // The leaflet carries at least two multiplier points, which the embedded surface needs about
  // 1.5 cells apart (engine/immersed/embedded_surface.cpp): a leaflet shorter than two cells
  // makes the multiplier system singular.
  const MeshConfig& m = c.mesh;
  const bool refined = m.refinement > 1 && m.refine_begin <= c.valve.hinge_x && c.valve.hinge_x <= m.refine_end;
  const double cell = m.h / std::max(refined ? m.refinement : 1.0, m.leaflet_refinement);
  if (c.valve.mode != ValveMode::none && !(c.valve.length >= 2 * cell))
    r.fail("valve", "length", c.valve.length,
           "must be at least two mesh cells at the hinge (2 × " + num(cell) +
               " cm): the embedded leaflet needs two multiplier points 1.5 cells apart (or refine the mesh there)");
  const double triangles = estimated_triangles(c);
  if (!(triangles <= ReaderLimits::triangles)) {
    const auto [section, key] = culprit(r, {{"mesh", "h"}, {"mesh", "refinement"}, {"mesh", "leaflet_refinement"}, {"geometry", "length"}, {"mesh", "h"}});
    r.fail(section, key, find_parameter(section + "." + key)->get(c),
           "gives a mesh of about " + count(triangles) + " triangles: a case may have at most " +
               num(ReaderLimits::triangles) + " (coarsen mesh.h or the refinement)");
  }
  const double candidates = (c.geometry.length - c.valve.hinge_x) / c.sections.spacing + 1;
  if (!(candidates <= ReaderLimits::candidate_sections))
    r.fail("sections", "spacing", c.sections.spacing,
           "gives about " + count(candidates) + " vena-contracta candidate sections: at most " +
               num(ReaderLimits::candidate_sections) + " (a larger spacing)");
  const double finest_cell = c.mesh.h / std::max({1.0, c.mesh.refinement, c.mesh.leaflet_refinement});
  const double samples =
      c.sections.samples > 0 ? c.sections.samples : 4.0 * widest_wall(c.geometry) / finest_cell + 1;
  const double points = samples * (candidates + 8);
  if (!(points <= ReaderLimits::section_points))
    r.fail("sections", "samples", c.sections.samples,
           "gives about " + count(points) + " sampled points per step (" + count(samples) +
               " per section): at most " + num(ReaderLimits::section_points) +
               " (fewer samples or a larger sections.spacing)");
}

}  // namespace study::detail
