"""The table from above: every object's rotated box, filled by category and labelled.

Front edge at the bottom of the image, as in the paper's figures. Ground relations can be drawn
as lines between the centroids of their objects: green where they hold, red where they fail.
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
    for obj in posed:
        x, y = px(np.array(obj.pose.as_tuple()[:2]))[0]
        w = draw.textlength(obj.name, font=font)
        draw.rectangle([x - w / 2 - 2, y - 7, x + w / 2 + 2, y + 6], fill=(255, 255, 255))
        draw.text((x - w / 2, y - 6), obj.name, fill=(0, 0, 0), font=font)
    if report is not None:
        for col in report.collisions:
            for n in col.objects:
                o = scene.objects[scene.index()[n]]
                c = geometry.corners(np.array(o.size), np.array(o.pose.as_tuple()))
                draw.polygon(px(c), outline=(230, 0, 0), width=3)
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    return buf.getvalue()
