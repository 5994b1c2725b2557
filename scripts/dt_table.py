#!/usr/bin/env python3
# The time-step table of docs/performance.md from the summary.json of protocols/dt_study.json:
# each index at dt = 2e-3, 1e-3, 5e-4, its change against 5e-4 and the observed order.
# Usage: python3 scripts/dt_table.py RESULTS/summary.json
import json,math,sys
s=json.load(open(sys.argv[1]))
keys=['el_true','dissipation_cycle','tpg_catheter_mean','tpg_net_mean','tpg_doppler_mean','eoa_doppler','eoa_gorlin_net','eoa_gorlin_vc','eoa_true_jet','el_garcia','elco','forward_volume','regurgitant_fraction']
cases={c['name']:c for c in s['cases']}
print('| case | quantity | dt = 2e-3 | 1e-3 | 5e-4 | 1e-3 vs 5e-4 | 2e-3 vs 5e-4 | observed order |')
print('|---|---|---|---|---|---|---|---|')
worst={}
for b in ['block10','block20','block45']:
    for k in keys:
        v=[cases.get('%s_dt_%s'%(b,d),{}).get('quantities',{}).get(k) for d in ['0.002','0.001','5e-04']]
        if any(x is None or not isinstance(x,(int,float)) for x in v): continue
        r1=(v[1]-v[2])/abs(v[2]) if v[2] else float('nan'); r2=(v[0]-v[2])/abs(v[2]) if v[2] else float('nan')
        d1=v[0]-v[1]; d2=v[1]-v[2]
        p=math.log2(abs(d1/d2)) if d2!=0 and d1!=0 else float('nan')
        worst.setdefault(k,[]).append(abs(r1))
        print('| %s | %s | %.5g | %.5g | %.5g | %+.2f %% | %+.2f %% | %.2f |'%(b,k,v[0],v[1],v[2],100*r1,100*r2,p))
print()
for k,w in worst.items(): print(k,'max |1e-3 vs 5e-4| = %.2f %%'%(100*max(w)))
