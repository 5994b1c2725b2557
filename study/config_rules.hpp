#pragma once
// The rules between keys of a case configuration (docs/protocols.md "allowed" column and its
// notes), and the derived values (valve.hinge_y, time.t_end, output.snapshot_times). Applied
// after the schema's per-key types and ranges; each broken rule throws a ProtocolError naming the
// key to change. Not part of the public API.
#include "study/case_config.hpp"
#include "study/resolver.hpp"

namespace study::detail {

// The wall ordinate at x (SPEC §5 sinus: height (1 + a sin²(π (x − x_s)/ℓ_s)) on [x_s, x_s + ℓ_s]).
double wall_height(const GeometryConfig& g, double x);

void apply_rules(const Resolver& r, CaseConfig& c);

}  // namespace study::detail
