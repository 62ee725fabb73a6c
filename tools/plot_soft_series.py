#!/usr/bin/env python3
"""One plot of a soft series document (`hardpack generate --series SERIES.json --plots DIR`).

usage: plot_soft_series.py INPUT.json OUTPUT.png

INPUT.json: {"series": the series document, "plot": NAME}, NAME one of
  C_star     C* against nu with the fits of Eq. 4 (C_0 free, C_0 = 2d) and the line C* = 2d
  phi_r      phi_r (one pass, and the iterative rule) against nu with the fit of Eq. 3
  pressure   the virial pressure against nu (log scale, steps with p > 0) with the fit p = A (nu - phi_J)^b
  trace_F_V  tr F_V against nu, with g_3 nu C (Goncu et al. Eq. 7) in 3D
Compression steps (up to the turn) are circles, decompression steps triangles.
"""
import json
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:
    sys.exit(f"plot_soft_series.py: {error}: install python3-matplotlib and python3-numpy")


def column(steps, name):
    return np.array([np.nan if s[name] is None else s[name] for s in steps], dtype=float)


def branches(axes, steps, turn, name, label, colour):
    nu, y = column(steps, "phi"), column(steps, name)
    axes.plot(nu[: turn + 1], y[: turn + 1], "o", ms=4, color=colour, label=label + " (compression)")
    if turn + 1 < len(steps):
        axes.plot(nu[turn + 1 :], y[turn + 1 :], "v", ms=4, mfc="none", color=colour, label=label + " (decompression)")


def fitted_nu(steps, fit_steps, nu_c):
    nu = column(steps, "phi")[fit_steps]
    return np.linspace(nu_c, nu.max(), 400)[1:]


def main():
    with open(sys.argv[1]) as f:
        given = json.load(f)
    document, plot = given["series"], given["plot"]
    steps, turn, fits = document["steps"], document["turn_step"], document["fits"]
    dimension = document["scene"]["dimension"]
    phi_j = document["onset"]["jammed_packing_fraction"]
    figure, axes = plt.subplots(figsize=(7, 5), dpi=110)
    if plot == "C_star":
        branches(axes, steps, turn, "C_star", "$C^*$", "C0")
        for key, style, name in (("C_star", "-", "Eq. 4"), ("C_star_isostatic", "--", "Eq. 4, $C_0 = 2d$")):
            fit = fits[key]
            if "failed" in fit:
                continue
            c0, c1, a, nu_c = (fit[k]["value"] for k in ("C_0", "C_1", "alpha", "nu_c"))
            x = fitted_nu(steps, fits["steps"], nu_c)
            axes.plot(x, c0 + c1 * (x / nu_c - 1) ** a, style, color="C3",
                      label=f"{name}: $C_0$ {c0:.3f}, $C_1$ {c1:.3f}, $\\alpha$ {a:.3f}, $\\nu_c$ {nu_c:.5f}")
        axes.axhline(2 * dimension, color="grey", lw=0.8, ls=":")
        axes.set_ylabel("$C^* = M_4 / N_4$")
    elif plot == "phi_r":
        branches(axes, steps, turn, "phi_r", r"$\phi_r$ (one pass)", "C0")
        branches(axes, steps, turn, "rattlers_iterative", "iterative", "C2")
        fit = fits["phi_r"]
        if "failed" not in fit:
            pc, pn, nu_c = fit["phi_c"]["value"], fit["phi_nu"]["value"], fit["nu_c"]
            x = fitted_nu(steps, fits["steps"], nu_c)
            axes.plot(x, pc * np.exp(-pn * (x / nu_c - 1)), "-", color="C3",
                      label=f"Eq. 3: $\\phi_c$ {pc:.3f}, $\\phi_\\nu$ {pn:.2f}, $\\nu_c$ {nu_c:.5f}")
        axes.set_ylabel("rattler fraction")
    elif plot == "pressure":
        branches(axes, steps, turn, "pressure", "$p$", "C0")
        fit = fits["pressure"]
        if "failed" not in fit:
            a, b = fit["A"]["value"], fit["b"]["value"]
            x = np.geomspace(max(column(steps, "phi").min() - phi_j, 1e-12), column(steps, "phi").max() - phi_j, 400)
            axes.plot(phi_j + x, a * x**b, "-", color="C3", label=f"$p = A\\,(\\nu - \\phi_J)^b$: b {b:.3f}")
        axes.set_yscale("log")
        axes.set_ylabel(document["units"]["pressure"].split(" (")[0].replace("<sigma>_0", r"$\langle\sigma\rangle_0$"))
    elif plot == "trace_F_V":
        branches(axes, steps, turn, "trace_F_V", r"tr $F_V$", "C0")
        if dimension == 3:
            nu, g3 = column(steps, "phi"), column(steps, "g3_nu_C")
            order = np.argsort(nu)
            axes.plot(nu[order], g3[order], "-", color="C3", lw=0.8, label=r"$g_3 \nu C$ (Eq. 7)")
        axes.set_ylabel(r"tr $F_V$")
    else:
        sys.exit(f"plot_soft_series.py: unknown plot {plot!r}")
    axes.axvline(phi_j, color="grey", lw=0.8, ls="--")
    axes.set_xlabel(r"$\nu$ (packing fraction); dashed: the onset's $\phi_J$")
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(sys.argv[2])


if __name__ == "__main__":
    main()
