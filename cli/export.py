"""``setitup export``: a layout as a simulator's or viewer's scene (URDF, MJCF, GLB, USD)."""

from __future__ import annotations

from pathlib import Path

import typer

from .common import errors_as_messages

FORMAT_HELP = ("urdf (PyBullet), mjcf (MuJoCo), glb (glTF viewers) or usd (Isaac); mjcf and "
               "usd need the sim extra: pip install 'setitup\\[sim]'")
TABLE_POSE_HELP = ("x,y,z,yaw: where the table top's front-left corner (the layout's origin) "
                   "is in the world, metres and radians (default 0,0,0,0)")


def export_layout(layout_file: Path, fmt: str, out: Path, table_pose: str | None = None) -> Path:
    """Export ``layout_file`` (mesh files relative to its folder); the scene file written."""
    from setitup.export import TablePose, check_format, export, read_layout

    check_format(fmt)
    pose = TablePose.parse(table_pose)
    doc = read_layout(layout_file)
    return export(doc, fmt, out, base_dir=layout_file.parent, table_pose=pose)


@errors_as_messages
def export_command(
    layout_file: Path = typer.Argument(..., metavar="LAYOUT",
                                       help="a layout.json that setitup arrange wrote"),
    fmt: str = typer.Option(..., "--format", help=FORMAT_HELP),
    out: Path = typer.Option(..., "--out", help="folder to write the scene file (and its "
                             "meshes) into"),
    table_pose: str | None = typer.Option(None, "--table-pose", help=TABLE_POSE_HELP),
) -> None:
    """Write the table and every object at its pose, in metres, for a simulator or viewer
    (docs/export.md). Exit 2: an unreadable layout, an unknown format, a missing mesh file
    or extra."""
    written = export_layout(layout_file, fmt.lower(), out, table_pose)
    typer.echo(f"wrote {written}")
