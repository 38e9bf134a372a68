#!/usr/bin/python3
"""Write an sw4 input (and its Cartesian topography file) for the embankment comparison.
usage: gen_sw4.py NAME H [REFINE_ZMAX] [MARGIN_M] [SG_WIDTH_M] [TOPO_ZMAX]
  H            grid spacing at the surface (the curvilinear grid's)
  REFINE_ZMAX  0: one spacing throughout; > 0: sw4 "refinement zmax=": H above that depth,
               2 H below it (the grid command's h)
Frame: soilfe (x along the road, y across, z up, original ground z = 0) -> sw4 (X = x + X0,
Y = y + Y0, Z = -z, positive down). X0, Y0 are whole metres, so for H = 1/2, 1/3, 1/4 the
embankment's kinks (y = +-3 crest edges, +-6 toes) lie on grid lines (for H = 1/4 also the
source and the receivers).
Topography: `topography input=cartesian file=NAME.topo zmax=TOPO_ZMAX order=3 smooth=0`; the
file (EW::extractTopographyFromCartesianFile: "Nx Ny", then Nx*Ny lines "x y elevation", x
fastest, elevation positive up) samples the trapezoid on the grid's own y nodes, so sw4's
bicubic interpolation returns it exactly at the nodes (piecewise linear between them), and
smooth=0 keeps the default 10 Laplacian smoothing passes off (they would round the kinks).
Source and receivers with topodepth=0 (on the surface). sw4 records at a grid node, chosen by
floor(q), floor(r) (EW::computeNearestGridPoint2), so each rec is written a quarter cell past
its node; off-node receivers get a 4x4 patch that compare.py interpolates (Lagrange cubic).
"""
import sys, json, math
from sw4_receivers import receiver_lines
name, h = sys.argv[1], float(eval(sys.argv[2]))
rz = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
D = float(sys.argv[4]) if len(sys.argv) > 4 else 15.0    # interior margin beyond source/receivers
L = float(sys.argv[5]) if len(sys.argv) > 5 else 10.0    # supergrid layer width
ZT = float(sys.argv[6]) if len(sys.argv) > 6 else 6.0    # depth of the curvilinear grid's bottom
HT, CREST, SLOPE = 2.0, 6.0, 1.5
a, b = CREST / 2, CREST / 2 + SLOPE * HT
def surface(y):
    r = abs(y)
    return HT if r <= a else (0.0 if r >= b else HT * (b - r) / (b - a))
hc = 2 * h if rz > 0 else h                               # the grid command's (coarsest) h
src = (0.25, 0.25)
recs = [(0.25, 2.25), (0.25, 4.5), (0.25, 8.0), (0.25, -10.0)]
xs = [r[0] for r in recs] + [src[0]]; ys = [r[1] for r in recs] + [src[1], -b, b]
xmin, xmax = min(xs) - D - L, max(xs) + D + L
ymin, ymax = min(ys) - D - L, max(ys) + D + L
X0 = float(math.ceil(-xmin)); Y0 = float(math.ceil(-ymin))
NX = math.ceil((xmax + X0) / hc); NY = math.ceil((ymax + Y0) / hc)
zbot = 20.0 + L; NZ = math.ceil(zbot / hc)
LX, LY = NX * hc, NY * hc
# topography file: x every 1 m (the surface is constant along x), y on the grid's nodes
pad = 4 * h
fx = [-pad + k * (LX + 2 * pad) / math.ceil((LX + 2 * pad) / 1.0) for k in range(math.ceil((LX + 2 * pad) / 1.0) + 1)]
ny = int(round((LY + 2 * pad) / h))
fy = [-pad + k * h for k in range(ny + 1)]
with open(f"{name}.topo", "w") as f:
    f.write(f"{len(fx)} {len(fy)}\n")
    for Y in fy:
        e = surface(Y - Y0)
        for X in fx:
            f.write(f"{X:.10g} {Y:.10g} {e:.10g}\n")
lines = [f"# sw4 comparison with soilfe: embankment (h {HT} m, crest {CREST} m, slopes 1:{SLOPE}) over a half-space",
         f"# soilfe frame -> sw4: X = x + {X0:.10g}, Y = y + {Y0:.10g}, Z = -z (down)",
         f"fileio path={name} verbose=1 printcycle=100",
         f"grid h={hc:.12g} x={LX:.12g} y={LY:.12g} z={NZ*hc:.12g}",
         f"topography input=cartesian file={name}.topo zmax={ZT:g} order=3 smooth=0"]
if rz > 0:
    lines.append(f"refinement zmax={rz:g}")
lines += ["time t=0.3",
          f"supergrid width={L:g}",
          "block vp=300 vs=150 rho=1800"]
# soilfe: downward force P (1 - 2a^2) exp(-a^2), a = pi f (t - 1.5/f), P = 1000 N.
# sw4 Ricker = (2a^2 - 1) exp(-a^2) about t0, z down: fz = -P gives the same downward force.
lines.append(f"source x={src[0]+X0:.12g} y={src[1]+Y0:.12g} topodepth=0 fx=0 fy=0 fz=-1000 t0=0.15 freq=10 type=Ricker")
meta = {"h": h, "X0": X0, "Y0": Y0, "refine_zmax": rz, "margin": D, "sg_width": L,
        "topo_zmax": ZT, "receivers": []}
for k, (x, y) in enumerate(recs):
    fi, fj = (x + X0) / h, (y + Y0) / h
    rec_lines, pts = receiver_lines(k, fi, fj, h, "topodepth=0")
    lines += rec_lines
    meta["receivers"].append({"x": x, "y": y, "z": surface(y), "fi": fi, "fj": fj, "points": pts})
open(f"{name}.in", "w").write("\n".join(lines) + "\n")
json.dump(meta, open(f"{name}.json", "w"), indent=1)
n_top = (NX * hc / h + 1) * (NY * hc / h + 1)
nz_fine = ((rz if rz > 0 else zbot) + HT) / h
nz_coarse = (zbot - rz) / hc if rz > 0 else 0
print(f"{name}.in: h {h} (grid {hc}), {LX:g} x {LY:g} x {NZ*hc:g} m, about "
      f"{(n_top * nz_fine + (NX + 1) * (NY + 1) * nz_coarse) / 1e6:.2f} M points")
