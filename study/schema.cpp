#include "study/schema.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "contract/quantities.hpp"

namespace study {

using nlohmann::json;

namespace {

std::string shortest(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

// ---- binders: one table row from a member pointer ----------------------------------------------

struct Row {
  std::string path;
  json default_value;
  std::string range;  // interval notation
  std::string unit;
  std::string doc;
  std::string rule = {};
  std::string derived = {};
};

Parameter make(const Row& row, ValueType type) {
  Parameter p;
  p.path = row.path;
  const auto dot = row.path.find('.');
  p.section = row.path.substr(0, dot);
  p.key = row.path.substr(dot + 1);
  p.type = type;
  p.default_value = row.default_value;
  p.derived = row.derived;
  p.range = Interval::parse(row.range);
  p.unit = row.unit;
  p.rule = row.rule;
  p.doc = row.doc;
  return p;
}

template <class S, class T>
Parameter number(S CaseConfig::*section, T S::*member, const Row& row) {
  Parameter p = make(row, ValueType::number);
  p.get = [section, member](const CaseConfig& c) { return json(c.*section.*member); };
  p.set = [section, member](CaseConfig& c, const json& v) { c.*section.*member = v.get<double>(); };
  return p;
}

template <class S, class T>
Parameter integer(S CaseConfig::*section, T S::*member, const Row& row, double max_integer = 2147483647.0) {
  Parameter p = make(row, ValueType::integer);
  p.max_integer = max_integer;
  p.get = [section, member](const CaseConfig& c) { return json(c.*section.*member); };
  p.set = [section, member](CaseConfig& c, const json& v) { c.*section.*member = static_cast<T>(v.get<double>()); };
  return p;
}

template <class S>
Parameter boolean(S CaseConfig::*section, bool S::*member, const Row& row) {
  Parameter p = make(row, ValueType::boolean);
  p.get = [section, member](const CaseConfig& c) { return json(c.*section.*member); };
  p.set = [section, member](CaseConfig& c, const json& v) { c.*section.*member = v.get<bool>(); };
  return p;
}

template <class S, class E>
Parameter choice(S CaseConfig::*section, E S::*member, std::vector<std::pair<std::string, E>> names, const Row& row) {
  Parameter p = make(row, ValueType::choice);
  for (const auto& n : names) p.options.push_back(n.first);
  p.get = [section, member, names](const CaseConfig& c) {
    for (const auto& [name, value] : names)
      if (value == c.*section.*member) return json(name);
    throw std::logic_error("a choice without a name");
  };
  p.set = [section, member, names](CaseConfig& c, const json& v) {
    for (const auto& [name, value] : names)
      if (name == v.get<std::string>()) c.*section.*member = value;
  };
  return p;
}

template <class S>
Parameter number_or_null(S CaseConfig::*section, std::optional<double> S::*member, const Row& row) {
  Parameter p = make(row, ValueType::number_or_null);
  p.get = [section, member](const CaseConfig& c) {
    const auto& v = c.*section.*member;
    return v ? json(*v) : json(nullptr);
  };
  p.set = [section, member](CaseConfig& c, const json& v) {
    c.*section.*member = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
  };
  return p;
}

template <class S>
Parameter numbers(S CaseConfig::*section, std::vector<double> S::*member, const Row& row) {
  Parameter p = make(row, ValueType::number_array);
  p.get = [section, member](const CaseConfig& c) { return json(c.*section.*member); };
  p.set = [section, member](CaseConfig& c, const json& v) { c.*section.*member = v.get<std::vector<double>>(); };
  return p;
}

using C = CaseConfig;

std::vector<Parameter> build_schema() {
  return {
      // geometry
      number(&C::geometry, &GeometryConfig::length,
             {"geometry.length", 6.0, "(0, 1000]", "cm", "channel length (inlet x = 0, outlet x = length)"}),
      number(&C::geometry, &GeometryConfig::height,
             {"geometry.height", 1.0, "(0, 100]", "cm", "half-channel height (axis y = 0, wall y = height)"}),
      boolean(&C::geometry, &GeometryConfig::sinus,
              {"geometry.sinus", false, "", "", "the aortic-sinus bulge of Test 2 (SPEC §5): wall y = height (1 + a sin²(π (x − x_s)/ℓ_s)) on [x_s, x_s + ℓ_s]"}),
      number(&C::geometry, &GeometryConfig::sinus_start,
             {"geometry.sinus_start", 2.0, "(0, inf)", "cm", "x_s, where the sinus starts", "< geometry.length"}),
      number(&C::geometry, &GeometryConfig::sinus_length,
             {"geometry.sinus_length", 1.6, "(0, inf)", "cm", "ℓ_s, the sinus length", "sinus_start + sinus_length ≤ geometry.length"}),
      number(&C::geometry, &GeometryConfig::sinus_amplitude,
             {"geometry.sinus_amplitude", 0.35, "[0, 1)", "1", "a, the sinus bulge relative to the height"}),
      number(&C::geometry, &GeometryConfig::aorta_height,
             {"geometry.aorta_height", 1.0, "(0, 100]", "cm", "half height of the aorta downstream of the valve",
              "> valve.length; the wall at hinge_x must stay geometry.height", "geometry.height"}),
      number(&C::geometry, &GeometryConfig::aorta_start,
             {"geometry.aorta_start", 3.0, "(0, inf)", "cm", "where the wall starts to change from height to aorta_height",
              "in (valve.hinge_x, sections.aorta_x − aorta_transition) when aorta_height ≠ height"}),
      number(&C::geometry, &GeometryConfig::aorta_transition,
             {"geometry.aorta_transition", 0.5, "(0, inf)", "cm", "length of the smooth (cosine) change of the wall height"}),
      // mesh
      number(&C::mesh, &MeshConfig::h, {"mesh.h", 1.0 / 32.0, "(0, 0.25]", "cm", "nominal cell size"}),
      number(&C::mesh, &MeshConfig::refinement,
             {"mesh.refinement", 1.0, "[1, 64]", "1", "cells of h / refinement on [refine_begin, refine_end]"}),
      number(&C::mesh, &MeshConfig::refine_begin,
             {"mesh.refine_begin", 0.0, "[0, inf)", "cm", "start of the refined region", "< geometry.length when refinement > 1"}),
      number(&C::mesh, &MeshConfig::refine_end,
             {"mesh.refine_end", 0.0, "[0, inf)", "cm", "end of the refined region", "in (refine_begin, geometry.length] when refinement > 1"}),
      number(&C::mesh, &MeshConfig::refine_y_end,
             {"mesh.refine_y_end", 0.0, "[0, 1]", "1",
              "with mesh.refinement > 1, the rows from the axis up to this fraction of the local channel height get "
              "cells h / refinement high too, blending back to h over a tenth of the height; the rows are the "
              "structured mesh's, so they are refined along the whole channel (0: the band refines x only, its "
              "cells h / refinement wide and h high)",
              "0 unless mesh.refinement > 1"}),
      number(&C::mesh, &MeshConfig::leaflet_refinement,
             {"mesh.leaflet_refinement", 1.0, "[1, 64]", "1",
              "> 1: an unstructured Gmsh mesh with cells of h / leaflet_refinement where the leaflet lives (its quarter-disc sweep widened by leaflet_margin), growing back to h",
              "1 when mesh.refinement > 1; needs a valve"}),
      number(&C::mesh, &MeshConfig::leaflet_margin,
             {"mesh.leaflet_margin", 0.1, "[0, 1]", "cm", "how far the refined region reaches beyond the leaflet's sweep (the gap under the closed tip, the upstream face)"}),
      // fluid
      number(&C::fluid, &FluidConfig::rho, {"fluid.rho", 1.0, "(0, inf)", "g/cm^3", "density"}),
      number(&C::fluid, &FluidConfig::eta, {"fluid.eta", 0.03, "(0, inf)", "P", "dynamic viscosity"}),
      boolean(&C::fluid, &FluidConfig::convection,
              {"fluid.convection", true, "", "", "Navier–Stokes (true) or Stokes (false)", "false for time.mode steady"}),
      boolean(&C::fluid, &FluidConfig::supg, {"fluid.supg", true, "", "", "SUPG stabilisation of the convection"}),
      choice(&C::fluid, &FluidConfig::supg_tau, {{"transient", SupgTauKind::transient}, {"steady", SupgTauKind::steady}},
             {"fluid.supg_tau", "steady", "", "",
              "the SUPG parameter τ = (τ_t⁻² + (2|w|/h)² + (4ν/h²)²)^(-1/2): steady without τ_t (the default: the "
              "solution has a limit as dt → 0), or transient with τ_t = dt/2 (the usual form and the paper's; τ then "
              "depends on dt and so does the solution, at first order; docs/numerics.md)"}),
      number(&C::fluid, &FluidConfig::pressure_stabilisation,
             {"fluid.pressure_stabilisation", 0.01, "[1e-6, inf)", "1",
              "Brezzi–Pitkäranta α (P1/P1 needs it: without it the matrix is singular; 1e-300 is, for UMFPACK)"}),
      choice(&C::fluid, &FluidConfig::pressure_stabilisation_form,
             {{"full", PressureStabilisationKind::full}, {"projected", PressureStabilisationKind::projected}},
             {"fluid.pressure_stabilisation_form", "full", "", "",
              "what the pressure stabilisation penalises: grad p (full: Brezzi–Pitkäranta, the paper's) or grad p minus "
              "its projection onto continuous P1, lagged by a step (projected: Codina & Blasco 1997; a smooth pressure "
              "is not penalised; docs/numerics.md)"}),
      integer(&C::fluid, &FluidConfig::refactorisation_interval,
              {"fluid.refactorisation_interval", 10, "[1, inf)", "steps", "LU factorisation every k steps, GMRES on it in between (with fluid.refactorise_above_iterations: the most steps on one factorisation)"}),
      integer(&C::fluid, &FluidConfig::refactorise_above_iterations,
              {"fluid.refactorise_above_iterations", 0, "[0, 30]", "1",
               "0: refactorise on the step schedule; n > 0 (FSI with the bordered or the adaptive solve): refactorise by need, at the step after one whose GMRES took more than n iterations per solve, and after refactorisation_interval steps on one factorisation (docs/performance.md)"}),
      number(&C::fluid, &FluidConfig::refactorisation_cost,
             {"fluid.refactorisation_cost", 15.0, "[0, inf)", "GMRES iterations",
              "what an LU factorisation is worth in GMRES iterations: while the augmented LU serves (the monolithic "
              "solve, the adaptive one at rest) it is refactorised by cost, once the last step's GMRES iterations reach "
              "the mean cost per step since the factorisation (at most fluid.refactorisation_interval steps on one; with "
              "fluid.refactorise_above_iterations set, either rule refactorises); 0: "
              "the step schedule (15: within the noise of the best measured at h = 1/32 and 1/64, docs/performance.md \"By cost\")"}),
      // inlet
      choice(&C::inlet, &InletConfig::kind,
             {{"paper_pulse", InletKind::paper_pulse}, {"constant", InletKind::constant}, {"ejection_flow", InletKind::ejection_flow}},
             {"inlet.kind", "paper_pulse", "", "",
              "the paper's periodic pressure pulse (SPEC §1, period t4), a constant pressure, or a prescribed flow "
              "(ejection_flow: a parabolic velocity inlet carrying a half-sine ejection and closing backflow, period t4)"}),
      number(&C::inlet, &InletConfig::p0, {"inlet.p0", 500.0, "", "dyn/cm^2", "pulse amplitude"}),
      number(&C::inlet, &InletConfig::t1, {"inlet.t1", 0.3, "(0, inf)", "s", "end of the +p0 plateau"}),
      number(&C::inlet, &InletConfig::t2, {"inlet.t2", 0.4, "(0, inf)", "s", "start of the −p0 plateau", "> t1"}),
      number(&C::inlet, &InletConfig::t3, {"inlet.t3", 0.7, "(0, inf)", "s", "end of the −p0 plateau", "≥ t2"}),
      number(&C::inlet, &InletConfig::t4, {"inlet.t4", 0.8, "(0, inf)", "s", "the period", "> t3"}),
      number(&C::inlet, &InletConfig::pressure, {"inlet.pressure", 500.0, "", "dyn/cm^2", "constant inlet pressure (kind constant)"}),
      number(&C::inlet, &InletConfig::outlet_pressure, {"inlet.outlet_pressure", 0.0, "", "dyn/cm^2", "outlet pressure"}),
      number(&C::inlet, &InletConfig::stroke_volume,
             {"inlet.stroke_volume", 10.0, "(0, 10000]", "cm^2", "ejection_flow: forward volume per cycle, full channel, per unit depth"}),
      number(&C::inlet, &InletConfig::ejection_time,
             {"inlet.ejection_time", 0.4, "(0, inf)", "s", "ejection_flow: duration of the half-sine ejection",
              "ejection_time + closing_time ≤ t4"}),
      number(&C::inlet, &InletConfig::closing_volume,
             {"inlet.closing_volume", 0.5, "[0, 10000]", "cm^2", "ejection_flow: volume of the closing backflow after the ejection"}),
      number(&C::inlet, &InletConfig::closing_time,
             {"inlet.closing_time", 0.05, "(0, inf)", "s", "ejection_flow: duration of the closing backflow"}),
      // valve
      choice(&C::valve, &ValveConfig::mode,
             {{"none", ValveMode::none}, {"free", ValveMode::free}, {"fixed", ValveMode::fixed}, {"prescribed", ValveMode::prescribed}},
             {"valve.mode", "free", "", "", "none (channel without valve), free (J ω̇ = M with the stops), fixed, prescribed θ(t)",
              "fixed or none for time.mode steady"}),
      number(&C::valve, &ValveConfig::hinge_x,
             {"valve.hinge_x", 2.0, "(0, inf)", "cm", "hinge abscissa", "< geometry.length"}),
      number(&C::valve, &ValveConfig::hinge_y,
             {"valve.hinge_y", 1.0, "(0, inf)", "cm", "hinge ordinate: the hinge is on the wall", "= the wall height at hinge_x",
              "the wall height at hinge_x"}),
      number(&C::valve, &ValveConfig::length,
             {"valve.length", 0.8, "(0, inf)", "cm", "leaflet length L", "< geometry.height; < hinge_y"}),
      number(&C::valve, &ValveConfig::inertia, {"valve.inertia", 0.51, "(0, inf)", "g cm^2/cm", "moment of inertia J about the hinge"}),
      number(&C::valve, &ValveConfig::block_deg, {"valve.block_deg", 45.0, "(0, 90)", "deg", "the opening stop θ_block"}),
      number(&C::valve, &ValveConfig::max_deg, {"valve.max_deg", 90.0, "(0, 90]", "deg", "the closing stop", "> block_deg"}),
      number(&C::valve, &ValveConfig::theta0_deg,
             {"valve.theta0_deg", 90.0, "(0, 90]", "deg", "initial angle", "in [block_deg, max_deg]"}),
      number(&C::valve, &ValveConfig::fixed_deg, {"valve.fixed_deg", 90.0, "(0, 90]", "deg", "angle of a fixed leaflet"}),
      numbers(&C::valve, &ValveConfig::prescribed_times,
              {"valve.prescribed_times", json::array(), "[0, inf)", "s", "θ(t) table times (periodic with the last)",
               "mode prescribed: ≥ 2 values, from 0, increasing"}),
      numbers(&C::valve, &ValveConfig::prescribed_deg,
              {"valve.prescribed_deg", json::array(), "(0, 90]", "deg", "θ(t) table angles", "as many as prescribed_times"}),
      // coupling
      choice(&C::coupling, &CouplingConfig::scheme,
             {{"implicit", CouplingSchemeKind::implicit}, {"geometry_explicit", CouplingSchemeKind::geometry_explicit}},
             {"coupling.scheme", "geometry_explicit", "", "",
              "fixed point on ω (the paper's), or the surface placed once per step at the extrapolated position "
              "(exact scalar solve in ω; the default: as accurate, cheaper, docs/performance.md)"}),
      choice(&C::coupling, &CouplingConfig::acceleration,
             {{"aitken", AccelerationKind::aitken}, {"constant", AccelerationKind::constant}},
             {"coupling.acceleration", "aitken", "", "", "Aitken's dynamic relaxation or a constant one"}),
      choice(&C::coupling, &CouplingConfig::augmented_solve,
             {{"monolithic", AugmentedSolveKind::monolithic},
              {"bordered", AugmentedSolveKind::bordered},
              {"adaptive", AugmentedSolveKind::adaptive}},
             {"coupling.augmented_solve", "adaptive", "", "",
              "the (u, p, e, λ) system: its LU when the leaflet moved (monolithic), the fluid's LU bordered by the Schur complement of e, λ "
              "(bordered), or bordered while the leaflet moves and monolithic while it rests (adaptive, the default: 10 % less wall time "
              "than bordered on the default study, docs/performance.md); same solution to the GMRES tolerance"}),
      number(&C::coupling, &CouplingConfig::relaxation,
             {"coupling.relaxation", 0.5, "[0.05, 1]", "1", "initial (Aitken) or fixed (constant) relaxation"}),
      number(&C::coupling, &CouplingConfig::tolerance, {"coupling.tolerance", 1e-6, "(0, 1)", "1", "relative fixed-point tolerance on ω"}),
      number(&C::coupling, &CouplingConfig::absolute_tolerance,
             {"coupling.absolute_tolerance", 1e-8, "(0, inf)", "rad/s", "absolute fixed-point tolerance on ω"}),
      integer(&C::coupling, &CouplingConfig::max_iterations,
              {"coupling.max_iterations", 50, "[1, 10000]", "1", "coupling iterations per step before the case fails"}),
      // surface
      choice(&C::surface, &SurfaceConfig::pressure_jump,
             {{"heaviside", PressureJumpKind::heaviside}, {"none", PressureJumpKind::none}},
             {"surface.pressure_jump", "heaviside", "", "",
              "the pressure across the leaflet: heaviside (enriched on the cut triangles, it can jump) or none (the paper's continuous P1 pressure)"}),
      choice(&C::surface, &SurfaceConfig::tip_rule,
             {{"extended", TipRuleKind::extended}, {"tip_element", TipRuleKind::tip_element}, {"crack", TipRuleKind::crack}},
             {"surface.tip_rule", "extended", "", "",
              "heaviside at the free tip: the tip triangle cut by the leaflet's line (extended), not enriched (tip_element), or its nodes not enriched (crack)"}),
      number(&C::surface, &SurfaceConfig::spacing_factor,
             {"surface.spacing_factor", 1.5, "[0.5, 10]", "1",
              "the multiplier points lie about this many local cell sizes apart along the surface (the local size: the "
              "mean of sqrt(2 × area) of the triangles the surface crosses; about 1 gave oscillating multipliers, SPEC "
              "§2). On cells much longer one way than the other (mesh.refinement without refine_y_end, or the converse) "
              "two points may fall in one cell: the run then fails naming them, and a larger factor is the remedy"}),
      // time
      choice(&C::time, &TimeConfig::mode, {{"transient", TimeMode::transient}, {"steady", TimeMode::steady}},
             {"time.mode", "transient", "", "", "time stepping, or one steady Stokes solve",
              "steady: fluid.convection false, valve.mode fixed or none, inlet.kind constant"}),
      number(&C::time, &TimeConfig::dt, {"time.dt", 1e-3, "(0, 0.1]", "s", "time step"}),
      choice(&C::time, &TimeConfig::integrator, {{"euler", TimeIntegratorKind::euler}, {"bdf2", TimeIntegratorKind::bdf2}},
             {"time.integrator", "bdf2", "", "",
              "the time derivative of the fluid and the leaflet: BDF2 for both, with extrapolated convection (second "
              "order, the default; its first step, a step after a change of dt and the leaflet's step off a stop are "
              "first-order steps), or semi-implicit Euler with the leaflet's mid-point scheme (first order, the paper's; "
              "docs/numerics.md)"}),
      integer(&C::time, &TimeConfig::cycles, {"time.cycles", 5, "[1, 1000]", "1", "simulated periods of the pulse"}),
      number(&C::time, &TimeConfig::periodicity,
             {"time.periodicity", 0.0, "[0, 0.5]", "1",
              "stop when the compared indices of two consecutive cycles agree within this relative tolerance, or those of every cycle and the one two before over the last four (a period of two cycles, whose indices are then the mean of the two; 0: run time.cycles cycles)",
              "0 unless transient with a periodic inlet (paper_pulse or ejection_flow)"}),
      integer(&C::time, &TimeConfig::min_cycles,
              {"time.min_cycles", 2, "[2, 1000]", "1", "cycles run before the periodicity is checked", "≤ time.cycles when time.periodicity > 0"}),
      integer(&C::time, &TimeConfig::average_cycles,
              {"time.average_cycles", 1, "[1, 10]", "1",
               "the case's indices are the mean of its last this many cycles' indices (1: the last cycle's; for a response that alternates or drifts from cycle to cycle, docs/performance.md)",
               "≤ time.cycles; ≤ time.min_cycles when time.periodicity > 0; 1 unless transient with a periodic inlet"}),
      number(&C::time, &TimeConfig::t_end,
             {"time.t_end", 0.0, "[0, inf)", "s", "end time", "paper pulse: = cycles × t4 when given; constant inlet: required, > 0; steady: 0",
              "cycles × inlet.t4 (paper pulse), 0 (steady)"}),
      // sections
      number(&C::sections, &SectionsConfig::ventricle_x,
             {"sections.ventricle_x", 1.0, "(0, inf)", "cm", "the ventricle section V", "< valve.hinge_x"}),
      number(&C::sections, &SectionsConfig::aorta_x,
             {"sections.aorta_x", 5.0, "(0, inf)", "cm", "the aorta section A", "in (hinge_x + valve.length, geometry.length)"}),
      number_or_null(&C::sections, &SectionsConfig::doppler_x,
                     {"sections.doppler_x", nullptr, "(0, inf)", "cm", "Doppler sample volume; null: at the vena contracta",
                      "< geometry.length"}),
      choice(&C::sections, &SectionsConfig::vena_contracta,
             {{"peak_flow_section", VenaContractaKind::peak_flow_section}, {"envelope", VenaContractaKind::envelope}},
             {"sections.vena_contracta", "peak_flow_section", "", "",
              "where the vena-contracta quantities are read: at the candidate section of smallest jet area at peak flow, "
              "held over the cycle (peak_flow_section, the paper's); or at every step the extremum over the candidate "
              "sections up to A (envelope): the highest peak velocity (a continuous-wave Doppler's envelope along its "
              "beam), the lowest section-mean pressure (a catheter pulled back through the jet) and the smallest positive "
              "jet area. The envelope does not jump between near-equal jet-area minima (docs/results.md)"}),
      number(&C::sections, &SectionsConfig::vena_contracta_tolerance,
             {"sections.vena_contracta_tolerance", 0.0, "[0, 0.1]", "1",
              "jet areas within about this fraction of the least count as minima alike: the vena contracta is the "
              "centroid of the dip about the argmin (the adjacent candidates with a <= (1 + 5 tolerance) a_min) "
              "weighted by exp(-(a - a_min)/(tolerance a_min)), its waveforms interpolated between the two "
              "candidates about it; it moves continuously where an argmin jumps between near-equal minima (0: the "
              "argmin; docs/results.md)"}),
      number(&C::sections, &SectionsConfig::spacing,
             {"sections.spacing", 0.05, "(0, 1]", "cm", "spacing of the vena-contracta candidate sections"}),
      integer(&C::sections, &SectionsConfig::samples,
              {"sections.samples", 0, "[0, 100000]", "1", "points per section profile; 0: 4 per cell", "0 or ≥ 3"}),
      // output
      numbers(&C::output, &OutputConfig::snapshot_times,
              {"output.snapshot_times", json::array(), "[0, inf)", "s", "fields (and leaflet) written at the nearest steps",
               "≤ time.t_end, increasing",
               "paper pulse: peak opening, closed valve and end of the last cycle; constant: t_end; steady: 0"}),
      integer(&C::output, &OutputConfig::checkpoint_every,
              {"output.checkpoint_every", 200, "[0, inf)", "steps", "steps between checkpoints (0: none)"}, 1e15),
      // limits
      number(&C::limits, &LimitsConfig::wall_time_s,
             {"limits.wall_time_s", 3600.0, "(0, inf)", "s", "a case running longer fails with this reason"}),
      integer(&C::limits, &LimitsConfig::memory_mb,
              {"limits.memory_mb", 4096, "[0, 1048576]", "MB",
               "address-space limit of the case's worker process (setrlimit RLIMIT_AS): a case needing more fails "
               "with this reason instead of swapping the machine (0: no limit; not applied in sanitizer builds)"}),
      // uncertainty
      number(&C::uncertainty, &UncertaintyConfig::mesh_ratio,
             {"uncertainty.mesh_ratio", 1.0, "[1, 4]", "1",
              "a companion run on a mesh this many times coarser gives every index an error bar (1: none)"}),
      number(&C::uncertainty, &UncertaintyConfig::order,
             {"uncertainty.order", 1.0, "(0, 4]", "1",
              "order of convergence assumed for the error bar (levels 3: the formal order the observed one is held to)"}),
      number(&C::uncertainty, &UncertaintyConfig::safety_factor,
             {"uncertainty.safety_factor", 3.0, "[1, 10]", "1", "safety factor of the grid-convergence index (3: two grids)"}),
      integer(&C::uncertainty, &UncertaintyConfig::levels,
              {"uncertainty.levels", 2, "[2, 3]", "1",
               "meshes of the ladder, the case's included: 2 = one companion (the order assumed), 3 = two, at "
               "mesh_ratio and mesh_ratio^2 (the observed order and Richardson's extrapolation)"}),
      // reference
      boolean(&C::reference, &ReferenceConfig::body_fitted,
              {"reference.body_fitted", false, "", "",
               "also solve the case body-fitted (slit mesh, P2/P1, reaction loads) and write reference.json with the "
               "gaps of Q, P_visc, F_x, F_y, M (steady) or of the last cycle's and the forward phase's volumes, work, dissipation and loads, "
               "with reference_series.csv (transient: from rest, the case's dt and scheme)",
               "valve.mode fixed, straight channel; steady with inlet.kind constant, or transient with paper_pulse"}),
      number(&C::reference, &ReferenceConfig::h,
             {"reference.h", 0.03125, "(0, 0.25]", "cm",
              "body-fitted mesh size along the leaflet (2h far away, graded towards the tip)"}),
  };
}

}  // namespace

Interval Interval::parse(std::string_view notation) {
  Interval i;
  if (notation.empty()) return i;
  i.text = std::string(notation);
  const auto comma = notation.find(',');
  const auto bad = [&] { throw std::logic_error("schema: bad interval \"" + std::string(notation) + "\""); };
  if (notation.size() < 5 || comma == std::string_view::npos) bad();
  i.lower_open = notation.front() == '(';
  i.upper_open = notation.back() == ')';
  const auto bound = [&](std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    double v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) bad();
    return v;
  };
  i.lower = bound(notation.substr(1, comma - 1));
  i.upper = bound(notation.substr(comma + 1, notation.size() - comma - 2));
  return i;
}

bool Interval::contains(double x) const {
  return (lower_open ? x > lower : x >= lower) && (upper_open ? x < upper : x <= upper);
}

std::string Interval::requirement() const {
  const bool unbounded_above = std::isinf(upper);
  if (unbounded_above && lower == 0 && lower_open) return "must be positive";
  if (unbounded_above && !lower_open) return "must be at least " + shortest(lower);
  const auto side = [](double v) { return std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : shortest(v); };
  return std::string("must lie in ") + (lower_open ? "(" : "[") + side(lower) + ", " + side(upper) +
         (upper_open ? ")" : "]");
}

std::string Parameter::type_name() const {
  switch (type) {
    case ValueType::number: return "number";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::choice: return "string";
    case ValueType::number_or_null: return "number or null";
    case ValueType::number_array: return "array of numbers";
  }
  return "?";
}

const std::vector<Parameter>& schema() {
  static const std::vector<Parameter> table = build_schema();
  return table;
}

const Parameter* find_parameter(std::string_view path) {
  for (const auto& p : schema())
    if (p.path == path) return &p;
  return nullptr;
}

const std::vector<std::string>& section_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& p : schema())
      if (n.empty() || n.back() != p.section) n.push_back(p.section);
    return n;
  }();
  return names;
}

std::vector<std::string> keys_of(std::string_view section) {
  std::vector<std::string> keys;
  for (const auto& p : schema())
    if (p.section == section) keys.push_back(p.key);
  return keys;
}

CaseConfig default_config() {
  CaseConfig c;
  for (const auto& p : schema()) p.set(c, p.default_value);
  return c;
}

namespace {

// The JSON Schema of one key's value.
json value_schema(const Parameter& p) {
  json number = {{"type", "number"}};
  if (std::isfinite(p.range.lower)) number[p.range.lower_open ? "exclusiveMinimum" : "minimum"] = p.range.lower;
  if (std::isfinite(p.range.upper)) number[p.range.upper_open ? "exclusiveMaximum" : "maximum"] = p.range.upper;
  json v;
  switch (p.type) {
    case ValueType::number: v = number; break;
    case ValueType::integer:
      v = number;
      v["type"] = "integer";
      break;
    case ValueType::boolean: v = {{"type", "boolean"}}; break;
    case ValueType::choice: v = {{"enum", p.options}}; break;
    case ValueType::number_or_null:
      v = number;
      v["type"] = json::array({"number", "null"});
      break;
    case ValueType::number_array: v = {{"type", "array"}, {"items", number}}; break;
  }
  std::string description = p.doc;
  if (!p.unit.empty() && p.unit != "1") description += " [" + p.unit + "]";
  if (!p.rule.empty()) description += "; " + p.rule;
  if (!p.derived.empty()) description += "; default derived: " + p.derived;
  v["description"] = description;
  if (p.derived.empty()) v["default"] = p.default_value;
  return v;
}

json configuration_defs() {
  json defs = json::object();
  json sections = json::object();
  for (const auto& section : section_names()) {
    json keys = json::object();
    for (const auto& p : schema())
      if (p.section == section) keys[p.key] = value_schema(p);
    defs[section] = {{"type", "object"}, {"additionalProperties", false}, {"properties", keys}};
    sections[section] = {{"$ref", "#/$defs/" + section}};
  }
  defs["configuration"] = {{"type", "object"}, {"additionalProperties", false}, {"properties", sections}};
  return defs;
}

const char* const kNamePattern = "^[A-Za-z0-9][A-Za-z0-9_.-]*$";

std::string markdown_value(const json& v) {
  if (v.is_number()) return shortest(v.get<double>());
  if (v.is_string()) return "`\"" + v.get<std::string>() + "\"`";
  return "`" + v.dump() + "`";
}

}  // namespace

nlohmann::json protocol_json_schema() {
  json defs = configuration_defs();
  json case_properties = {{"name", {{"type", "string"}, {"pattern", kNamePattern}, {"maxLength", 64}}},
                          {"grade", {{"type", "number"}, {"description", "stenosis grade (larger = stronger)"}}}};
  for (const auto& section : section_names()) case_properties[section] = {{"$ref", "#/$defs/" + section}};
  std::vector<std::string> sweepable, quantities;
  for (const auto& p : schema())
    if (p.sweepable()) sweepable.push_back(p.path);
  for (const auto& q : contract::kQuantities) quantities.emplace_back(q.key);
  return {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "Aortic valve stenosis study protocol (docs/protocols.md)"},
      {"type", "object"},
      {"additionalProperties", false},
      {"properties",
       {{"schema_version", {{"const", 1}}},
        {"name", {{"type", "string"}, {"pattern", kNamePattern}, {"maxLength", 64}}},
        {"description", {{"type", "string"}}},
        {"limits",
         {{"type", "object"},
          {"additionalProperties", false},
          {"properties",
           {{"max_cases",
             {{"type", "integer"},
              {"minimum", 1},
              {"maximum", 100000},
              {"default", 1000},
              {"description", "the most cases the protocol may generate (counted before any is built)"}}}}}}},
        {"base", {{"$ref", "#/$defs/configuration"}}},
        {"cases",
         {{"type", "array"},
          {"minItems", 1},
          {"items", {{"type", "object"}, {"required", {"name"}}, {"additionalProperties", false}, {"properties", case_properties}}}}},
        {"sweep",
         {{"type", "object"},
          {"required", {"parameters"}},
          {"additionalProperties", false},
          {"properties",
           {{"parameters",
             {{"type", "object"},
              {"minProperties", 1},
              {"propertyNames", {{"enum", sweepable}}},
              {"additionalProperties", {{"type", "array"}, {"minItems", 1}}}}},
            {"grade", {{"enum", sweepable}}},
            {"name", {{"type", "string"}, {"pattern", kNamePattern}, {"maxLength", 64}}}}}}},
        {"checks",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"required", {"quantity", "expected"}},
            {"additionalProperties", false},
            {"properties",
             {{"quantity", {{"enum", quantities}}},
              {"expected", {{"enum", {"increasing", "decreasing"}}}},
              {"cases", {{"type", "array"}, {"minItems", 2}, {"items", {{"type", "string"}}}}},
              {"tie_tolerance", {{"type", "number"}, {"minimum", 0}, {"exclusiveMaximum", 1}}}}}}}}}}},
      {"$defs", defs}};
}

std::string markdown_key_tables() {
  std::string out;
  for (const auto& section : section_names()) {
    out += "### `" + section + "`\n\n| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& p : schema()) {
      if (p.section != section) continue;
      std::string allowed = p.range.text;
      if (p.type == ValueType::choice)
        for (const auto& o : p.options) allowed += (allowed.empty() ? "" : ", ") + markdown_value(o);
      if (!p.rule.empty()) allowed += (allowed.empty() ? "" : "; ") + p.rule;
      const std::string fallback = p.derived.empty() ? markdown_value(p.default_value) : "derived: " + p.derived;
      out += "| `" + p.key + "` | " + p.type_name() + " | " + p.unit + " | " + fallback + " | " + allowed + " | " +
             p.doc + " |\n";
    }
    out += "\n";
  }
  return out;
}

}  // namespace study
