#!/usr/bin/python3
import sys, json
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print("| case | receiver | RMS diff | peak diff | shift [ms] | corr | PPV soilfe [mm/s] | PPV sw4 [mm/s] |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['label']} | {r['receiver']} | {100*r['rms_diff']:.1f} % | {100*r['peak_diff']:.1f} % | "
          f"{r['shift_ms']:+.2f} | {r['corr']:.4f} | {1e3*r['ppv_soilfe']:.4f} | {1e3*r['ppv_sw4']:.4f} |")
# block effect at each receiver: PPV with / without block, per code
print("\n| soilfe / sw4 case | receiver | PPV ratio block/homog soilfe | sw4 |")
print("|---|---|---|---|")
by = {(r['label'], r['receiver']): r for r in rows}
for (lab, rec), r in by.items():
    if "_block_" in lab:
        h = by.get((lab.replace("_block_", "_homog_"), rec))
        if h: print(f"| {lab.replace('_block','')} | {rec} | {r['ppv_soilfe']/h['ppv_soilfe']:.3f} | {r['ppv_sw4']/h['ppv_sw4']:.3f} |")
