#!/usr/bin/python3
"""sw4 against itself: h = 1 against h = 1/3, both low-passed as in compare.py, on a 0.1 ms grid."""
import os, sys, json, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__))); import compare as c
t = np.arange(0, 0.3, 1e-4)
for case in ("homog", "block"):
    A, B = c.sw4_traces(f"h1_{case}"), c.sw4_traces(f"h13_{case}")
    for (x, y, ta, va), (_, _, tb, vb) in zip(A, B):
        a = c.low_pass_at(va, ta[1]-ta[0], t); b = c.low_pass_at(vb, tb[1]-tb[0], t)
        cc = np.correlate(a, b, "full"); i = int(np.argmax(cc)); lag = i - (len(a)-1)
        print(json.dumps(dict(case=case, receiver=f"({x:g}, {y:g})",
            rms_diff=float(np.sqrt(np.mean((a-b)**2))/np.sqrt(np.mean(b**2))),
            peak_diff=float(np.max(abs(a-b))/np.max(abs(b))), shift_ms=lag*0.1)))
