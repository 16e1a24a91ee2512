#!/usr/bin/python3
"""Comparison figures of the reference landing study (scripts/reference_study.sh).

  /usr/bin/python3 scripts/plot_study.py out/study docs/figures

Writes reference-soils.png (drag and sinkage ratio of soils A, B, C), reference-radius.png,
reference-inertia.png, reference-towed.png and reference-mesh.png (the refinement study) from the runs' history.csv.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def history(study, case):
    return np.genfromtxt(study / case / "history.csv", delimiter=",", names=True)


def compare(study, cases, labels, title, out):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    for case, label in zip(cases, labels):
        h = history(study, case)
        ax1.plot(h["time"], h["drag_ratio"], lw=0.8, label=label)
        ax2.plot(h["time"], h["sinkage_ratio"], lw=1.2, label=label)
    ax1.set(xlabel="time (s)", ylabel="drag ratio D/W (-)", title="drag ratio")
    ax2.set(xlabel="time (s)", ylabel="sinkage ratio z/r (-)", title="sinkage ratio")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def main():
    study, dest = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    dest.mkdir(parents=True, exist_ok=True)
    compare(study, ["soil-a", "soil-b", "soil-c"], ["soil A (CI 80 psi)", "soil B (CI 120 psi)", "soil C (CI 160 psi)"],
            "Reference landing on soils A, B, C (45 x 10 grid)", dest / "reference-soils.png")
    compare(study, ["soil-a-radius-20-in", "soil-a", "soil-a-radius-26-in", "soil-a-radius-30-in"],
            ["r = 20 in", "r = 23 in", "r = 26 in", "r = 30 in"], "Wheel radius, soil A", dest / "reference-radius.png")
    compare(study, ["soil-a", "soil-a-inertia-1.548", "soil-a-inertia-20", "soil-a-no-centripetal"],
            ["I = m r^2/2 = 0.774 kg m^2", "I = m r^2 = 1.548 kg m^2", "I = 20 kg m^2", "I = m r^2/2, centripetal off"],
            "Moment of inertia and centripetal term, soil A", dest / "reference-inertia.png")
    compare(study, ["soil-a", "soil-a-inertia-20", "soil-a-towed-inertia-0.774", "soil-a-towed-inertia-20"],
            ["free, I = 0.774 kg m^2", "free, I = 20 kg m^2", "towed, I = 0.774 kg m^2", "towed, I = 20 kg m^2"],
            "Free wheel (P_x = 0) and wheel held at the aircraft's speed (towed), soil A", dest / "reference-towed.png")
    compare(study, ["soil-a", "soil-a-mesh-1", "soil-a-mesh-2", "soil-a-mesh-3"],
            ["44 x 9 elements", "88 x 18", "176 x 36", "352 x 72"], "Mesh refinement, soil A", dest / "reference-mesh.png")


if __name__ == "__main__":
    main()
