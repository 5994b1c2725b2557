#include "study/config_rules.hpp"

#include <cmath>
#include <numbers>

#include "study/schema.hpp"

namespace study::detail {

using nlohmann::json;

namespace {

std::string num(double v) { return format_number(v); }

// x in the interval, else the error "must lie in (lo, hi] (note)".
void in_range(const Resolver& r, const std::string& section, const std::string& key, double x, double lo, bool lo_open,
              double hi, bool hi_open, const std::string& note) {
  const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  if (!ok)
    r.fail(section, key, x,
           std::string("must lie in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]") +
               " (" + note + ")");
}

void geometry_rules(const Resolver& r, CaseConfig& c) {
  GeometryConfig& g = c.geometry;
  if (!r.given("geometry", "aorta_height")) g.aorta_height = g.height;
  if (g.aorta_height != g.height) {
    in_range(r, "geometry", "aorta_start", g.aorta_start, c.valve.hinge_x, true,
             c.sections.aorta_x - g.aorta_transition, true,
             "the wall changes downstream of the hinge and has reached aorta_height at sections.aorta_x");
    if (!(g.aorta_height > c.valve.length))
      r.fail("geometry", "aorta_height", g.aorta_height,
             "must exceed valve.length (" + num(c.valve.length) + "): the open leaflet must fit the aorta");
  }
  if (g.sinus) {
    in_range(r, "geometry", "sinus_start", g.sinus_start, 0, true, g.length, true, "inside the channel");
    in_range(r, "geometry", "sinus_length", g.sinus_length, 0, true, g.length - g.sinus_start, false,
             "the sinus must end inside the channel: sinus_start + sinus_length <= geometry.length");
  }
  const MeshConfig& m = c.mesh;
  if (m.leaflet_refinement > 1 && m.refinement > 1)
    r.fail("mesh", "leaflet_refinement", m.leaflet_refinement,
           "must be 1 when mesh.refinement > 1 (the graded band is the structured mesh's; choose one)");
  if (m.leaflet_refinement > 1 && c.valve.mode == ValveMode::none)
    r.fail("mesh", "leaflet_refinement", m.leaflet_refinement, "refines about the leaflet: it needs a valve (valve.mode)");
  if (m.refine_y_end > 0 && !(m.refinement > 1))
    r.fail("mesh", "refine_y_end", m.refine_y_end, "refines the rows by mesh.refinement: it needs mesh.refinement > 1");
  if (m.refinement > 1) {
    in_range(r, "mesh", "refine_begin", m.refine_begin, 0, false, g.length, true, "inside the channel");
    in_range(r, "mesh", "refine_end", m.refine_end, m.refine_begin, true, g.length, false,
             "mesh.refine_begin < refine_end <= geometry.length when mesh.refinement > 1");
  }
}

void inlet_rules(const Resolver& r, const CaseConfig& c) {
  const InletConfig& in = c.inlet;
  if (!(in.t2 > in.t1)) r.fail("inlet", "t2", in.t2, "must be greater than inlet.t1 (" + num(in.t1) + ")");
  if (!(in.t3 >= in.t2)) r.fail("inlet", "t3", in.t3, "must be at least inlet.t2 (" + num(in.t2) + ")");
  if (!(in.t4 > in.t3)) r.fail("inlet", "t4", in.t4, "must be greater than inlet.t3 (" + num(in.t3) + ")");
  if (in.kind == InletKind::ejection_flow && in.ejection_time + in.closing_time > in.t4)
    r.fail("inlet", "closing_time", in.closing_time,
           "inlet.ejection_time + closing_time must not exceed the period inlet.t4 (" + num(in.t4) + ")");
}

void valve_rules(const Resolver& r, CaseConfig& c) {
  const GeometryConfig& g = c.geometry;
  ValveConfig& v = c.valve;
  in_range(r, "valve", "hinge_x", v.hinge_x, 0, true, g.length, true, "inside the channel: 0 < hinge_x < geometry.length");
  const double wall = wall_height(g, v.hinge_x);
  if (!r.given("valve", "hinge_y")) v.hinge_y = wall;
  in_range(r, "valve", "length", v.length, 0, true, g.height, true, "shorter than geometry.height");
  in_range(r, "valve", "hinge_y", v.hinge_y, v.length, true, wall, false,
           "valve.length < hinge_y <= the wall height at hinge_x");
  // The hinge is on the wall (the engine checks it on the mesh): a lower hinge_y is refused.
  if (std::abs(v.hinge_y - wall) > 1e-9 * std::max(1.0, wall))
    r.fail("valve", "hinge_y", v.hinge_y,
           "must equal the wall height at valve.hinge_x (" + num(wall) + "): the hinge is on the wall");
  in_range(r, "valve", "max_deg", v.max_deg, v.block_deg, true, 90, false, "valve.block_deg < max_deg <= 90");
  in_range(r, "valve", "theta0_deg", v.theta0_deg, v.block_deg, false, v.max_deg, false,
           "between valve.block_deg and valve.max_deg");
  if (v.mode != ValveMode::prescribed) return;
  const json times = v.prescribed_times, angles = v.prescribed_deg;
  if (v.prescribed_times.size() < 2)
    r.fail("valve", "prescribed_times", times, "needs at least 2 points for valve.mode prescribed");
  if (v.prescribed_deg.size() != v.prescribed_times.size())
    r.fail("valve", "prescribed_deg", angles,
           "must have as many values as valve.prescribed_times (" + std::to_string(v.prescribed_times.size()) + ")");
  if (v.prescribed_times[0] != 0) r.fail("valve", "prescribed_times", times, "must start at 0", 0);
  for (std::size_t i = 1; i < v.prescribed_times.size(); ++i)
    if (!(v.prescribed_times[i] > v.prescribed_times[i - 1]))
      r.fail("valve", "prescribed_times", times,
             "must be greater than the previous time (" + num(v.prescribed_times[i - 1]) + ")", i);
}

void time_rules(const Resolver& r, CaseConfig& c) {
  TimeConfig& t = c.time;
  const json* t_end = r.find("time", "t_end");
  if (t.periodicity > 0 && (t.mode == TimeMode::steady || !periodic(c.inlet.kind)))
    r.fail("time", "periodicity", t.periodicity, "must be 0 unless the run is transient with a periodic inlet");
  if (t.average_cycles > 1 && (t.mode == TimeMode::steady || !periodic(c.inlet.kind)))
    r.fail("time", "average_cycles", t.average_cycles, "must be 1 unless the run is transient with a periodic inlet");
  if (t.mode == TimeMode::steady) {
    if (c.fluid.convection) r.fail("fluid", "convection", true, "must be false for time.mode \"steady\" (a Stokes solve)");
    if (c.valve.mode != ValveMode::fixed && c.valve.mode != ValveMode::none)
      r.fail("valve", "mode", find_parameter("valve.mode")->get(c), "must be \"fixed\" or \"none\" for time.mode \"steady\"");
    if (c.inlet.kind != InletKind::constant)
      r.fail("inlet", "kind", find_parameter("inlet.kind")->get(c), "must be \"constant\" for time.mode \"steady\"");
    if (t_end && t_end->get<double>() != 0) r.fail("time", "t_end", *t_end, "must be 0 (or absent) for time.mode \"steady\"");
    t.t_end = 0;
  } else if (periodic(c.inlet.kind)) {
    if (t.periodicity > 0 && t.min_cycles > t.cycles)
      r.fail("time", "min_cycles", t.min_cycles, "must be at most time.cycles (" + std::to_string(t.cycles) + ")");
    if (t.average_cycles > t.cycles)
      r.fail("time", "average_cycles", t.average_cycles, "must be at most time.cycles (" + std::to_string(t.cycles) + ")");
    else if (t.periodicity > 0 && t.average_cycles > t.min_cycles)
      r.fail("time", "average_cycles", t.average_cycles,
             "must be at most time.min_cycles (" + std::to_string(t.min_cycles) + ") with a periodicity stop");
    const double derived = t.cycles * c.inlet.t4;
    if (t_end && std::abs(t_end->get<double>() - derived) > 1e-9 * derived)
      r.fail("time", "t_end", *t_end,
             "is derived for a periodic inlet: time.cycles × inlet.t4 = " + num(derived) + " (remove it or change time.cycles)");
    t.t_end = derived;
  } else {
    if (!t_end) r.missing("time", "t_end", "required (> 0) for a transient run with inlet.kind \"constant\"");
    t.t_end = t_end->get<double>();
    if (!(t.t_end > 0)) r.fail("time", "t_end", t.t_end, "must be positive");
  }
}

void section_rules(const Resolver& r, const CaseConfig& c) {
  const SectionsConfig& s = c.sections;
  const ValveConfig& v = c.valve;
  const double length = c.geometry.length;
  in_range(r, "sections", "ventricle_x", s.ventricle_x, 0, true, v.hinge_x, true, "upstream of valve.hinge_x");
  in_range(r, "sections", "aorta_x", s.aorta_x, v.hinge_x + v.length, true, length, true,
           "valve.hinge_x + valve.length < aorta_x < geometry.length");
  if (s.doppler_x) in_range(r, "sections", "doppler_x", *s.doppler_x, 0, true, length, true, "inside the channel");
  if (s.samples != 0 && s.samples < 3) r.fail("sections", "samples", s.samples, "must be 0 (automatic) or at least 3");
}

void output_rules(const Resolver& r, CaseConfig& c) {
  OutputConfig& o = c.output;
  const TimeConfig& t = c.time;
  if (!r.given("output", "snapshot_times")) {
    if (t.mode == TimeMode::steady) {
      o.snapshot_times = {0.0};  // the steady state
    } else if (periodic(c.inlet.kind)) {
      // Peak opening, closed valve and end of the last cycle; with a periodicity stop the last
      // cycle is not known in advance: of every cycle that can be the last.
      const int first = t.periodicity > 0 ? t.min_cycles : t.cycles;
      o.snapshot_times.clear();
      for (int k = first; k <= t.cycles; ++k) {
        const double start = t.t_end - (t.cycles - k + 1) * c.inlet.t4;
        o.snapshot_times.insert(o.snapshot_times.end(), {start + 0.3125 * c.inlet.t4, start + 0.8125 * c.inlet.t4,
                                                         t.t_end - (t.cycles - k) * c.inlet.t4});
      }
    } else {
      o.snapshot_times = {t.t_end};
    }
  }
  const json snapshots = o.snapshot_times;
  const double end = t.mode == TimeMode::steady ? 0.0 : t.t_end;
  const double end_slack = 1e-9 * std::max(1.0, end);
  for (std::size_t i = 0; i < o.snapshot_times.size(); ++i) {
    const double x = o.snapshot_times[i];
    if (!(x >= 0 && x <= end + end_slack))
      r.fail("output", "snapshot_times", snapshots, "must lie in [0, time.t_end] = [0, " + num(end) + "]", i);
    if (i > 0 && !(x > o.snapshot_times[i - 1]))
      r.fail("output", "snapshot_times", snapshots,
             "must be greater than the previous time (" + num(o.snapshot_times[i - 1]) + ")", i);
  }
}

}  // namespace

double wall_height(const GeometryConfig& g, double x) {
  double base = g.height;
  if (g.aorta_height != g.height && x > g.aorta_start) {
    const double s = std::min(1.0, (x - g.aorta_start) / g.aorta_transition);
    base += (g.aorta_height - g.height) * 0.5 * (1.0 - std::cos(std::numbers::pi * s));
  }
  if (!g.sinus || x < g.sinus_start || x > g.sinus_start + g.sinus_length) return base;
  const double s = std::sin(std::numbers::pi * (x - g.sinus_start) / g.sinus_length);
  return base * (1.0 + g.sinus_amplitude * s * s);
}

bool varies_along_x(const GeometryConfig& g) { return g.sinus || g.aorta_height != g.height; }

void reference_rules(const Resolver& r, const CaseConfig& c) {
  if (!c.reference.body_fitted) return;
  const bool steady = c.time.mode == TimeMode::steady;
  const bool inlet = steady ? c.inlet.kind == InletKind::constant : c.inlet.kind == InletKind::paper_pulse;
  if (c.valve.mode != ValveMode::fixed || !inlet || varies_along_x(c.geometry))
    r.fail("reference", "body_fitted", true,
           "the body-fitted reference solves fixed-leaflet cases driven by the inlet pressure in the straight channel "
           "(valve.mode fixed; inlet.kind constant when time.mode is steady, paper_pulse when transient; no sinus, "
           "aorta_height = height)");
}

void uncertainty_rules(const Resolver& r, const CaseConfig& c) {
  if (c.uncertainty.levels > 2 && !(c.uncertainty.mesh_ratio > 1))
    r.fail("uncertainty", "levels", c.uncertainty.levels,
           "needs coarser companion meshes: set uncertainty.mesh_ratio > 1 (now " + num(c.uncertainty.mesh_ratio) + ")");
}

void apply_rules(const Resolver& r, CaseConfig& c) {
  geometry_rules(r, c);
  inlet_rules(r, c);
  valve_rules(r, c);
  time_rules(r, c);
  section_rules(r, c);
  size_rules(r, c);
  output_rules(r, c);
  reference_rules(r, c);
  uncertainty_rules(r, c);
}

}  // namespace study::detail
