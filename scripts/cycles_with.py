#!/usr/bin/env python3
"""The indices of every recorded cycle of a complete case, recomputed with other `sections` keys
(the vena-contracta rule, its tolerance, the Doppler section): the run's files are read again, the
flow is not rerun. Makes a scratch folder holding links to the case's sections.csv and series.csv
and its case.json with the keys changed, runs `study cycles` on it, prints its CSV, and with
--mean N the mean of the last N cycles (what indices.json reports with time.average_cycles N).
Usage: scripts/cycles_with.py CASE_FOLDER '{"vena_contracta_tolerance": 0.01}' [--mean N] [--study EXE]
Example (docs/validation.md, "A vena contracta that does not jump"):
  scripts/cycles_with.py /tmp/default_c/sinus_block45 '{"vena_contracta": "envelope"}' --mean 2"""
import argparse
import csv
import io
import json
import os
import subprocess
import sys
import tempfile


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case_folder")
    parser.add_argument("sections", help="JSON object of sections keys, e.g. '{\"vena_contracta\": \"envelope\"}'")
    parser.add_argument("--mean", type=int, default=0, help="print the mean of the last N cycles instead")
    parser.add_argument("--study", default=os.path.join(os.path.dirname(__file__), "..", "build", "study", "study"))
    args = parser.parse_args()
    keys = json.loads(args.sections)
    if not isinstance(keys, dict):
        sys.exit("sections must be a JSON object, got " + args.sections)
    source = os.path.abspath(args.case_folder)
    with open(os.path.join(source, "case.json")) as f:
        case = json.load(f)
    # Keys newer than the run are welcome; `study cycles` rejects unknown keys and bad values.
    case["config"]["sections"].update(keys)
    with tempfile.TemporaryDirectory(prefix="cycles_with_") as scratch:
        for name in ("sections.csv", "series.csv"):
            os.symlink(os.path.join(source, name), os.path.join(scratch, name))
        with open(os.path.join(scratch, "case.json"), "w") as f:
            json.dump(case, f)
        run = subprocess.run([args.study, "cycles", scratch], capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(run.stderr.strip() or f"{args.study} cycles failed with exit code {run.returncode}")
        table = run.stdout
    rows = list(csv.DictReader(io.StringIO(table)))
    if not rows:
        # `study cycles` skips a cycle it cannot compute; none computed means the keys ask for data
        # the run did not record (e.g. a doppler_x that is not one of its sections).
        sys.exit("no cycle's indices could be computed with " + args.sections + " (a doppler_x must be one of "
                 "the run's sections: the open tip's abscissa plus multiples of sections.spacing)")
    if args.mean <= 0:
        sys.stdout.write(table)
        return
    rows = rows[-args.mean:]
    if len(rows) < args.mean:
        sys.exit(f"only {len(rows)} recorded cycles, fewer than --mean {args.mean}")
    print("quantity,mean of cycles " + " ".join(r["cycle"] for r in rows))
    for key in rows[0]:
        if key in ("cycle", "t_end [s]"):
            continue
        print(f"{key},{sum(float(r[key]) for r in rows) / len(rows):.10g}")


if __name__ == "__main__":
    main()
