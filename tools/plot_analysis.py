#!/usr/bin/env python3
"""Plots of a `hardpack analyze` document, one PNG per analysis.

usage: plot_analysis.py ANALYSIS.json|- OUTPUT_DIR

Reads the JSON written by `hardpack analyze` (from stdin with "-") and writes, for the sections it
holds: contacts_P_z.png, radial_g.png, radial_Z.png (with the power-law fit), radial_g_z.png (g_z(Delta)
and Z_g), order_P_q6.png (P(psi6) in 2D), voronoi_local_phi.png, voronoi_omega.png (P(omega) and the mean over
particles), voronoi_cell_volume.png (with the k-Gamma fit), voronoi_free_volume.png
(P_>(omega^s), log scale) and triclinic_x.png (x_i against i with the line i/6).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def values(array):
    """A JSON array with nulls (NaN in the analysis) as a float array."""
    return np.array([np.nan if v is None else v for v in array], dtype=float)


def plot_p_z(p_z, axes):
    z = values(p_z["z"])
    axes.bar(z - 0.2, values(p_z["all"]), width=0.4, label="all particles")
    axes.bar(z + 0.2, values(p_z["backbone"]), width=0.4, label="backbone (rattlers removed)")
    axes.set_xlabel("contacts z")
    axes.set_ylabel("P(z)")
    axes.legend()


def plot_contacts(section, axes):
    plot_p_z(section["P_z"], axes)
    axes.set_title(f"C* = {section['C_star']:.4f}, rattlers {section['rattler_fraction']:.2%}")


def plot_shapes(section, axes):
    plot_p_z(section["P_z"], axes)
    z, s = section["backbone_coordination"], section["nematic"]["S"]
    axes.axvline(section["isostatic_coordination"], color="grey", ls=":", label="2 d_f")
    axes.set_title(f"{section['shape']['type']} {section['shape']['aspect']:g}: backbone z = "
                   f"{'-' if z is None else format(z, '.4f')}, rattlers {section['rattler_fraction']:.2%}, "
                   f"S = {'-' if s is None else format(s, '.3f')}", fontsize="small")
    axes.legend()


def plot_g(section, axes):
    axes.plot(values(section["r"]), values(section["g"]), lw=1)
    axes.set_xlabel("r / (r_i + r_j)")
    axes.set_ylabel("g(r)")
    axes.set_yscale("log")


def plot_z(section, axes):
    r, z = values(section["Z_r"]), values(section["Z"])
    fit = section["fit"]
    upper = fit["range"][1]
    shown = r <= max(2.0, upper)
    axes.plot(r[shown], z[shown], ".", ms=3, label="Z(r)")
    if fit["Z_m"] is not None:
        x = np.linspace(1, upper, 200)
        axes.plot(x, fit["Z_m"] + fit["gamma"] * (x - 1) ** fit["alpha"], "r-",
                  label=f"Z_m + γ(r/d−1)^α: Z_m={fit['Z_m']:.3f}, γ={fit['gamma']:.3f}, α={fit['alpha']:.3f}")
    axes.set_xlabel("r / d")
    axes.set_ylabel("Z(r)")
    axes.legend(fontsize="small")


def plot_g_z(section, axes):
    g_z = section["g_z"]
    axes.plot(values(g_z["Delta"]), values(g_z["g_z"]), "-", lw=1)
    axes.axhline(section["Z_g"], color="grey", ls=":",
                 label=f"Z_g = max g_z = {section['Z_g']:.3f} at Δ = {section['Delta_g']:.4f}")
    if "Z_g_isotropic" in section:
        axes.axhline(1.1 * section["Z_g_isotropic"], color="r", ls="--", label="1.1 · 2√3 φ/(1 − φ)")
    axes.set_xlabel("Δ = (r − R)/2R")
    axes.set_ylabel("g_z (Hanifpour et al. Eq. 7)")
    axes.legend(fontsize="small")


def plot_order(section, axes):
    key = "q6_histogram" if any("q6_histogram" in v for v in section.values() if isinstance(v, dict)) else "psi6_histogram"
    for name, result in section.items():
        if isinstance(result, dict) and key in result:
            histogram = result[key]
            edges = values(histogram["edges"])
            axes.stairs(np.nan_to_num(values(histogram["density"])), edges, label=result.get("neighbours", name))
    symbol = "q6" if key == "q6_histogram" else "ψ6"
    if key == "q6_histogram":
        axes.axvline(0.574524, color="grey", ls=":", label="fcc")
        axes.axvline(0.484762, color="grey", ls="--", label="hcp")
    axes.set_xlabel(f"local {symbol}")
    axes.set_ylabel(f"P({symbol})")
    axes.legend(fontsize="small")


def plot_local_phi(section, axes):
    histogram = section["local_packing_fraction_histogram"]
    axes.stairs(np.nan_to_num(values(histogram["density"])), values(histogram["edges"]), fill=True)
    axes.set_xlabel("local packing fraction V_g / W")
    axes.set_ylabel("probability density")


def plot_omega(section, axes):
    histogram = section["omega_histogram"]
    axes.stairs(np.nan_to_num(values(histogram["density"])), values(histogram["edges"]), fill=True)
    axes.axvline(section["omega_mean"], color="r", lw=0.8, label=f"mean over particles ω = {section['omega_mean']:.5f}")
    axes.set_xlabel("reduced free volume ω = (W − V_g) / V_g")
    axes.set_ylabel("P(ω)")
    axes.legend(fontsize="small")


def plot_cell_volume(section, axes):
    histogram = section["cell_volume_histogram"]
    axes.stairs(np.nan_to_num(values(histogram["density"])), values(histogram["edges"]), fill=True, alpha=0.6,
                label="cells")
    fit = section.get("k_gamma_fit")
    if fit and "curve" in fit:
        axes.plot(values(fit["curve"]["volume"]), values(fit["curve"]["density"]), "r-",
                  label=f"k-Gamma: k = {fit['k']:.2f} ± {fit['k_error']:.2f}, W_min = {fit['minimum_volume']:.4g}")
        axes.axvline(fit["minimum_volume"], color="grey", ls=":")
    elif fit:
        axes.set_title(fit.get("note", ""), fontsize="small")
    axes.set_xlabel("cell volume W")
    axes.set_ylabel("probability density")
    axes.legend(fontsize="small")


def plot_free_volume(section, axes):
    free_volume = section["orientational_free_volume"]
    curve = free_volume["P_greater"]
    omega, survival = values(curve["omega_s"]), values(curve["P"])
    shown = survival > 0  # log scale
    axes.plot(omega[shown], survival[shown], "-")
    axes.set_yscale("log")
    axes.axvline(free_volume["mean"], color="r", ls="-", lw=0.8, label=f"mean ω^s = {free_volume['mean']:.5f}")
    axes.axvline(free_volume["omega_mean"], color="grey", ls=":",
                 label=f"mean over particles ω = {free_volume['omega_mean']:.5f}")
    axes.set_xlabel("orientational free volume ω^s = (l/r)^d − 1")
    axes.set_ylabel("P_>(ω^s)")
    axes.set_title(f"{free_volume['directions']} directions per particle, seed {free_volume['seed']}", fontsize="small")
    axes.legend(fontsize="small")


def plot_triclinic(section, axes):
    i = values(section["degrees_of_freedom"])
    axes.errorbar(i, values(section["x"]), yerr=np.nan_to_num(values(section["x_error"])), fmt="o", capsize=3,
                  label=f"{'contact' if section['corners'] == 'contacts' else 'all'} corners ({section['cells']} cells)")
    axes.plot(i, values(section["line"]), "k--", label="x_i = i/6")
    axes.set_xticks(i)
    axes.set_xlabel("degrees of freedom i (relaxed angles)")
    axes.set_ylabel("x_i")
    axes.legend(fontsize="small")


# (section, the part of it the plot needs or None, file, function)
PLOTS = [
    ("contacts", None, "contacts_P_z.png", plot_contacts),
    ("shapes", None, "shapes_P_z.png", plot_shapes),
    ("radial", None, "radial_g.png", plot_g),
    ("radial", None, "radial_Z.png", plot_z),
    ("radial", "g_z", "radial_g_z.png", plot_g_z),
    ("order", None, "order_P_q6.png", plot_order),
    ("voronoi", None, "voronoi_local_phi.png", plot_local_phi),
    ("voronoi", "omega_histogram", "voronoi_omega.png", plot_omega),
    ("voronoi", "cell_volume_histogram", "voronoi_cell_volume.png", plot_cell_volume),
    ("voronoi", "orientational_free_volume", "voronoi_free_volume.png", plot_free_volume),
    ("triclinic", None, "triclinic_x.png", plot_triclinic),
]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    source, directory = sys.argv[1], sys.argv[2]
    analysis = json.load(sys.stdin if source == "-" else open(source))
    os.makedirs(directory, exist_ok=True)
    for section, part, file_name, plot in PLOTS:
        if section not in analysis or (part and part not in analysis[section]):
            continue
        figure, axes = plt.subplots(figsize=(6, 4.5))
        plot(analysis[section], axes)
        figure.suptitle(f"{os.path.basename(analysis['input'])}: N = {analysis['particles']}", fontsize="small")
        figure.tight_layout()
        path = os.path.join(directory, file_name)
        figure.savefig(path, dpi=120)
        plt.close(figure)


if __name__ == "__main__":
    main()
