#!/usr/bin/python3
"""Compare surface velocities (v_z and v_y) of two runs: soilfe or sw4 against sw4 (the reference).
usage: compare.py TEST REF [label]
  TEST, REF: a soilfe --out directory (has receivers.csv) or an sw4 run name (NAME.json from
  gen_sw4.py, records in NAME/).
Plain python3 (no numpy). Both traces low-passed by soilfe's own filter (DFT over 2N samples,
1 up to 0.8 fc, raised cosine to 0 at fc, fc = 20 Hz, zero phase; the same as
tools/bench/sw4_block/compare.py): soilfe's receivers.csv already carries it; sw4's records are
filtered on their own samples and the band-limited sum evaluated at the TEST's (or soilfe's) times.
sw4's v_z (down) is negated (soilfe: up); v_y has the same sense in both frames.
Prints JSON lines per receiver and component: rms_diff = RMS(test - ref) / RMS(ref) over
0 <= t <= 0.3 s, peak_diff = max|test - ref| / max|ref|, ppv_ratio = max|test| / max|ref|,
shift_ms (lag of max cross-correlation, + = test later), corr."""
import sys, json, csv, os, math, cmath
from sw4_receivers import patch_weights
FC = 20.0
def weight(f):
    if f <= 0.8 * FC: return 1.0
    if f >= FC: return 0.0
    return 0.5 + 0.5 * math.cos(math.pi * (f - 0.8 * FC) / (0.2 * FC))
def low_pass_at(x, dt, t_out):
    """soilfe's filter on x (samples i*dt), the band-limited result evaluated at t_out."""
    n = 2 * len(x)
    terms = []
    k = 0
    while True:
        f = k / (n * dt)
        if f >= FC: break
        X = sum(x[m] * cmath.exp(-2j * math.pi * k * m / n) for m in range(len(x)))
        wt = 1.0 / n if k == 0 or 2 * k == n else 2.0 / n
        terms.append((f, wt * weight(f) * X))
        k += 1
    return [sum((c * cmath.exp(2j * math.pi * f * t)).real for f, c in terms) for t in t_out]
def read_sw4(path):
    t, vy, vz = [], [], []
    for line in open(path):
        if line.startswith("#") or not line.strip(): continue
        c = line.split()
        t.append(float(c[0])); vy.append(float(c[2])); vz.append(float(c[3]))
    return t, vy, vz
def sw4_traces(name):
    """[(x, y, t, {vz, vy})] raw (unfiltered), soilfe's sense (z up)."""
    meta = json.load(open(name + ".json"))
    out = []
    for r in meta["receivers"]:
        t = None; vy = vz = None
        for fname, w in patch_weights(r):
            tt, y1, z1 = read_sw4(os.path.join(name, fname + ".txt"))
            if t is None: t, vy, vz = tt, [0.0] * len(tt), [0.0] * len(tt)
            for m in range(len(tt)):
                vy[m] += w * y1[m]; vz[m] -= w * z1[m]
        out.append((r["x"], r["y"], t, {"vz": vz, "vy": vy}))
    return out
def soilfe_traces(d):
    recs = {}
    for row in csv.DictReader(open(os.path.join(d, "receivers.csv"))):
        recs.setdefault(int(row["receiver"]), []).append(
            (float(row["t_s"]), float(row["vy_m_s"]), float(row["vz_m_s"]), float(row["x_m"]), float(row["y_m"])))
    out = []
    for k in sorted(recs):
        v = recs[k]
        out.append((v[0][3], v[0][4], [a[0] for a in v], {"vy": [a[1] for a in v], "vz": [a[2] for a in v]}))
    return out
def load(path):
    if os.path.isfile(os.path.join(path, "receivers.csv")): return "soilfe", soilfe_traces(path)
    return "sw4", sw4_traces(path)
def main():
    tpath, rpath = sys.argv[1], sys.argv[2]
    label = sys.argv[3] if len(sys.argv) > 3 else ""
    tk, T = load(tpath); rk, R = load(rpath)
    res = []
    for k, ((x, y, tt, vt), (_, _, tr, vr)) in enumerate(zip(T, R)):
        # the common time base: soilfe's samples when one is soilfe, else the test's
        base = tt if tk == "soilfe" or rk != "soilfe" else tr
        tend = min(tt[-1], tr[-1], 0.3) + 1e-12
        ts = [t for t in base if 0 <= t <= tend]
        cols = {}
        for comp in ("vz", "vy"):
            a = [v for t, v in zip(tt, vt[comp]) if 0 <= t <= tend] if tk == "soilfe" else \
                low_pass_at(vt[comp], tt[1] - tt[0], ts)
            b = [v for t, v in zip(tr, vr[comp]) if 0 <= t <= tend] if rk == "soilfe" else \
                low_pass_at(vr[comp], tr[1] - tr[0], ts)
            n = min(len(a), len(b), len(ts)); a, b = a[:n], b[:n]
            d = [p - q for p, q in zip(a, b)]
            rms_r = math.sqrt(sum(q * q for q in b) / n)
            rms = math.sqrt(sum(p * p for p in d) / n) / rms_r
            peak = max(abs(p) for p in d) / max(abs(q) for q in b)
            ppv_t, ppv_r = max(abs(p) for p in a), max(abs(q) for q in b)
            # cross-correlation (lags within +-5 ms), sub-sample by a parabola
            dt = ts[1] - ts[0]; L = int(0.005 / dt) + 1
            cc = [sum(a[i] * b[i - l] for i in range(max(0, l), min(n, n + l))) for l in range(-L, L + 1)]
            i = max(range(len(cc)), key=lambda j: cc[j]); lag = i - L
            if 0 < i < len(cc) - 1:
                p, q, s = cc[i-1], cc[i], cc[i+1]
                if p - 2*q + s != 0: lag += 0.5 * (p - s) / (p - 2*q + s)
            corr = max(cc) / math.sqrt(sum(p * p for p in a) * sum(q * q for q in b))
            r = dict(label=label, test=tk, ref=rk, receiver=f"({x:g}, {y:g})", comp=comp,
                     rms_diff=rms, peak_diff=peak, ppv_ratio=ppv_t / ppv_r, ppv_test=ppv_t,
                     ppv_ref=ppv_r, shift_ms=1e3 * lag * dt, corr=corr)
            res.append(r); print(json.dumps(r)); cols[comp] = (a, b)
        if os.path.isdir(rpath) and rk == "sw4" and label:
            with open(os.path.join(rpath, f"cmp_{label}_r{k}.csv"), "w") as f:
                f.write("t_s,vz_test_m_s,vz_ref_m_s,vy_test_m_s,vy_ref_m_s\n")
                for m in range(len(cols["vz"][0])):
                    f.write(f"{ts[m]:.6g},{cols['vz'][0][m]:.6e},{cols['vz'][1][m]:.6e},"
                            f"{cols['vy'][0][m]:.6e},{cols['vy'][1][m]:.6e}\n")
    return res
if __name__ == "__main__":
    main()
