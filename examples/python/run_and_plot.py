"""Runs the reference study (the paper's Section 5) from Python and plots the depth tracking
with matplotlib, if it is installed (Debian: python3-matplotlib).

    python3 examples/python/run_and_plot.py [--out DIR] [--png depth.png]
"""

import argparse
from pathlib import Path

import towsim

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_head_waves.yaml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="also write the CLI's files (towsim run --out) here")
    ap.add_argument("--png", default="depth.png", help="the plot (default depth.png)")
    args = ap.parse_args()
    result = towsim.run(SCENE, out=args.out)
    df = result.to_pandas()
    for stage in result.summary["stages"]:
        z = stage["vehicle_z_m"]
        dev = stage.get("deviation_max_pct")
        print(f"{stage['name']:8} mean z {z['mean']:8.3f} m, amplitude {z['amplitude']:.3f} m"
              + (f", max deviation {dev:.2f} %" if dev is not None else ""))
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (Debian: python3-matplotlib): no plot")
        return
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    ax1.plot(df.t_s, df.vehicle_z_m, label="vehicle z")
    ax1.plot(df.t_s, df.target_z_m, "--", label="target")
    ax1.set_ylabel("z [m]")
    ax1.legend()
    ax2.plot(df.t_s, df.weight_pos_m)
    ax2.set_ylabel("weight position L [m]")
    ax2.set_xlabel("t [s]")
    fig.suptitle(result.summary["scene"])
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
