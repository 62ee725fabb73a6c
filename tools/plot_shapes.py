#!/usr/bin/env python3
"""Plot of a `hardpack bench shapes` report: phi and <z> against the aspect ratio alpha.

usage: plot_shapes.py REPORT.json OUTPUT_DIR

Writes OUTPUT_DIR/shapes.png: two panels, phi(alpha) and <z>(alpha), one series per shape with the
standard errors over the seeds as bars; <z> of contacts within relative gaps 1e-4 (filled) and 1e-2
(open, dotted), and each series' isostatic 2 d_f (at alpha > 1) as a dashed line.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def values(points, key):
    means = [p[key]["mean"] for p in points]
    errors = [p[key]["standard_error"] or 0.0 for p in points]
    return means, errors


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        report = json.load(f)
    figure, (phi_axes, z_axes) = plt.subplots(1, 2, figsize=(10, 4))
    for series in report["series"]:
        points = series["points"]
        alphas = [p["alpha"] for p in points]
        label = f"{series['shape']}, N = {series['count']}"
        line = phi_axes.errorbar(alphas, *values(points, "phi"), marker="o", capsize=3, label=label)
        colour = line[0].get_color()
        z_axes.errorbar(alphas, *values(points, "z"), marker="o", capsize=3, label=label, color=colour)
        z_axes.errorbar(alphas, *values(points, "z_loose"), marker="o", mfc="none", ls=":", capsize=3, color=colour)
        z_axes.axhline(points[-1]["isostatic_z"], color=colour, ls="--", lw=1)
    phi_axes.set_xlabel("aspect ratio alpha = length / width")
    phi_axes.set_ylabel("packing fraction phi")
    z_axes.set_xlabel("aspect ratio alpha = length / width")
    z_axes.set_ylabel("<z> (filled: gaps < 1e-4, open: < 1e-2)")
    z_axes.set_title("dashed: 2 d_f", fontsize="small")
    phi_axes.legend(fontsize="small")
    figure.suptitle("MC growth packings of non-spherical particles")
    figure.tight_layout()
    figure.savefig(os.path.join(sys.argv[2], "shapes.png"), dpi=120)


if __name__ == "__main__":
    main()
