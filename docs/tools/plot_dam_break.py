#!/usr/bin/env python3
"""Plots the simulated dam-break front against Martin & Moyce (1952): docs/sph_dam_break.png.

The simulated curve comes from the validation test, which writes it when asked:

    VIPER_SPH_FRONT_CSV=/tmp/front.csv build/release/bin/simulators_sph_tests \
        --gtest_filter=SphDamBreak.*
    python3 docs/tools/plot_dam_break.py /tmp/front.csv docs/sph_dam_break.png

Needs matplotlib (pip install matplotlib); not part of the build or the tests.
"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def read(path):
    rows = [line for line in open(path) if line.strip() and not line.startswith("#")]
    reader = csv.DictReader(rows)
    points = [(float(r["T"]), float(r["Z"])) for r in reader]
    return [p[0] for p in points], [p[1] for p in points]


def main():
    simulated_csv, out_png = sys.argv[1], sys.argv[2]
    T_sim, Z_sim = read(simulated_csv)
    T_exp, Z_exp = read(ROOT / "tests" / "data" / "martin_moyce_1952_n2_2.csv")
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=120)
    ax.plot(T_sim, Z_sim, "-", color="tab:blue",
            label="viper SPH (readable program, 4800 particles, s = a/20)")
    ax.fill_between(T_exp, [0.9 * z for z in Z_exp], [1.1 * z for z in Z_exp], color="0.85",
                    label="experiment ± 10 % (the test's bound)")
    ax.plot(T_exp, Z_exp, "o", color="black", label="Martin & Moyce (1952), n² = 2")
    ax.set_xlabel("T = t √(2g/a)")
    ax.set_ylabel("Z = front position / a")
    ax.set_xlim(0, 3.2)
    ax.set_ylim(1, 4.2)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Dam break: surge front, column a = 0.1 m, height 2a")
    fig.tight_layout()
    fig.savefig(out_png)


if __name__ == "__main__":
    main()
