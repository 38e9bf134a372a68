"""The amplitude reduction factor of tools/bench/trench_screening's runs per frequency, binned by
the trench's depth in Rayleigh wavelengths, as a Markdown table and a PNG (gnuplot).
Usage: trench_screening.py WORK_DIR PNG"""
import cmath
import csv
import math
import subprocess
import sys

RAYLEIGH_SPEED = 186.5  # c_s 200, nu 1/3 [m/s]
DEPTHS = [2, 4, 6]
IN_FRONT = {2.0, 3.0}  # y of the receivers between the road and the trench [m]


def vertical_velocities(directory):
    """receiver index -> (y, [v_z]); and the sample interval."""
    traces, times = {}, []
    with open(f"{directory}/receivers.csv") as f:
        for row in csv.DictReader(f):
            k = int(row["receiver"])
            if k == 0:
                times.append(float(row["t_s"]))
            traces.setdefault(k, (float(row["y_m"]), []))[1].append(float(row["vz_m_s"]))
    return traces, times[1] - times[0]


def power(trace, dt, f):
    s = sum(v * cmath.exp(-2j * math.pi * f * i * dt) for i, v in enumerate(trace))
    return abs(s * dt) ** 2


# One-third octave bands (centre, lower, upper edge) within the pulse's band, the last cut at
# f_max: per band a spectral ratio is steadier than per frequency (front and back interfere).
BANDS = [(fc, fc / 2 ** (1 / 6), min(fc * 2 ** (1 / 6), 50.0)) for fc in (12.5, 16, 20, 25, 31.5, 40, 50)]


def band_ratios(work, depth):
    """Per band: ARF behind, ratio in front (energy over the band and the receivers)."""
    # (Each run samples at its own step's multiple.)
    without, dt = vertical_velocities(f"{work}/depth0")
    with_trench, dt_with = vertical_velocities(f"{work}/depth{depth}")
    out = []
    for fc, lo, hi in BANDS:
        frequencies = [lo + (hi - lo) * (i + 0.5) / 20 for i in range(20)]
        sums = {True: [0.0, 0.0], False: [0.0, 0.0]}
        for k, (y, trace) in without.items():
            front = y in IN_FRONT
            for f in frequencies:
                sums[front][0] += power(with_trench[k][1], dt_with, f)
                sums[front][1] += power(trace, dt, f)
        out.append((fc, math.sqrt(sums[False][0] / sums[False][1]),
                    math.sqrt(sums[True][0] / sums[True][1])))
    return out


def main(work, png):
    curves = {d: band_ratios(work, d) for d in DEPTHS}
    with open(f"{work}/arf.dat", "w") as f:
        for d in DEPTHS:
            f.write(f"# depth {d} m\n")
            for fc, behind, front in curves[d]:
                f.write(f"{d * fc / RAYLEIGH_SPEED:.4f} {behind:.4f} {front:.4f}\n")
            f.write("\n\n")
    print("## An open trench's screening against the published trend (tools/bench/trench_screening)")
    print()
    print("Per one-third octave band: the trench's depth H in Rayleigh wavelengths at the band's")
    print("centre (H f / c_R), the amplitude reduction factor behind it (y 7-15 m) and the ratio in")
    print("front of it (y 2-3 m), with over without, energy over the band and the receivers:")
    print()
    print("| band [Hz] | " + " | ".join(f"H = {d} m: H/lambda_R, ARF behind, in front" for d in DEPTHS) + " |")
    print("|---|" + "---|" * len(DEPTHS))
    for b, (fc, _, _) in enumerate(BANDS):
        cells = [f"{d * fc / RAYLEIGH_SPEED:.2f}, {curves[d][b][1]:.2f}, {curves[d][b][2]:.2f}"
                 for d in DEPTHS]
        print(f"| {fc:g} | " + " | ".join(cells) + " |")
    script = f"""set terminal pngcairo size 900,560
set output '{png}'
set xlabel 'trench depth / Rayleigh wavelength (at the one-third octave band centre)'
set ylabel 'amplitude reduction factor behind (with / without)'
set grid
set yrange [0:1.2]
set key top right
plot '{work}/arf.dat' index 0 using 1:2 with linespoints lw 2 pt 7 title 'H = 2 m', \\
     '' index 1 using 1:2 with linespoints lw 2 pt 7 title 'H = 4 m', \\
     '' index 2 using 1:2 with linespoints lw 2 pt 7 title 'H = 6 m', \\
     0.25 with lines dt 2 lc 'black' title 'ARF 0.25 (Woods 1968: H 0.6 lambda_R near, 1.33 far)'
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
