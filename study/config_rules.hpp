#pragma once
// The rules between keys of a case configuration (docs/protocols.md "allowed" column and its
// notes), and the derived values (valve.hinge_y, time.t_end, output.snapshot_times). Applied
// after the schema's per-key types and ranges; each broken rule throws a ProtocolError naming the
// key to change. Not part of the public API.
#include "study/case_config.hpp"
#include "study/resolver.hpp"

namespace study::detail {

// The wall ordinate at x: `height`, changed smoothly to `aorta_height` over
// [aorta_start, aorta_start + aorta_transition] (h + (h_A − h)(1 − cos(π s))/2), times the SPEC §5
// sinus bulge (1 + a sin²(π (x − x_s)/ℓ_s)) on [x_s, x_s + ℓ_s]. The one definition: the mesh's wall
// (to_engine.cpp), the hinge height and the section widths of the indices use it.
double wall_height(const GeometryConfig& g, double x);
// Whether the wall is not flat (a sinus or another aorta height).
bool varies_along_x(const GeometryConfig& g);

void apply_rules(const Resolver& r, CaseConfig& c);
// The sizes the case would allocate (steps, mesh cells, sections, samples) against the reader
// limits (study/protocol_limits.hpp); study/config_size_rules.cpp. Part of apply_rules.
void size_rules(const Resolver& r, const CaseConfig& c);
double estimated_triangles(const CaseConfig& c);

}  // namespace study::detail
