#!/usr/bin/env python3
"""Freeze the leaflet motion of a finished study into a protocol with `valve.mode` prescribed.

Each case's θ(t) over its response's last period (one cycle when the case is periodic with a
period of one, else its last `quality.averaged_cycles` cycles: the span its indices average) is
taken from its series.csv, one point per time step, and written as `valve.prescribed_times` /
`valve.prescribed_deg` (periodic with that span). Run on other meshes, the protocol moves every
leaflet exactly alike, so what changes between the meshes is the flow's own discretisation
error, not the leaflet dynamics' (docs/validation.md, "The flow alone under a frozen motion").
A span that does not end at its start angle (a response that is periodic on no mesh) is closed
by ramping its last 0.1 s linearly onto the start angle; the ramp is printed.

Usage: scripts/prescribe_motion.py STUDY_FOLDER OUT.json [--mesh-h H]
  STUDY_FOLDER  a finished study (its protocol.json and each case's series.csv, indices.json)
  --mesh-h H    set base.mesh.h of the new protocol (default: the study's)"""
import argparse
import csv
import json
import os
import sys

RAMP = 0.1  # s: the closing ramp of a span that does not end at its start angle


def last_span(folder, case, period):
    quality = json.load(open(os.path.join(folder, case, "indices.json")))["quality"]
    cycles = 1 if quality.get("periodic") and quality.get("period_cycles") == 1 else int(quality.get("averaged_cycles") or 1)
    with open(os.path.join(folder, case, "series.csv")) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    t_col, theta_col = header.index("t [s]"), header.index("theta [deg]")
    samples = [(float(r[t_col]), float(r[theta_col])) for r in rows[1:]]
    span = cycles * period
    start = samples[-1][0] - span
    if start < -1e-9:
        sys.exit(f"{case}: the run holds {samples[-1][0]} s, less than its last {cycles} cycle(s) of {period} s")
    # The step at the span's start; t = 0 in series.csv is the initial state, not a row.
    points = [(t - start, theta) for t, theta in samples if t >= start - 1e-9]
    if abs(points[0][0]) > 1e-9:
        sys.exit(f"{case}: no time step at t = {start} s (the span must start on a step)")
    times = [0.0] + [round(t, 12) for t, _ in points[1:]]
    degrees = [min(90.0, theta) for _, theta in points]
    gap = degrees[0] - degrees[-1]
    if abs(gap) > 1e-6:
        for i, t in enumerate(times):
            if t > span - RAMP:
                degrees[i] = min(90.0, degrees[i] + gap * (t - (span - RAMP)) / RAMP)
    return cycles, times, degrees, gap


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study")
    parser.add_argument("out")
    parser.add_argument("--mesh-h", type=float)
    args = parser.parse_args()
    protocol = json.load(open(os.path.join(args.study, "protocol.json")))
    inlet = protocol["base"].get("inlet", {})
    period = inlet.get("t4")
    if inlet.get("kind", "paper_pulse") == "constant" or not period:
        sys.exit("the study's inlet is not periodic: there is no cycle to freeze")
    for case in protocol["cases"]:
        cycles, times, degrees, gap = last_span(args.study, case["name"], period)
        case.setdefault("valve", {}).update(
            {"mode": "prescribed", "theta0_deg": degrees[0], "prescribed_times": times, "prescribed_deg": degrees})
        ramp = f", its last {RAMP} s ramped by {gap:+.3f} deg onto the start" if abs(gap) > 1e-6 else ""
        print(f"{case['name']}: the last {cycles} cycle(s), {len(times)} points, from {degrees[0]:.3f} deg{ramp}")
    protocol["name"] = protocol["name"] + "_prescribed"
    protocol["description"] = (f"{protocol['name']}: every leaflet moves as in the last period of its free run in "
                               f"{os.path.abspath(args.study)} (scripts/prescribe_motion.py). " + protocol.get("description", ""))
    if args.mesh_h:
        protocol["base"].setdefault("mesh", {})["h"] = args.mesh_h
    with open(args.out + ".tmp", "w") as f:
        json.dump(protocol, f, indent=1)
    os.replace(args.out + ".tmp", args.out)


if __name__ == "__main__":
    main()
