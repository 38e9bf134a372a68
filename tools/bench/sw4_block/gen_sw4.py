#!/usr/bin/python3
"""Write an sw4 input for the block/half-space comparison.
usage: gen_sw4.py NAME H BLOCK(0/1) [MARGIN_M] [SG_THICKNESS_M]
Frame: soilfe (x, y, z up) -> sw4 (X = x + X0, Y = y + Y0, Z = depth, positive down).
The grid is offset so that the block's faces x=-3,0, y=-3,-2 fall midway between grid nodes
(depth 1.5 too, for h = 1/(2k+1) with 1.5/h half-integer), so the node-wise material of sw4
fills exactly the block's volume (each node owning its h^3 cell).
Receivers off the grid are recorded on a 4x4 patch of nodes and interpolated (Lagrange cubic)
by compare.py: sw4 records at a grid node only, and picks it by floor(x/h), floor(y/h)
(EW::computeNearestGridPoint2), so each rec is written a quarter cell past its node.
"""
import sys, json, math
from sw4_receivers import receiver_lines
name, h, block = sys.argv[1], eval(sys.argv[2]), int(sys.argv[3])
D = float(sys.argv[4]) if len(sys.argv) > 4 else 15.0    # interior margin beyond sources/receivers/block
L = float(sys.argv[5]) if len(sys.argv) > 5 else 10.0    # supergrid layer thickness
gp = int(round(L / h))
src = (-0.5, 4.5)
recs = [(-1.5, -5.5), (-1.5, -1.0), (4.0, 0.0)]
xs = [-3, 0, 4, -1.5, -0.5]; ys = [-3, -2, -5.5, -1, 0, 4.5]
xmin, xmax, ymin, ymax = min(xs) - D - gp*h, max(xs) + D + gp*h, min(ys) - D - gp*h, max(ys) + D + gp*h
# X0 = 3 + (n + 1/2) h  with X0 >= -xmin
n = math.ceil((-xmin - 3) / h - 0.5); X0 = 3 + (n + 0.5) * h
m = math.ceil((-ymin - 3) / h - 0.5); Y0 = 3 + (m + 0.5) * h
NX = math.ceil((xmax + X0) / h); NY = math.ceil((ymax + Y0) / h)
zmax = 20.0 + gp * h; NZ = math.ceil(zmax / h)
lines = [f"# sw4 comparison with soilfe: {'block' if block else 'homogeneous half-space'}, h = {h}",
         f"# soilfe frame -> sw4: X = x + {X0:.10g}, Y = y + {Y0:.10g}, Z = depth (down)",
         f"fileio path={name} verbose=1 printcycle=100",
         f"grid h={h:.12g} x={NX*h:.12g} y={NY*h:.12g} z={NZ*h:.12g}",
         "time t=0.3",
         f"supergrid gp={gp}",
         "block vp=300 vs=150 rho=1800"]
if block:
    lines.append(f"block vp=520 vs=300 rho=2200 x1={-3+X0:.12g} x2={0+X0:.12g} y1={-3+Y0:.12g} y2={-2+Y0:.12g} z1=-1 z2=1.5")
# soilfe: downward force P (1 - 2a^2) exp(-a^2), a = pi f (t - 1.5/f), P = 1000 N.
# sw4 Ricker = (2a^2 - 1) exp(-a^2) about t0, z down: fz = -P gives the same downward force.
lines.append(f"source x={src[0]+X0:.12g} y={src[1]+Y0:.12g} z=0 fx=0 fy=0 fz=-1000 t0=0.15 freq=10 type=Ricker")
meta = {"h": h, "X0": X0, "Y0": Y0, "block": block, "gp": gp, "receivers": []}
for k, (x, y) in enumerate(recs):
    fi, fj = (x + X0) / h, (y + Y0) / h
    rec_lines, pts = receiver_lines(k, fi, fj, h, "z=0")
    lines += rec_lines
    meta["receivers"].append({"x": x, "y": y, "fi": fi, "fj": fj, "points": pts})
open(f"{name}.in", "w").write("\n".join(lines) + "\n")
json.dump(meta, open(f"{name}.json", "w"), indent=1)
print(f"{name}.in: grid {NX+1} x {NY+1} x {NZ+1} = {(NX+1)*(NY+1)*(NZ+1)/1e6:.2f} M points, gp {gp}")
