"""What stands on what in the 3D scene (and in the simulation built from it)."""

import math

from setitup.models import Scene
from setitup.render.scene3d import stacked


def bases(objects):
    scene = Scene.model_validate({"objects": objects})
    return {o.name: base for o, base in stacked(scene)}


def test_a_bottle_beside_a_turned_mirror_stands_on_the_table():
    # The mirror's bounding box at 45 degrees covers the bottle's centre; its footprint does not.
    mirror = {"name": "mirror", "size": [1.0, 0.25], "height": 1.5,
              "pose": [1.0, 1.0, math.pi / 4]}
    bottle = {"name": "bottle", "size": [0.16, 0.16], "height": 0.2, "pose": [1.3, 0.75, 0.0]}
    assert bases([mirror, bottle])["bottle"] == 0.0


def test_what_lies_on_a_footprint_sits_on_its_top():
    tray = {"name": "tray", "size": [0.9, 0.6], "height": 0.04, "pose": [1.0, 1.0, 0.5]}
    keys = {"name": "keys", "size": [0.2, 0.1], "height": 0.02, "pose": [1.1, 1.1, 0.0]}
    assert bases([tray, keys])["keys"] == 0.04
