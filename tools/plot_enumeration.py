#!/usr/bin/env python3
"""Plots of a `hardpack enumerate` (or `merge`) result; run by `enumerate --plots` and `merge --plots`.

usage: plot_enumeration.py RESULT.json OUTPUT_DIR

Writes into OUTPUT_DIR:
  frequency_rank.png  the frequency of each distinct packing against its rank (most frequent first),
                      log frequency (and log rank beyond 10 classes), one-trial floor dashed;
                      coloured as in q2_phi.png, unjammed classes (all rattlers) as grey crosses
  q2_phi.png          q2 against phi for each jammed distinct packing, coloured by N_c^iso - N_c
                      (0 isostatic, > 0 hypostatic, < 0 hyperstatic), marker area growing with frequency
  plotted.csv         the points drawn: rank, class, count, frequency, packing_fraction, q2,
                      missing_contacts, stability, in_q2_phi (0 for the unjammed classes)
"""
import csv
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.ticker import LogFormatterSciNotation
except ImportError as error:
    sys.exit(f"plot_enumeration.py: {error}: install python3-matplotlib and python3-numpy")

ISOSTATIC = "#1f77b4"
UNJAMMED = "#888888"


def ranked_classes(document):
    """The classes, most frequent first (ties: lower class index first), each with its rank from 1."""
    classes = sorted(document["classes"], key=lambda c: (-c["count"], c["index"]))
    return [dict(c, rank=rank) for rank, c in enumerate(classes, start=1)]


def deviation_colours(levels):
    """One colour per level of N_c^iso - N_c: blue for 0, reds for missing contacts, greens for extra."""
    most_missing = max([v for v in levels if v > 0], default=1)
    most_extra = max([-v for v in levels if v < 0], default=1)
    colours = []
    for v in levels:
        if v == 0:
            colours.append(ISOSTATIC)
        elif v > 0:
            colours.append(plt.get_cmap("Reds")(0.45 + 0.5 * v / most_missing))
        else:
            colours.append(plt.get_cmap("Greens")(0.45 + 0.5 * -v / most_extra))
    return colours


def colour_scale(classes):
    """The discrete colour map of N_c^iso - N_c over the jammed classes (0 always among its levels)."""
    levels = sorted({c["missing_contacts"] for c in classes if c["stability"] != "unjammed"} | {0})
    cmap = ListedColormap(deviation_colours(levels))
    norm = BoundaryNorm(np.arange(len(levels) + 1) - 0.5, cmap.N)
    position = {v: k for k, v in enumerate(levels)}
    return levels, cmap, norm, position


def add_colour_bar(figure, axes, levels, cmap, norm):
    """A colour bar of N_c^iso - N_c; with a single level, a line in the title instead (a bar of one
    colour says nothing)."""
    if len(levels) == 1:
        names = {0: "isostatic"}
        note = "every jammed class " + names.get(levels[0], f"has $N_c^{{iso}} - N_c$ = {levels[0]:+d}")
        axes.set_title(axes.get_title() + "\n" + note, fontsize=10)
        return
    mappable = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    bar = figure.colorbar(mappable, ax=axes, ticks=range(len(levels)), pad=0.02, aspect=30)
    names = {0: "0 isostatic"}
    bar.ax.set_yticklabels([names.get(v, f"{v:+d} " + ("hypostatic" if v > 0 else "hyperstatic")) for v in levels])
    bar.set_label("$N_c^{iso} - N_c$ (backbone)")


def subtitle(document):
    scene = document["scene"]
    count = scene["particles"]["count"]
    protocol = scene["protocol"]["type"].upper()
    return (f"N = {count}, {scene['dimension']}D, {protocol}: {document['distinct_packings']} distinct packings "
            f"in {document['trials_run']} trials")


def marker_areas(frequencies, largest):
    return 20 + 380 * np.asarray(frequencies) / largest


def split_by_jamming(classes):
    jammed = [c for c in classes if c["stability"] != "unjammed"]
    unjammed = [c for c in classes if c["stability"] == "unjammed"]
    return jammed, unjammed


def plot_frequency_rank(document, classes, path):
    levels, cmap, norm, position = colour_scale(classes)
    figure, axes = plt.subplots(figsize=(7.0, 4.8))
    rank = np.array([c["rank"] for c in classes])
    frequency = np.array([c["frequency"] for c in classes])
    axes.plot(rank, frequency, "-", color="#bbbbbb", lw=0.8, zorder=1)
    jammed, unjammed = split_by_jamming(classes)
    if jammed:
        axes.scatter([c["rank"] for c in jammed], [c["frequency"] for c in jammed],
                     c=[position[c["missing_contacts"]] for c in jammed], cmap=cmap, norm=norm, s=28,
                     edgecolors="black", linewidths=0.4, zorder=2)
    if unjammed:
        axes.scatter([c["rank"] for c in unjammed], [c["frequency"] for c in unjammed], marker="x", color=UNJAMMED,
                     s=28, zorder=2, label="unjammed (all rattlers)")
        # Outside the axes, so that it never covers a point.
        axes.legend(loc="upper left", bbox_to_anchor=(0.0, -0.14), fontsize=8, frameon=False)
    one_trial = 1 / document["trials_run"]
    axes.axhline(one_trial, color="grey", ls="--", lw=0.8)
    axes.annotate("one trial", (1, one_trial), xytext=(2, 3), textcoords="offset points", fontsize=8, color="grey")
    axes.set_yscale("log")
    # Label some minor ticks too when the frequencies span two decades or less (small enumerations).
    axes.yaxis.set_minor_formatter(LogFormatterSciNotation(labelOnlyBase=False, minor_thresholds=(2, 0.5)))
    if len(classes) > 10:
        axes.set_xscale("log")
    else:
        axes.set_xticks(rank)
    axes.set_ylim(0.5 * one_trial, 1.5 * frequency.max())
    axes.set_xlabel("rank (most frequent packing first)")
    axes.set_ylabel("frequency")
    axes.set_title(subtitle(document), fontsize=10)
    add_colour_bar(figure, axes, levels, cmap, norm)
    figure.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(figure)


def plot_q2_phi(document, classes, path):
    """The jammed classes only: an unjammed one has no backbone, hence no q2."""
    levels, cmap, norm, position = colour_scale(classes)
    largest = max(c["frequency"] for c in classes)
    jammed, unjammed = split_by_jamming(classes)
    figure, axes = plt.subplots(figsize=(7.0, 4.8))
    # Frequent packings drawn first, so that rare ones stay visible on top of them.
    jammed = sorted(jammed, key=lambda c: -c["frequency"])
    if jammed:
        axes.scatter([c["packing_fraction"] for c in jammed], [c["q2"] for c in jammed],
                     s=marker_areas([c["frequency"] for c in jammed], largest),
                     c=[position[c["missing_contacts"]] for c in jammed], cmap=cmap, norm=norm, edgecolors="black",
                     linewidths=0.4, alpha=0.85)
    shown = sorted({largest, largest / 10, 1 / document["trials_run"]}, reverse=True)
    handles = [plt.scatter([], [], s=marker_areas([f], largest)[0], color="white", edgecolors="black", linewidths=0.6,
                           label=f"{f:.3g}") for f in shown]
    if unjammed:
        trials = sum(c["count"] for c in unjammed)
        handles.append(Line2D([], [], ls="", label=f"not shown: {len(unjammed)} unjammed\nclasses, {trials} trials"))
    # Below the axes, so that the large markers of the key never cover a packing.
    axes.legend(handles=handles, title="frequency", loc="upper center", bbox_to_anchor=(0.5, -0.14),
                ncol=len(handles), fontsize=8, title_fontsize=8, borderpad=0.8, frameon=False)
    axes.set_xlabel(r"packing fraction $\phi$")
    axes.set_ylabel(r"$q_2$ of the backbone distance matrix")
    axes.set_title(subtitle(document), fontsize=10)
    axes.margins(0.08)
    add_colour_bar(figure, axes, levels, cmap, norm)
    figure.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(figure)


def write_plotted(classes, path):
    """Every class is in frequency_rank.png; in_q2_phi says whether it is in q2_phi.png."""
    fields = ["rank", "index", "count", "frequency", "packing_fraction", "q2", "missing_contacts", "stability"]
    with open(path, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["rank", "class"] + fields[2:] + ["in_q2_phi"])
        for c in classes:
            writer.writerow([repr(c[f]) if isinstance(c[f], float) else c[f] for f in fields] +
                            [int(c["stability"] != "unjammed")])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as source:
        document = json.load(source)
    if document.get("format") != "hardpack-enumeration":
        sys.exit(f"plot_enumeration.py: {sys.argv[1]} is not a hardpack enumeration result")
    directory = sys.argv[2]
    os.makedirs(directory, exist_ok=True)
    classes = ranked_classes(document)
    plot_frequency_rank(document, classes, os.path.join(directory, "frequency_rank.png"))
    plot_q2_phi(document, classes, os.path.join(directory, "q2_phi.png"))
    write_plotted(classes, os.path.join(directory, "plotted.csv"))


if __name__ == "__main__":
    main()
