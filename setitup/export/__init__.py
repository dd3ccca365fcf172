"""Layouts exported to simulators and viewers: URDF (PyBullet), MJCF (MuJoCo), GLB (glTF
viewers) and USD (Isaac, Omniverse), in metres, in a world frame the caller places the table in.

``scene`` turns a layout document into rigid bodies once; each format's module writes those
bodies as files (``files(scene) -> {relative path: bytes}``), and ``export`` writes them into a
folder, all or nothing. docs/export.md says what each format holds; docs/layout-format.md
(Frames) the frames.
"""

from __future__ import annotations

import importlib
import os
import shutil
import tempfile
from pathlib import Path

from setitup.document import LayoutDocument
from setitup.errors import InvalidInputError
from setitup.export.scene import FORMATS, ExportScene, TablePose, build, read_layout

__all__ = ["FORMATS", "ExportScene", "TablePose", "build", "export", "files", "read_layout",
           "render"]

#: What each format needs beyond the core install (the ``sim`` extra), imported only there.
NEEDS = {"mjcf": ("mujoco", "mujoco"), "usd": ("pxr", "usd-core")}
EXTRA = "pip install 'setitup[sim]'"


def check_format(fmt: str) -> str:
    """``fmt``, known and with its dependency installed, or one ``InvalidInputError``."""
    if fmt not in FORMATS:
        raise InvalidInputError(f"unknown export format {fmt!r}: one of "
                                f"{', '.join(FORMATS)}")
    if fmt in NEEDS:
        module, package = NEEDS[fmt]
        try:
            importlib.import_module(module)
        except ImportError:
            raise InvalidInputError(f"the {fmt} export needs {package}: {EXTRA}") from None
    return fmt


def render(scene: ExportScene, fmt: str) -> dict[str, bytes]:
    """The files of ``scene`` in ``fmt``: relative path -> bytes, the scene file first."""
    check_format(fmt)
    module = importlib.import_module(f"setitup.export.{'gltf' if fmt == 'glb' else fmt}")
    return module.files(scene)


def files(doc: LayoutDocument, fmt: str, base_dir: str | Path = ".",
          table_pose: TablePose | None = None) -> dict[str, bytes]:
    """``render(build(doc, base_dir, table_pose), fmt)``."""
    check_format(fmt)
    return render(build(doc, base_dir, table_pose), fmt)


def export(doc: LayoutDocument, fmt: str, out: str | Path, base_dir: str | Path = ".",
           table_pose: TablePose | None = None) -> Path:
    """Write the export of ``doc`` in ``fmt`` into the folder ``out``; the scene file's path.

    All or nothing: every file is made first (an error leaves ``out`` as it was), written
    into a temporary folder inside ``out`` with the one atomic writer, then moved into place
    (a ``meshes/`` or ``objects/`` folder of an earlier export is replaced whole)."""
    from setitup.io import write_bytes_atomic

    written = files(doc, fmt, base_dir, table_pose)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(dir=out, prefix=".export-"))
    try:
        for rel, data in written.items():
            write_bytes_atomic(staging / rel, data)
        for entry in sorted(staging.iterdir()):
            target = out / entry.name
            if entry.is_dir() and target.is_dir():
                old = Path(tempfile.mkdtemp(dir=out, prefix=".old-"))
                os.replace(target, old / entry.name)
                os.replace(entry, target)
                shutil.rmtree(old, ignore_errors=True)
            else:
                os.replace(entry, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return out / next(iter(written))


def zipped(written: dict[str, bytes]) -> bytes:
    """The files of an export as one zip (``GET /layouts/{id}/export`` of URDF and MJCF)."""
    import io
    import zipfile

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
        for rel, data in written.items():
            archive.writestr(rel, data)
    return buffer.getvalue()
