"""Draw docs/images/frames.svg: the world, table and object frames of a layout and its export
(docs/layout-format.md, Frames). ``python scripts/frames_figure.py`` rewrites the picture."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Polygon

OUT = Path(__file__).resolve().parents[1] / "docs" / "images" / "frames.svg"
YAW = math.radians(20)  # the table's yaw in the world
ORIGIN = (1.0, 0.6)  # the table frame's origin in the world (metres)
LENGTH, DEPTH = 3.0 * 0.32, 2.0 * 0.32


def to_world(x: float, y: float) -> tuple[float, float]:
    c, s = math.cos(YAW), math.sin(YAW)
    return ORIGIN[0] + c * x - s * y, ORIGIN[1] + s * x + c * y


def arrow(ax, start, direction, label, colour, length=0.22):
    dx, dy = direction[0] * length, direction[1] * length
    ax.annotate("", xy=(start[0] + dx, start[1] + dy), xytext=start,
                arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.8})
    ax.text(start[0] + dx * 1.18, start[1] + dy * 1.18, label, color=colour, fontsize=10,
            ha="center", va="center")


def main() -> None:
    fig, ax = plt.subplots(figsize=(7.2, 4.6))
    corners = [to_world(*p) for p in ((0, 0), (LENGTH, 0), (LENGTH, DEPTH), (0, DEPTH))]
    ax.add_patch(Polygon(corners, closed=True, fc="#e9d8bd", ec="#8a6d45", lw=1.5))
    ax.text(*to_world(LENGTH / 2, -0.07), "front edge (the user sits here, y = 0)",
            rotation=math.degrees(YAW), ha="center", va="center", fontsize=8, color="#6b5334")
    # The world frame.
    arrow(ax, (0, 0), (1, 0), "x", "black")
    arrow(ax, (0, 0), (0, 1), "y", "black")
    ax.text(0.02, -0.08, "world (z up, metres)", fontsize=9)
    # The table frame at the front-left corner of the top.
    c, s = math.cos(YAW), math.sin(YAW)
    arrow(ax, ORIGIN, (c, s), "x (length)", "#b5461f")
    arrow(ax, ORIGIN, (-s, c), "y (depth)", "#b5461f")
    ax.text(ORIGIN[0] - 0.02, ORIGIN[1] - 0.1, "table frame: --table-pose x,y,z,yaw\n"
            "top at its z = 0", fontsize=8, color="#b5461f", ha="right")
    # An object: its footprint turned by theta about its centre.
    ox, oy, theta = 0.42, 0.36, math.radians(-30)  # in the table frame, metres
    size = (0.30, 0.12)
    centre = to_world(ox, oy)
    turn = YAW + theta
    cu, su = math.cos(turn), math.sin(turn)
    pts = []
    for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        lx, ly = u * size[0] / 2, v * size[1] / 2
        pts.append((centre[0] + cu * lx - su * ly, centre[1] + su * lx + cu * ly))
    ax.add_patch(Polygon(pts, closed=True, fc="#9cc3e6", ec="#2c5d8a", lw=1.2))
    arrow(ax, centre, (cu, su), "x: size[0]", "#2c5d8a", 0.2)
    arrow(ax, centre, (-su, cu), "y", "#2c5d8a", 0.12)
    ax.text(centre[0] - 0.28, centre[1] + 0.2, "object frame: pose [x, y, theta]\n"
            "at the footprint's centre, on what it stands on", fontsize=8, color="#2c5d8a")
    ax.set_aspect("equal")
    ax.set_xlim(-0.15, 2.2)
    ax.set_ylim(-0.2, 1.75)
    ax.axis("off")
    ax.set_title("Frames (top view; z points out of the page). Table units x 0.32 = metres",
                 fontsize=10)
    fig.tight_layout()
    plt.rcParams["svg.hashsalt"] = "setitup"
    fig.savefig(OUT, format="svg", metadata={"Date": None})
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
