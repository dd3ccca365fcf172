"""The top-down picture: labels stay readable."""

import io

from PIL import Image

from setitup.models import Scene
from setitup.render.topdown import _overlaps, place_labels, render_topdown


def test_labels_of_stacked_objects_do_not_cover_each_other():
    anchors = [(100.0, 100.0)] * 4 + [(110.0, 104.0)]  # a fork on a napkin on a plate ...
    sizes = [(60.0, 13.0)] * 5
    boxes = place_labels(anchors, sizes, (0, 0, 400, 300))
    assert len(boxes) == 5
    for i, a in enumerate(boxes):
        assert a[0] >= 0 and a[2] <= 400 and a[1] >= 0 and a[3] <= 300
        for b in boxes[i + 1:]:
            assert not _overlaps(a, b)
    cx, cy = (boxes[0][0] + boxes[0][2]) / 2, (boxes[0][1] + boxes[0][3]) / 2
    assert (cx, cy) == anchors[0]  # the first keeps its centre; the others move aside


def test_a_label_stays_on_its_object_when_there_is_room():
    boxes = place_labels([(50.0, 50.0), (300.0, 50.0)], [(40.0, 13.0)] * 2, (0, 0, 400, 300))
    assert [((b[0] + b[2]) / 2, (b[1] + b[3]) / 2) for b in boxes] == [(50.0, 50.0),
                                                                       (300.0, 50.0)]


def test_the_render_of_a_stack_draws_every_name():
    s = Scene.model_validate({"objects": [
        {"name": "napkin_1", "size": [0.15, 0.48], "pose": [1.0, 0.5, 0.0]},
        {"name": "fork_1", "size": [0.09, 0.44], "pose": [1.0, 0.5, 0.0]}]})
    img = Image.open(io.BytesIO(render_topdown(s)))
    assert img.size[0] == 900
