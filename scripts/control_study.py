#!/usr/bin/env python3
"""The pieces of scripts/control-study.sh that are easier in Python (standard library only).

  control_study.py gains TUNE_DIR            the tuned gains of `towsim tune` (tuned.yaml): kp ki kd
  control_study.py cases SEA KP KI KD        the sweep's case list: every variant × 8 seeds
  control_study.py report OUT                OUT/study.md (tables) and OUT/plots/*.png (gnuplot)
"""
import csv
import math
import os
import re
import subprocess
import sys

SEEDS = range(1, 9)
PAPER = ("-0.045", "-0.000015", "-8.5")
# name: (gains, anti-windup, derivative filter [s]); the tuned gains are filled in by `cases`.
VARIANTS = [
    ("paper", PAPER, "none", "0"),
    ("clamp", PAPER, "clamp", "0"),
    ("clamp_filter", PAPER, "clamp", "0.5"),
    ("tuned", None, "clamp", "0.5"),
]
COLORS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a"]  # one per variant, both panels
TITLES = {
    "ideal": "paper's gains, ideal sensor and servo (the paper's case)",
    "paper": "paper's gains, eq. (10)",
    "clamp": "paper's gains, clamp anti-windup",
    "clamp_filter": "paper's gains, clamp, derivative filter 0.5 s",
    "tuned": "robustly tuned gains, clamp, filter 0.5 s",
}


def gains(tune_dir):
    """kp ki kd from the controller section of tuned.yaml."""
    text = open(os.path.join(tune_dir, "tuned.yaml")).read()
    section = re.search(r"^controller:\n((?:[ \t]+.*\n)+)", text, re.M)
    if not section:
        sys.exit(f"{tune_dir}/tuned.yaml: no controller section")
    values = dict(re.findall(r"^\s+(kp|ki|kd):\s*(\S+)", section.group(1), re.M))
    print(values["kp"], values["ki"], values["kd"])


def cases(sea, kp, ki, kd):
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["name", "controller.kp", "controller.ki", "controller.kd",
                  "controller.anti_windup", "controller.derivative_filter", "waves.seed",
                  "sensor.depth.seed"])
    for name, g, aw, filt in VARIANTS:
        g = g or (kp, ki, kd)
        for seed in SEEDS:
            # Regular waves: the seed draws only the sensor's noise; JONSWAP: the sea as well.
            out.writerow([name, *g, aw, filt, seed, seed])
    del sea


def read_cases(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def stats(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd, min(values), max(values)


def table(rows, stages, column, unit):
    """Markdown: one row per variant, per stage mean ± sd [min, max] of `column`."""
    md = "| variant | " + " | ".join(f"stage {s}" for s in stages) + " |\n"
    md += "|---" * (len(stages) + 1) + "|\n"
    for name, _, _, _ in VARIANTS:
        cells = []
        for s in stages:
            vals = [float(r[f"stage_{s}_{column}"]) for r in rows
                    if r["name"] == name and r["status"] == "ok"]
            if not vals:
                cells.append("–")
                continue
            mean, sd, lo, hi = stats(vals)
            cells.append(f"{mean:.2f} ± {sd:.2f} [{lo:.2f}, {hi:.2f}]{unit}")
        md += f"| {TITLES[name]} | " + " | ".join(cells) + " |\n"
    return md


def ideal_row(out, stages, column, unit):
    path = os.path.join(out, "ideal", "cases.csv")
    rows = read_cases(path) if os.path.exists(path) else []
    if not rows:
        return ""
    cells = [f"{float(rows[0][f'stage_{s}_{column}']):.2f}{unit}" for s in stages]
    return f"| {TITLES['ideal']} | " + " | ".join(cells) + " |\n"


def plot(out, sea, rows):
    """Depth against target for every variant (seed 1), and the weight's position."""
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    series = []
    for name, _, _, _ in VARIANTS:
        case = next(r["case"] for r in rows if r["name"] == name and r["waves.seed"] == "1")
        series.append((TITLES[name], os.path.join(out, sea, "cases", case, "timeseries.csv")))
    header = open(series[0][1]).readline().strip().split(",")
    col = {n: i + 1 for i, n in enumerate(header)}
    png = os.path.join(out, "plots", f"{sea}_depth.png")
    gp = [f'set terminal pngcairo size 1200,800 font ",10"', f'set output "{png}"',
          'set datafile separator ","', "set multiplot layout 2,1", "set key bottom left",
          "set grid",
          'set ylabel "vehicle z [m]"', "set xrange [80:400]"]
    plot_z = [f'"{series[0][1]}" skip 1 using 1:{col["target_z_m"]} with lines lw 2 '
              f'lc "black" dt 2 title "target"']
    plot_z += [f'"{p}" skip 1 using 1:{col["vehicle_z_m"]} with lines lw 1 lc "{c}" title "{t}"'
               for (t, p), c in zip(series, COLORS)]
    gp.append("plot " + ", ".join(plot_z))
    gp += ['set ylabel "weight position L [m]"', 'set xlabel "t [s]"', "set key off"]
    gp.append("plot " + ", ".join(
        f'"{p}" skip 1 using 1:{col["weight_pos_m"]} with lines lw 1 lc "{c}" title "{t}"'
        for (t, p), c in zip(series, COLORS)))
    gp.append("unset multiplot")
    subprocess.run(["gnuplot"], input="\n".join(gp) + "\n", text=True, check=True)
    return png


def report(out):
    md = "# Control study (written by scripts/control-study.sh)\n\n"
    for sea, title in (("regular", "Regular head waves (the paper's sea), 8 sensor-noise seeds"),
                       ("jonswap", "JONSWAP, H_s 0.5 m, T_p 4.8 s, 8 seeds (sea and sensor)")):
        rows = read_cases(os.path.join(out, sea, "cases.csv"))
        stages = sorted({int(m.group(1)) for k in rows[0]
                         for m in [re.match(r"stage_(\d+)_max_dev_pct", k)] if m})
        failed = [r["case"] for r in rows if r["status"] != "ok"]
        md += f"## {title}\n\n"
        if failed:
            md += f"Cases that did not complete: {', '.join(failed)}.\n\n"
        md += ("Largest |z − z_target| / |z_target| over each stage's summary window [%], "
               "mean ± standard deviation over the seeds [min, max]:\n\n")
        md += table(rows, stages, "max_dev_pct", "")
        if sea == "regular":
            md += ideal_row(out, stages, "max_dev_pct", "")
        md += "\nOvershoot after each target change [m]:\n\n"
        md += table(rows, stages, "overshoot_m", "")
        if sea == "regular":
            md += ideal_row(out, stages, "overshoot_m", "")
        md += "\nTime the weight rests on a stop per stage [s]:\n\n"
        md += table(rows, stages, "weight_at_stop_s", "")
        md += f"\n![{sea}](plots/{os.path.basename(plot(out, sea, rows))})\n\n"
    open(os.path.join(out, "study.md"), "w").write(md)


def main(argv):
    if len(argv) == 3 and argv[1] == "gains":
        gains(argv[2])
    elif len(argv) == 6 and argv[1] == "cases":
        cases(*argv[2:])
    elif len(argv) == 3 and argv[1] == "report":
        report(argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
