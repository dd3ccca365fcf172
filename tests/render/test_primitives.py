"""Render primitives a family brings as data: drawn over the footprint and height like the
built-in ones, found through the registry, and an unknown one in a catalog is one clear error."""

from __future__ import annotations

import json

import numpy as np
import pytest

from setitup.errors import InvalidInputError
from setitup.plugin import BUILT_IN_PRIMITIVES, PackagedFamily, RenderPrimitive
from setitup.render import meshes

STAND = {"parts": [{"shape": "box", "size": [1.0, 1.0, 0.1]},
                   {"shape": "box", "size": [0.9, 0.1, 0.9], "at": [0.0, 0.3, 0.1]},
                   {"shape": "cylinder", "size": [0.1, 0.0, 0.5], "at": [-0.3, 0.0, 0.1]}]}


def test_a_data_primitive_is_drawn_over_the_footprint_and_height():
    extra = {"stand": RenderPrimitive.model_validate(STAND)}
    v, f = meshes.primitive("stand", 0.4, 0.2, 0.5, extra)
    assert np.allclose(v.min(0), [-0.2, -0.1, 0.0]) and np.allclose(v.max(0), [0.2, 0.1, 0.5])
    assert f.max() < len(v) and len(f) > 12 * 2  # two boxes and a cone
    plain = meshes.primitive("stand", 0.4, 0.2, 0.5)  # not known here: a box
    assert len(plain[1]) == 12
    assert "stand" not in BUILT_IN_PRIMITIVES


def _family(tmp_path, monkeypatch, render: str, primitives: dict | None):
    pkg = f"fam_primitives_{abs(hash(str(tmp_path)))}"  # a module of its own per test
    package = tmp_path / pkg
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "catalog.json").write_text(json.dumps({"entries": [
        {"category": "vanity", "size": [0.5, 0.2], "height": 0.6, "render": render,
         "role": "mirror"}]}))
    if primitives is not None:
        (package / "primitives.json").write_text(json.dumps(primitives))
    monkeypatch.syspath_prepend(str(tmp_path))

    class Family(PackagedFamily):
        name = "vanity_table"
        data_package = pkg

    return Family()


def test_a_family_brings_its_primitives_in_primitives_json(tmp_path, monkeypatch):
    family = _family(tmp_path, monkeypatch, "stand", {"stand": STAND})
    assert family.catalog().entries[0].render == "stand"
    assert list(family.render_primitives()) == ["stand"]


def test_a_catalog_naming_an_unknown_primitive_is_one_clear_error(tmp_path, monkeypatch):
    family = _family(tmp_path, monkeypatch, "stnad", None)
    with pytest.raises(InvalidInputError, match="vanity: unknown render primitive 'stnad'"):
        family.catalog()


def test_a_bad_primitive_names_its_file_and_part(tmp_path, monkeypatch):
    bad = {"stand": {"parts": [{"shape": "sphere", "size": [1, 1, 1]}]}}
    family = _family(tmp_path, monkeypatch, "stand", bad)
    with pytest.raises(InvalidInputError, match=r"primitives\.json: stand"):
        family.render_primitives()


def test_the_registry_collects_the_families_primitives(registry, monkeypatch):
    family = next(iter(registry.families.values()))
    monkeypatch.setattr(type(family), "render_primitives",
                        lambda self: {"stand": RenderPrimitive.model_validate(STAND)})
    assert "stand" in registry.render_primitives


def test_the_3d_view_draws_a_familys_primitive(monkeypatch):
    pytest.importorskip("pybullet")
    from setitup.models import Scene
    from setitup.render import scene3d

    drawn = []
    real = meshes.primitive

    def spy(kind, sx, sy, h, extra=None):
        drawn.append((kind, sorted(extra or {})))
        return real(kind, sx, sy, h, extra)

    monkeypatch.setattr(scene3d, "family_primitives",
                        lambda: {"stand": RenderPrimitive.model_validate(STAND)})
    monkeypatch.setattr(meshes, "primitive", spy)
    scene = Scene.model_validate({"objects": [{"name": "vanity", "size": [0.5, 0.2],
                                               "height": 0.6, "render": "stand",
                                               "pose": [1.5, 1.0, 0.0]}]})
    png = scene3d.render_3d(scene, width=64, height=48)
    assert png[:4] == b"\x89PNG" and ("stand", ["stand"]) in drawn
