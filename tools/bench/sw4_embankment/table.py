#!/usr/bin/python3
"""Tabulate compare.py's JSON lines: per pair, RMS % and PPV ratio per receiver (v_z, v_y).
usage: table.py results.jsonl"""
import sys, json
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
labels = list(dict.fromkeys(r["label"] for r in rows))
recs = list(dict.fromkeys(r["receiver"] for r in rows))
for comp in ("vz", "vy"):
    print(f"\n{comp}: RMS diff % (PPV ratio test/ref) [shift ms]")
    print(f"{'pair':26s}" + "".join(f"{r:>24s}" for r in recs))
    for lab in labels:
        cells = []
        for rc in recs:
            m = [r for r in rows if r["label"] == lab and r["receiver"] == rc and r["comp"] == comp]
            cells.append(f"{100*m[0]['rms_diff']:6.2f} ({m[0]['ppv_ratio']:.3f}) [{m[0]['shift_ms']:+.2f}]" if m else "-")
        print(f"{lab:26s}" + "".join(f"{c:>24s}" for c in cells))
