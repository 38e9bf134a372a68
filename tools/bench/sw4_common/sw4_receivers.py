"""sw4 records at grid nodes only (EW::computeNearestGridPoint2 takes floor(x/h), floor(y/h)):
a receiver off the grid is recorded on a 4x4 patch of nodes, each `rec` a quarter cell past its
node, and interpolated back by Lagrange cubics. Shared by the sw4 comparisons' generators and
comparers (tools/bench/sw4_block, sw4_embankment)."""
import math


def stencil(f):
    """The grid indices recording coordinate f (in cells): itself on a node, else 4 around it."""
    if abs(f - round(f)) < 1e-6:
        return [int(round(f))]
    i0 = math.floor(f)
    return [i0 - 1, i0, i0 + 1, i0 + 2]


def receiver_lines(k, fi, fj, h, where):
    """sw4 `rec` lines for receiver k at grid coordinates (fi, fj), `where` their z part (e.g.
    "z=0" or "topodepth=0"), and the [file, i, j] of each recorded node."""
    lines, points = [], []
    for i in stencil(fi):
        for j in stencil(fj):
            name = f"r{k}_{i}_{j}"
            lines.append(f"rec x={(i+0.25)*h:.12g} y={(j+0.25)*h:.12g} {where} file={name} "
                         "usgsformat=1 sacformat=0 variables=velocity nsew=0")
            points.append([name, i, j])
    return lines, points


def lagrange_w(f, nodes):
    """Lagrange weights at f of the polynomial through `nodes`."""
    w = []
    for a in nodes:
        p = 1.0
        for b in nodes:
            if b != a:
                p *= (f - b) / (a - b)
        w.append(p)
    return w


def patch_weights(receiver):
    """[(file, weight)] of a receiver's recorded nodes (gen_sw4.py's meta "points", "fi", "fj"):
    its value is the weighted sum of theirs."""
    pts = receiver["points"]
    I = sorted({p[1] for p in pts})
    J = sorted({p[2] for p in pts})
    wi = lagrange_w(receiver["fi"], I) if len(I) > 1 else [1.0]
    wj = lagrange_w(receiver["fj"], J) if len(J) > 1 else [1.0]
    return [(name, wi[I.index(i)] * wj[J.index(j)]) for name, i, j in pts]
