#!/usr/bin/env python3
# The time-step tables of docs/performance.md ("Time step") from the summary.json of
# protocols/dt_study.json (or dt_study_fixed.json): per time scheme (time.integrator, and
# fluid.supg_tau where swept), each index at every dt, its
# change against the finest dt, and the observed order of the last three dt (log2 of the ratio of
# successive differences; meaningless where the differences are at the level of the section
# sampling, below about 0.1 %).
# Usage: python3 scripts/dt_table.py RESULTS/summary.json
import json
import math
import os
import re
import sys

KEYS = ['el_true', 'dissipation_cycle', 'tpg_catheter_mean', 'tpg_net_mean', 'tpg_doppler_mean', 'eoa_doppler',
        'eoa_gorlin_net', 'eoa_gorlin_vc', 'eoa_true_jet', 'el_garcia', 'elco', 'forward_volume', 'regurgitant_fraction']

summary = json.load(open(sys.argv[1]))
study_dir = os.path.dirname(os.path.abspath(sys.argv[1]))
runs = {}  # (scheme, case) -> {dt: quantities}
for c in summary['cases']:
    name = c['name']
    dt = re.search(r'_dt_([0-9.e+-]+?)(?:_|$)', name)
    base = name.split('_')[0]
    if not dt or c.get('status') != 'complete':
        continue
    # The scheme as the case ran it (its resolved configuration), swept or set in the base.
    config = json.load(open(os.path.join(study_dir, c['directory'], 'case.json')))['config']
    label = '%s, supg_tau %s' % (config['time']['integrator'], config['fluid']['supg_tau'])
    runs.setdefault((label, base), {})[float(dt.group(1))] = c['quantities']

worst = {}
for scheme in sorted({s for s, _ in runs}):
    dts = sorted({dt for (s, _), v in runs.items() if s == scheme for dt in v}, reverse=True)
    finest = dts[-1]
    print('\n%s\n' % scheme)
    print('| case | quantity | ' + ' | '.join('dt = %g' % d for d in dts) + ' | ' +
          ' | '.join('%g vs %g' % (d, finest) for d in dts[:-1]) + ' | observed order |')
    print('|---|---|' + '---|' * (2 * len(dts)))
    for (s, base), values in sorted(runs.items()):
        if s != scheme:
            continue
        for k in KEYS:
            v = [values.get(d, {}).get(k) for d in dts]
            if any(not isinstance(x, (int, float)) for x in v):
                continue
            changes = [(x - v[-1]) / abs(v[-1]) if v[-1] else float('nan') for x in v[:-1]]
            d1, d2 = v[-3] - v[-2], v[-2] - v[-1]
            order = math.log2(abs(d1 / d2)) if d1 and d2 else float('nan')
            i = dts.index(1e-3) if 1e-3 in dts else 0
            worst.setdefault((scheme, k), []).append(abs(changes[i]) if i < len(changes) else float('nan'))
            print('| %s | %s | ' % (base, k) + ' | '.join('%.5g' % x for x in v) + ' | ' +
                  ' | '.join('%+.2f %%' % (100 * r) for r in changes) + ' | %.2f |' % order)
print()
for (scheme, k), w in worst.items():
    print('%s %s: max |dt = 1e-3 against the finest| = %.2f %%' % (scheme, k, 100 * max(w)))
