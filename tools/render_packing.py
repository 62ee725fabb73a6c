#!/usr/bin/env python3
"""Draws hardpack packings with matplotlib; run by `hardpack render`, which computes the contacts
and rattlers and passes them in a JSON file.

usage: render_packing.py SPEC.json PICTURE.png|.pdf|.svg

SPEC: {"title": str, "view": "projection"|"slice"|"both", "panels": [panel, ...]} with each panel
{"title", "caption", "dimension", "box", "positions", "radii", "contacts": [[i, j], ...],
"rattler": [0|1, ...]} and optionally "color_by": "rattlers" (two flat colours), "q6" | "local-phi" |
"triclinic" with "values" (one per particle, null where undefined: grey) and "value_label" (viridis
from the smallest to the largest value, with a colour bar), or "force" with "forces": [[i, j, f/<f>],
...] (contacts drawn with width and viridis colour by force, particles pale). One panel is drawn large;
several make a contact sheet. 2D: disks, with
their periodic images clipped to the box, contacts as lines between centres (through the nearest
image), rattlers in a second colour, the box outline. 3D: a shaded projection along z (depth as
brightness, nearer spheres over farther ones) and/or the slice through z = Lz / 2.
"""
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle, Polygon, Rectangle
except ImportError as error:
    sys.exit(f"render_packing.py: {error}: install python3-matplotlib and python3-numpy")

BACKBONE = plt.get_cmap("Blues")
RATTLER = plt.get_cmap("Oranges")
CONTACT_COLOUR = "#222222"
VALUE_MAP = plt.get_cmap("viridis")
UNDEFINED = "#bbbbbb"
FLAT_BACKBONE = "#4a7fc1"
FLAT_RATTLER = "#f08c28"
PALE = "#e4e4e4"


def value_range(values):
    """The smallest and largest defined value (a zero span widened, so that all map to the middle)."""
    defined = [v for v in values if v is not None]
    if not defined:
        return 0.0, 1.0
    low, high = min(defined), max(defined)
    return (low - 0.5, high + 0.5) if high == low else (low, high)


def particle_colour(panel, i, shade):
    """The colour of particle i under the panel's color_by; shade (0..1) for the default colouring."""
    by = panel.get("color_by")
    if by == "rattlers":
        return FLAT_RATTLER if panel["rattler"][i] else FLAT_BACKBONE
    if by == "force":
        return PALE
    if "values" in panel:
        value = panel["values"][i]
        if value is None:
            return UNDEFINED
        low, high = value_range(panel["values"])
        return VALUE_MAP((value - low) / (high - low))
    return (RATTLER if panel["rattler"][i] else BACKBONE)(shade)


def images_in_box(centre, radius, box):
    """Periodic images (x, y) of a disk of this radius that reach into the box [0, Lx) x [0, Ly)."""
    shifts = [[s for s in (-1, 0, 1) if -radius < centre[a] + s * box[a] < box[a] + radius] for a in (0, 1)]
    return [(centre[0] + sx * box[0], centre[1] + sy * box[1]) for sx in shifts[0] for sy in shifts[1]]


def size_shades(radii):
    """0.45 to 0.85 along the radius range: larger particles darker."""
    radii = np.asarray(radii)
    span = radii.max() - radii.min()
    return 0.65 + 0.0 * radii if span == 0 else 0.45 + 0.4 * (radii - radii.min()) / span


def frame(ax, box, title):
    ax.add_patch(Rectangle((0, 0), box[0], box[1], fill=False, edgecolor="black", linewidth=1.2, zorder=5))
    margin = 0.02 * max(box[0], box[1])
    ax.set_xlim(-margin, box[0] + margin)
    ax.set_ylim(-margin, box[1] + margin)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)
    ax.set_title(title.strip(), fontsize=8)


def add_clipped_to_box(ax, box, collection):
    """Adds the collection, then clips it to the box (add_collection would reset the clip path)."""
    ax.add_collection(collection)
    collection.set_clip_path(Rectangle((0, 0), box[0], box[1], transform=ax.transData))


def heading(panel, view):
    first = ": ".join(part for part in (panel["title"], view) if part)
    return f"{first}\n{panel['caption']}" if first else panel["caption"]


def reach_of(panel, i, radius):
    """How far particle i reaches from its centre: its radius, or its shape's largest offset."""
    return panel["reach"][i] if "outlines" in panel else radius


def particle_patches(panel, i, centre, radius):
    """A disk, or the polygons of particle i's shape outline (offsets from its centre)."""
    if "outlines" not in panel:
        return [Circle(centre, radius)]
    return [Polygon(np.asarray(outline) + np.asarray(centre)[:2], closed=True) for outline in panel["outlines"][i]]


def draw_disks(ax, panel, centres, radii, depth_shade=None):
    """Disks at the given centres (with their periodic images), coloured by size and rattler."""
    box = panel["box"]
    shades = size_shades(panel["radii"]) if depth_shade is None else depth_shade
    patches, colours = [], []
    for i, (centre, radius) in enumerate(zip(centres, radii)):
        colour = particle_colour(panel, i, shades[i])
        for image in images_in_box(centre, reach_of(panel, i, radius), box):
            for patch in particle_patches(panel, i, image, radius):
                patches.append(patch)
                colours.append(colour)
    disks = PatchCollection(patches, facecolors=colours, edgecolors="#333333", linewidths=0.3, zorder=2, gid="particles")
    add_clipped_to_box(ax, box, disks)


def draw_contacts(ax, panel):
    """A segment from each centre to its partner's nearest image, both ways, so that a contact through
    the boundary shows on both sides (in 3D, of the projections on z). Coloured by force: width
    proportional to f/<f> and viridis on [0, the largest f/<f>]."""
    box = np.asarray(panel["box"][:2])
    positions = np.asarray(panel["positions"])[:, :2]
    by_force = panel.get("color_by") == "force"
    pairs = [(i, j, f) for i, j, f in panel["forces"]] if by_force else [(i, j, None) for i, j in panel["contacts"]]
    largest = max([f for _, _, f in pairs], default=1.0) if by_force else 1.0
    segments, colours, widths = [], [], []
    base = 0.6 if len(panel["radii"]) < 200 else 0.3
    for i, j, force in pairs:
        separation = positions[j] - positions[i]
        separation -= box * np.round(separation / box)
        segments.append([positions[i], positions[i] + separation])
        segments.append([positions[j], positions[j] - separation])
        colour = VALUE_MAP(force / largest) if by_force else CONTACT_COLOUR
        width = 2.5 * base * force if by_force else base
        colours += [colour, colour]
        widths += [width, width]
    lines = LineCollection(segments, colors=colours, linewidths=widths, zorder=3, gid="contacts")
    add_clipped_to_box(ax, panel["box"], lines)


def draw_2d(ax, panel):
    draw_disks(ax, panel, panel["positions"], panel["radii"])
    draw_contacts(ax, panel)
    frame(ax, panel["box"], heading(panel, ""))


def draw_projection(ax, panel):
    """Spheres seen from +z: farther ones first, nearer ones brighter, each with a highlight."""
    positions = np.asarray(panel["positions"])
    radii = np.asarray(panel["radii"])
    box = panel["box"]
    order = np.argsort(positions[:, 2])
    patches, colours = [], []
    for i in order:
        depth = positions[i, 2] / box[2]  # 0 far, 1 near
        base = particle_colour(panel, i, 0.35 + 0.55 * depth)
        for image in images_in_box(positions[i], reach_of(panel, i, radii[i]), box):
            for patch in particle_patches(panel, i, image, radii[i]):
                patches.append(patch)
                colours.append(base)
            highlight = (image[0] - 0.35 * radii[i], image[1] + 0.35 * radii[i])
            patches.append(Circle(highlight, 0.3 * radii[i]))
            colours.append((1, 1, 1, 0.45))
    spheres = PatchCollection(patches, facecolors=colours, edgecolors="none", zorder=2)
    add_clipped_to_box(ax, box, spheres)
    if panel.get("color_by") == "force":
        draw_contacts(ax, panel)
    frame(ax, box, heading(panel, "projection along z"))


def draw_slice(ax, panel):
    """Cross-sections of the spheres (and their z images) cut by the plane z = Lz / 2."""
    positions = np.asarray(panel["positions"])
    radii = np.asarray(panel["radii"])
    box = panel["box"]
    plane = box[2] / 2
    dz = positions[:, 2] - plane
    dz -= box[2] * np.round(dz / box[2])
    cut = np.nonzero(np.abs(dz) < radii)[0]
    centres = positions[cut, :2]
    sections = np.sqrt(radii[cut] ** 2 - dz[cut] ** 2)
    sliced = dict(panel, rattler=[panel["rattler"][i] for i in cut], radii=list(radii[cut]))
    draw_disks(ax, sliced, centres, sections, depth_shade=size_shades(radii)[cut])
    frame(ax, box, heading(panel, f"slice z = Lz/2, {len(cut)} spheres cut"))


def panel_drawers(panel, view):
    if panel["dimension"] == 2:
        return [draw_2d]
    if "outlines" in panel:  # shapes: seen along z only
        return [draw_projection]
    return {"projection": [draw_projection], "slice": [draw_slice], "both": [draw_projection, draw_slice]}[view]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as spec_file:
        spec = json.load(spec_file)
    panels = spec["panels"]
    view = spec.get("view", "both") if len(panels) == 1 else "projection"
    drawings = [(panel, drawer) for panel in panels for drawer in panel_drawers(panel, view)]
    columns = math.ceil(math.sqrt(len(drawings)))
    rows = math.ceil(len(drawings) / columns)
    size = 6.0 if len(drawings) <= 2 else 3.2
    figure, axes = plt.subplots(rows, columns, figsize=(size * columns, size * rows + 0.4), squeeze=False)
    for ax in axes.flat[len(drawings):]:
        ax.axis("off")
    for ax, (panel, drawer) in zip(axes.flat, drawings):
        drawer(ax, panel)
    by = panels[0].get("color_by")
    if by in (None, "rattlers"):
        flat = by == "rattlers"
        handles = [Circle((0, 0), 1, color=FLAT_BACKBONE if flat else BACKBONE(0.65), label="backbone"),
                   Circle((0, 0), 1, color=FLAT_RATTLER if flat else RATTLER(0.65), label="rattler")]
        figure.legend(handles=handles, loc="lower center", ncol=2, fontsize=8, frameon=False)
    elif len(panels) == 1:
        if by == "force":
            low, high, label = 0.0, max([f for _, _, f in panels[0]["forces"]], default=1.0), "f / <f>"
        else:
            (low, high), label = value_range(panels[0]["values"]), panels[0]["value_label"]
        scale = plt.cm.ScalarMappable(norm=matplotlib.colors.Normalize(low, high), cmap=VALUE_MAP)
        figure.colorbar(scale, ax=list(axes.flat), orientation="horizontal", fraction=0.04, pad=0.04, label=label)
    figure.suptitle(spec.get("title", ""), fontsize=10)
    if by in (None, "rattlers") or len(panels) > 1:
        figure.tight_layout(rect=(0, 0.03, 1, 0.97))
    extension = os.path.splitext(sys.argv[2])[1].lstrip(".") or "png"
    figure.savefig(sys.argv[2], format=extension, dpi=150 if len(drawings) <= 2 else 110)


if __name__ == "__main__":
    main()
