#!/usr/bin/python3
"""The block's own effect: scattered field s = v_z(block) - v_z(homogeneous) in each code,
both low-passed as in compare.py; RMS(s_soilfe - s_sw4)/RMS(s_sw4), peak of s in each code,
and RMS(s)/RMS(v_z homogeneous) (how large the block's effect is).
usage: scatter.py SOILFE_BLOCK_DIR SOILFE_HOMOG_DIR SW4_BLOCK SW4_HOMOG label"""
import sys, json, numpy as np
sys.path.insert(0, __file__.rsplit("/", 1)[0]); import compare as c
def cubic(t0, v0, t):
    dt = t0[1] - t0[0]; f = (t - t0[0]) / dt
    i = np.clip(np.floor(f).astype(int), 1, len(t0) - 3); u = f - i
    w = [-u*(u-1)*(u-2)/6, (u+1)*(u-1)*(u-2)/2, -(u+1)*u*(u-2)/2, (u+1)*u*(u-1)/6]
    return sum(w[k] * v0[i - 1 + k] for k in range(4))
sb, sh, wb, wh, label = sys.argv[1:6]
SB, SH, WB, WH = c.soilfe_traces(sb), c.soilfe_traces(sh), c.sw4_traces(wb), c.sw4_traces(wh)
for k in range(len(SB)):
    tb, vb = SB[k]; th, vh = SH[k]
    # soilfe's two runs step differently (the stiff block sets the step): its homogeneous
    # trace (already band-limited) is put on the block run's times by cubic Lagrange interpolation
    t = tb; vh = cubic(th, vh, t); n = len(t); s_fe = vb - vh
    x, y, tw, vwb = WB[k]; _, _, tw2, vwh = WH[k]
    b_w = c.low_pass_at(vwb, tw[1] - tw[0], t); h_w = c.low_pass_at(vwh, tw2[1] - tw2[0], t); s_w = b_w - h_w
    r = dict(label=label, receiver=f"({x:g}, {y:g})",
             scat_rms_diff=float(np.sqrt(np.mean((s_fe - s_w)**2)) / np.sqrt(np.mean(s_w**2))),
             scat_corr=float(np.sum(s_fe * s_w) / np.sqrt(np.sum(s_fe**2) * np.sum(s_w**2))),
             scat_peak_soilfe=float(np.max(np.abs(s_fe))), scat_peak_sw4=float(np.max(np.abs(s_w))),
             scat_over_homog_sw4=float(np.sqrt(np.mean(s_w**2)) / np.sqrt(np.mean(h_w**2))),
             scat_over_homog_soilfe=float(np.sqrt(np.mean(s_fe**2)) / np.sqrt(np.mean(vh[:n]**2))),
             ppv_ratio_soilfe=float(np.max(np.abs(vb[:n])) / np.max(np.abs(vh[:n]))),
             ppv_ratio_sw4=float(np.max(np.abs(b_w)) / np.max(np.abs(h_w))))
    print(json.dumps(r))
