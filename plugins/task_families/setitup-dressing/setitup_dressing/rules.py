"""Basic functionality of a dressing-table layout, written from what the table is for (the
user sits at the front edge facing the mirror), not from what the planner does.

- the mirror stands at the back, in the middle third;
- makeup is within reach, in the front half (it is used in front of the mirror);
- perfumes stand in a line sorted by width, narrowest on the left;
- each skincare cluster is kept together (its items within 0.8 of each other);
- hair tools are on the dominant-hand side;
- jewellery and accessories stand next to each other (within 0.3).
"""

from __future__ import annotations

import itertools

from setitup.plugin import Catalog, RuleCheck, Scene, box_distance, check

from .params import DressingParameters


def _by_role(scene: Scene, catalog: Catalog) -> dict[str, list]:
    out: dict[str, list] = {}
    for obj in scene.objects:
        if obj.pose is not None:
            out.setdefault(catalog.role_of(obj), []).append(obj)
    return out


def functionality(scene: Scene, params: DressingParameters, catalog: Catalog) -> list[RuleCheck]:
    t = scene.table
    roles = _by_role(scene, catalog)
    checks = []
    for m in roles.get("mirror", []):
        ok = abs(m.pose.x - t.length / 2) <= t.length / 6 and m.pose.y >= t.depth / 2
        checks.append(check("mirror at the back in the middle", ok, [m.name]))
    for item in roles.get("makeup", []):
        checks.append(check("makeup within reach (front half)", item.pose.y < t.depth / 2,
                            [item.name]))
    fragrances = sorted(roles.get("fragrance", []), key=lambda o: o.pose.x)
    if len(fragrances) >= 2:
        widths = [o.size[0] for o in fragrances]
        in_order = all(a <= b + 1e-9 for a, b in itertools.pairwise(widths))
        in_line = max(o.pose.y for o in fragrances) - min(o.pose.y for o in fragrances) <= 0.15
        checks.append(check("perfumes in a line sorted by width", in_order and in_line,
                            [o.name for o in fragrances],
                            f"widths left to right {[round(w, 3) for w in widths]}"))
    skincare = roles.get("skincare", [])
    if len(skincare) >= 2:
        spread = max(box_distance(a, b) for a, b in itertools.combinations(skincare, 2))
        checks.append(check("skincare kept together", spread <= 0.8,
                            [o.name for o in skincare], f"farthest apart {spread:.2f}"))
    for tool in roles.get("hair", []):
        right = tool.pose.x > t.length / 2
        ok = right if params.handedness == "right" else not right
        checks.append(check("hair tools on the dominant side", ok, [tool.name]))
    jewels, extras = roles.get("jewellery", []), roles.get("accessory", [])
    if jewels and extras:
        gap = min(box_distance(a, b) for a in jewels for b in extras)
        checks.append(check("jewellery next to accessories", gap <= 0.3,
                            [o.name for o in jewels + extras], f"gap {gap:.2f}"))
    return checks
