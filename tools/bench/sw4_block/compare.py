#!/usr/bin/python3
"""Compare soilfe and sw4 vertical surface velocities.
usage: compare.py SOILFE_OUTDIR SW4_NAME(dir with .json) [label]
Both traces low-passed by soilfe's own filter (runtime/io/spectra.cpp: DFT over 2N samples,
1 up to 0.8 fc, raised cosine to 0 at fc, fc = 20 Hz, zero phase): applied to sw4 here on its
own samples; soilfe's receivers.csv already carries it. sw4's v_z (down) is negated (soilfe: up).
Prints JSON lines: receiver, rms_diff (RMS(soilfe - sw4)/RMS(sw4)), peak_diff
(max|soilfe - sw4| / max|sw4|), shift_ms (lag of max cross-correlation, + = soilfe later),
ppv_soilfe, ppv_sw4."""
import sys, json, csv, os
from sw4_receivers import patch_weights
import numpy as np
FC = 20.0
def low_pass(x, dt, fc=FC):
    n = 2 * len(x)
    X = np.fft.rfft(x, n)
    f = np.fft.rfftfreq(n, dt)
    w = np.where(f <= 0.8 * fc, 1.0, 0.5 + 0.5 * np.cos(np.pi * (f - 0.8 * fc) / (0.2 * fc)))
    w[f >= fc] = 0
    return np.fft.irfft(X * w, n)[:len(x)]
def low_pass_at(x, dt, t_out, fc=FC):
    """soilfe's filter on x (samples i*dt), the band-limited result evaluated at times t_out
    (the same sum of DFT terms soilfe evaluates at its samples: no interpolation error)."""
    n = 2 * len(x)
    X = np.fft.rfft(x, n)
    f = np.fft.rfftfreq(n, dt)
    keep = f < fc
    f, X = f[keep], X[keep]
    w = np.where(f <= 0.8 * fc, 1.0, 0.5 + 0.5 * np.cos(np.pi * (f - 0.8 * fc) / (0.2 * fc)))
    wt = np.full(len(f), 2.0 / n); wt[0] = 1.0 / n
    if n % 2 == 0 and len(f) == n // 2 + 1: wt[-1] = 1.0 / n
    return (np.exp(2j * np.pi * np.outer(t_out, f)) @ (wt * w * X)).real
def read_sw4(path):
    d = np.loadtxt(path, comments="#")
    return d[:, 0], d[:, 3]
def sw4_traces(name):
    meta = json.load(open(name + ".json"))
    out = []
    for r in meta["receivers"]:
        acc = None
        for fname, w in patch_weights(r):
            t, vz = read_sw4(os.path.join(name, fname + ".txt"))
            c = w * vz
            acc = c if acc is None else acc + c
        out.append((r["x"], r["y"], t, -acc))  # z down -> up
    return out
def soilfe_traces(d):
    rows = list(csv.DictReader(open(os.path.join(d, "receivers.csv"))))
    recs = {}
    for row in rows:
        recs.setdefault(row["receiver"], []).append((float(row["t_s"]), float(row["vz_m_s"])))
    return [np.array(v).T for k, v in sorted(recs.items(), key=lambda kv: int(kv[0]))]
def main():
    sdir, name = sys.argv[1], sys.argv[2]
    label = sys.argv[3] if len(sys.argv) > 3 else ""
    S = soilfe_traces(sdir); W = sw4_traces(name)
    res = []
    for k, ((x, y, tw, vw), (ts, vs)) in enumerate(zip(W, S)):
        m = (ts >= 0) & (ts <= min(tw[-1], 0.3) + 1e-12)
        ts, vs = ts[m], vs[m]
        vwi = low_pass_at(vw, tw[1] - tw[0], ts)
        d = vs - vwi
        rms = np.sqrt(np.mean(d**2)) / np.sqrt(np.mean(vwi**2))
        peak = np.max(np.abs(d)) / np.max(np.abs(vwi))
        # cross-correlation on a uniform grid, sub-sample by a parabola
        dt = ts[1] - ts[0]
        cc = np.correlate(vs, vwi, "full"); i = int(np.argmax(cc)); lag = i - (len(vs) - 1)
        if 0 < i < len(cc) - 1:
            a, b, c = cc[i-1], cc[i], cc[i+1]; lag += 0.5 * (a - c) / (a - 2*b + c)
        r = dict(label=label, receiver=f"({x:g}, {y:g})", rms_diff=rms, peak_diff=peak,
                 shift_ms=1e3 * lag * dt, ppv_soilfe=float(np.max(np.abs(vs))),
                 ppv_sw4=float(np.max(np.abs(vwi))), corr=float(np.max(cc)/np.sqrt(np.sum(vs**2)*np.sum(vwi**2))))
        res.append(r); print(json.dumps(r))
        np.savetxt(os.path.join(name, f"cmp_{label}_r{k}.csv"), np.c_[ts, vs, vwi], delimiter=",",
                   header="t_s,vz_soilfe_m_s,vz_sw4_filtered_m_s", comments="")
    return res
if __name__ == "__main__":
    main()
