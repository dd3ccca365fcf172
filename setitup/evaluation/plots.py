"""The evaluation's pictures: the scalability figure (matplotlib, the ``plot`` extra) and the
per-family galleries of our layouts beside the authors' (Pillow). The runner only runs."""

from __future__ import annotations

import io
from collections.abc import Iterable


def matplotlib_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("matplotlib") is not None


def scalability_plot(runs: Iterable, families: dict[str, tuple[str, str]]) -> bytes:
    """PNG: functionality and feasibility of every run against its number of objects and of
    planner relations (the paper's scalability figure), one colour per family.
    ``families`` maps a family's name to its label and colour, in display order."""
    import matplotlib

    matplotlib.use("Agg")  # no screen; set before pyplot is imported
    from matplotlib import pyplot as plt

    runs = list(runs)
    fig, axes = plt.subplots(1, 2, figsize=(9.2, 3.6), sharey=True)
    for ax, (attr, label) in zip(axes, (("objects", "objects"),
                                        ("relations", "planner relations")), strict=True):
        for name, (shown, colour) in families.items():
            mine = [r for r in runs if r.family == name]
            if not mine:
                continue
            xs = [getattr(r, attr) for r in mine]
            ax.scatter(xs, [100 * r.functionality for r in mine], marker="o",
                       facecolors="none", edgecolors=colour, label=f"{shown} functionality")
            ax.scatter(xs, [100 * r.feasibility for r in mine], marker="+", color=colour,
                       label=f"{shown} feasibility")
        ax.set_xlabel(f"number of {label}")
        ax.set_ylim(-5, 105)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("score (%)")
    axes[1].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def gallery(items) -> bytes:
    """PNG: one row per ``(arrangement, dev case)``: our layout beside the authors'."""
    from PIL import Image, ImageDraw

    from setitup.render.topdown import render_topdown

    rows = []
    for a, case in items:
        ours = Image.open(io.BytesIO(a.render_topdown()))
        ref = Image.open(io.BytesIO(render_topdown(case.scene)))
        row = Image.new("RGB", (ours.width + ref.width, ours.height + 24), "white")
        row.paste(ours, (0, 24))
        row.paste(ref, (ours.width, 24))
        draw = ImageDraw.Draw(row)
        draw.text((10, 6), f"case {case.index}: setitup ({a.plan.planner})", fill="black")
        draw.text((ours.width + 10, 6), f"case {case.index}: the authors' layout", fill="black")
        rows.append(row)
    width = max(r.width for r in rows)
    grid = Image.new("RGB", (width, sum(r.height for r in rows)), "white")
    y = 0
    for r in rows:
        grid.paste(r, (0, y))
        y += r.height
    buf = io.BytesIO()
    grid.save(buf, format="PNG")
    return buf.getvalue()
