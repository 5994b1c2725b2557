#!/usr/bin/env python3
"""Freeze the leaflet motion of a finished study into a protocol with `valve.mode` prescribed.

Each case's θ(t) over its response's last period (its `quality.period_cycles` cycles when the
case is periodic, else its last `quality.averaged_cycles` cycles: the span its indices average;
the period is the case's own `inlet.t4`, from its case.json) is taken from its series.csv, one
point per time step, and written as the case's `valve.prescribed_times` / `valve.prescribed_deg`
(periodic with that span). Run on other meshes, the protocol moves every leaflet exactly alike,
so what changes between the meshes is the flow's own discretisation error, not the leaflet
dynamics' (docs/validation.md, "The flow alone under a frozen motion"). A span that does not end
at its start angle (a response periodic on no test, like the default study's 20° case) is closed
by ramping its last 0.1 s linearly onto the start angle; the ramp is printed.

Usage: scripts/prescribe_motion.py STUDY_FOLDER OUT.json [--mesh-h H]
  STUDY_FOLDER  a finished study (its protocol.json; each case's case.json, series.csv, indices.json)
  --mesh-h H    set mesh.h of the new protocol, in its base and in every case that sets its own
A protocol with a sweep is refused (its cases have no entry of their own to prescribe in)."""
import argparse
import csv
import json
import os
import sys

RAMP = 0.1  # s: the closing ramp of a span that does not end at its start angle
MAX_POINTS = 10_000  # the protocol reader's limit on an array (docs/protocols.md, "Reader limits")


def last_span(folder, name):
    config = json.load(open(os.path.join(folder, name, "case.json")))["config"]
    period = config["inlet"]["t4"]
    if config["inlet"]["kind"] == "constant" or config["time"]["mode"] != "transient":
        sys.exit(f"{name}: not transient with a periodic inlet: there is no cycle to freeze")
    quality = json.load(open(os.path.join(folder, name, "indices.json")))["quality"]
    cycles = quality["period_cycles"] if quality.get("periodic") else int(quality.get("averaged_cycles") or 1)
    with open(os.path.join(folder, name, "series.csv")) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    t_col, theta_col = header.index("t [s]"), header.index("theta [deg]")
    # series.csv starts at step 1; the initial state (t = 0) is the case's theta0_deg.
    samples = [(0.0, config["valve"]["theta0_deg"])] + [(float(r[t_col]), float(r[theta_col])) for r in rows[1:]]
    span = cycles * period
    start = samples[-1][0] - span
    if start < -1e-9:
        sys.exit(f"{name}: the run holds {samples[-1][0]} s, less than its last {cycles} cycle(s) of {period} s")
    points = [(t - start, theta) for t, theta in samples if t >= start - 1e-9]
    if abs(points[0][0]) > 1e-9:
        sys.exit(f"{name}: no time step at t = {start} s (the span must start on a step)")
    if len(points) > MAX_POINTS:
        sys.exit(f"{name}: {len(points)} steps in the span, more than a protocol array holds ({MAX_POINTS}): "
                 "a coarser time step or a shorter period")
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
    if "sweep" in protocol or "cases" not in protocol:
        sys.exit("the study's protocol has a sweep (or no cases): list its cases explicitly first")
    for case in protocol["cases"]:
        cycles, times, degrees, gap = last_span(args.study, case["name"])
        case.setdefault("valve", {}).update(
            {"mode": "prescribed", "theta0_deg": degrees[0], "prescribed_times": times, "prescribed_deg": degrees})
        if args.mesh_h and "h" in case.get("mesh", {}):
            case["mesh"]["h"] = args.mesh_h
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
