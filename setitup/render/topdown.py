"""The table from above: every object's rotated box, filled by category and labelled.

Front edge at the bottom of the image, as in the paper's figures. Ground relations can be drawn
as lines between the centroids of their objects: green where they hold, red where they fail.
Labels never cover each other: one that would (a fork on its napkin) moves to the nearest free
spot and a leader line joins it to its object's centre.
"""

from __future__ import annotations

import hashlib
import io

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from setitup import geometry
from setitup.models import LayoutReport, Scene

WIDTH = 900
MARGIN = 30
TABLE = (222, 196, 160)
EDGE = (120, 90, 60)


def colour(category: str) -> tuple[int, int, int]:
    """A stable, mid-bright colour per category."""
    h = hashlib.sha256(category.encode()).digest()
    return tuple(int(60 + 160 * (b / 255)) for b in h[:3])  # type: ignore[return-value]


Rect = tuple[float, float, float, float]  # left, top, right, bottom (pixels)

#: Label offsets tried, in pixels: the centre first, then rings of growing radius.
_RINGS = (0, 14, 26, 40, 56, 74, 96, 120)


def _overlaps(a: Rect, b: Rect) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def place_labels(anchors: list[tuple[float, float]], sizes: list[tuple[float, float]],
                 bounds: Rect) -> list[Rect]:
    """A box per label (``sizes`` w, h in pixels), each as near its anchor as it can be with
    no two overlapping and all inside ``bounds``: greedy, in the given order, over rings of
    candidate offsets (the centre, then 8 then 16 directions per ring). A label with no free
    spot within the rings takes its nearest spot inside the bounds (the only case in which
    labels may overlap: a picture far too crowded for its names)."""
    placed: list[Rect] = []
    for (ax, ay), (w, h) in zip(anchors, sizes, strict=True):
        best = None
        for radius in _RINGS:
            steps = 1 if radius == 0 else (8 if radius < 40 else 16)
            for k in range(steps):
                phi = 2 * np.pi * k / steps + np.pi / 2  # straight above first
                cx = ax + radius * np.cos(phi) * 1.6  # labels are wide: reach further sideways
                cy = ay - radius * np.sin(phi)
                r = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
                if r[0] < bounds[0] or r[1] < bounds[1] or r[2] > bounds[2] or r[3] > bounds[3]:
                    continue
                if not any(_overlaps(r, q) for q in placed):
                    best = r
                    break
            if best is not None:
                break
        if best is None:
            cx = min(max(ax, bounds[0] + w / 2), bounds[2] - w / 2)
            cy = min(max(ay, bounds[1] + h / 2), bounds[3] - h / 2)
            best = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
        placed.append(best)
    return placed


def render_topdown(scene: Scene, report: LayoutReport | None = None,
                   draw_relations: bool = False, width: int = WIDTH) -> bytes:
    t = scene.table
    scale = (width - 2 * MARGIN) / t.length
    height = round(t.depth * scale) + 2 * MARGIN
    img = Image.new("RGB", (width, height), (250, 250, 250))
    draw = ImageDraw.Draw(img)
    font = ImageFont.load_default()

    def px(xy: np.ndarray) -> list[tuple[float, float]]:
        xy = np.atleast_2d(xy)
        return [(MARGIN + x * scale, height - MARGIN - y * scale) for x, y in xy]

    draw.rectangle([MARGIN, MARGIN, width - MARGIN, height - MARGIN], fill=TABLE, outline=EDGE,
                   width=3)
    draw.text((width / 2 - 30, height - MARGIN + 8), "front edge", fill=EDGE, font=font)
    posed = [o for o in scene.objects if o.pose is not None]
    # Big things first so what lies on them stays visible.
    for obj in sorted(posed, key=lambda o: -o.size[0] * o.size[1]):
        c = geometry.corners(np.array(obj.size), np.array(obj.pose.as_tuple()))
        draw.polygon(px(c), fill=colour(obj.category), outline=(40, 40, 40))
    if draw_relations and report is not None:
        centre = {o.name: np.array(o.pose.as_tuple()[:2]) for o in posed}
        for check in report.relations:
            names = [n for n in check.relation.objects if n in centre]
            if len(names) < 2:
                continue
            line = px(np.array([centre[n] for n in names]))
            draw.line(line, fill=(40, 160, 60) if check.holds else (210, 40, 40), width=1)
    # Small things are labelled first: they have the least room, and what they lie on is
    # big enough to take its label a little aside.
    order = sorted(posed, key=lambda o: o.size[0] * o.size[1])
    anchors = [px(np.array(o.pose.as_tuple()[:2]))[0] for o in order]
    sizes = [(draw.textlength(o.name, font=font) + 4, 13.0) for o in order]
    boxes = place_labels(anchors, sizes, (0, 0, width, height))
    for obj, (ax, ay), box in zip(order, anchors, boxes, strict=True):
        cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
        if abs(cx - ax) > 1 or abs(cy - ay) > 1:
            # A leader from the object's centre to the nearest point of its label.
            ex, ey = min(max(ax, box[0]), box[2]), min(max(ay, box[1]), box[3])
            draw.line([(ax, ay), (ex, ey)], fill=(30, 30, 30), width=1)
            draw.ellipse([ax - 2, ay - 2, ax + 2, ay + 2], fill=(30, 30, 30))
        draw.rectangle(list(box), fill=(255, 255, 255), outline=(120, 120, 120))
        draw.text((box[0] + 2, box[1]), obj.name, fill=(0, 0, 0), font=font)
    if report is not None:
        for col in report.collisions:
            for n in col.objects:
                o = scene.objects[scene.index()[n]]
                c = geometry.corners(np.array(o.size), np.array(o.pose.as_tuple()))
                draw.polygon(px(c), outline=(230, 0, 0), width=3)
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return buf.getvalue()
