"""The server's routes: the API (``api_router``) and the viewer's page (``viewer_router``).

Each route reads the ``Service`` from the application (``app.state.service``), so a test can
serve the same routes over a fake pool (``create_app(config, pool=...)``).
"""

from __future__ import annotations

from importlib import resources
from typing import Any

from fastapi import APIRouter, Depends, Query, Request
from fastapi.responses import FileResponse, JSONResponse, RedirectResponse, Response
from pydantic import BaseModel, ConfigDict, Field

from setitup.calls import ArrangeCall, PlanCall
from setitup.models import GroundRelation
from setitup.serve import work
from setitup.serve.meshfolder import MeshRoute, relative_document
from setitup.serve.problems import HTTPProblem
from setitup.serve.service import Service, together_key
from setitup.serve.store import VIEWS


class CheckRequest(BaseModel):
    """``POST /check``: a posed scene or a layout document (``table``, ``objects`` with
    poses), and optionally the ground relations to measure (default: the layout's own)."""

    model_config = ConfigDict(extra="ignore")

    table: dict[str, Any] | None = None
    objects: list[dict[str, Any]] = Field(max_length=200)
    relations: list[GroundRelation] | None = Field(default=None, max_length=2000)


def service(request: Request) -> Service:
    return request.app.state.service


def links(layout_id: str) -> dict[str, str]:
    return {"self": f"/layouts/{layout_id}", "topdown": f"/layouts/{layout_id}/topdown.png",
            "render": f"/layouts/{layout_id}/render.png", "viewer": f"/?layout={layout_id}",
            "export": f"/layouts/{layout_id}/export?format=glb"}


#: Every API route reads a body's mesh files under the meshes folder only (``meshfolder``).
api_router = APIRouter(route_class=MeshRoute)


@api_router.get("/health")
async def health(svc: Service = Depends(service)):
    """Ready (200) while at least one warm worker lives; 503 before the workers have loaded
    their weights, and while every one is dead or being replaced. ``pids`` are the live
    warm workers' (checked now), ``restarts`` the workers replaced."""
    body, status = svc.health()
    return JSONResponse(body, status_code=status)


@api_router.get("/families")
def families(svc: Service = Depends(service)):
    return svc.families


@api_router.get("/families/{name}")
def family(name: str, svc: Service = Depends(service)):
    from setitup.api import family_summary

    reg = svc.registry()
    summary = family_summary(name, reg)
    try:
        instruction, objects = reg.family(name).default_request()
        summary["default_request"] = {"instruction": instruction, "objects": objects}
    except NotImplementedError:
        summary["default_request"] = None
    return summary


@api_router.get("/relations")
def relations(svc: Service = Depends(service)):
    from setitup.api import relation_catalog

    return relation_catalog(svc.registry())


@api_router.get("/planners")
def planners(svc: Service = Depends(service)):
    from setitup.api import planner_catalog

    return planner_catalog(svc.registry())


@api_router.post("/arrange")
async def arrange(request: ArrangeCall, svc: Service = Depends(service)):
    """Arrange objects for an instruction: the layout document (docs/layout-format.md) with
    ``id`` and ``links`` to its renders."""
    config = svc.config
    svc.check_limits(request)
    budget = min(request.time_budget or config.max_time, config.max_time)
    result = await svc.run(work.arrange_together_task, request.model_dump(mode="json"),
                           config.llm, budget, timeout=budget + config.overrun,
                           listed=True, key=together_key(request, budget))
    document = relative_document(result["document"], config.meshes)
    layout_id = svc.store.add(document)
    return {"id": layout_id, "links": links(layout_id), **document}


@api_router.post("/plan")
async def plan(request: PlanCall, svc: Service = Depends(service)):
    """The ground relations a planner proposes (``setitup plan --json``)."""
    svc.check_limits(request)
    result = await svc.run(work.plan_task, request.model_dump(mode="json"), svc.config.llm,
                           timeout=svc.config.max_time + svc.config.overrun)
    return result["plan"]


@api_router.post("/check")
async def check(request: CheckRequest, svc: Service = Depends(service)):
    """The relations that hold in a posed scene, and how the given ones fare."""
    if len(request.objects) > svc.config.max_objects:
        raise HTTPProblem(422, f"{len(request.objects)} objects: this server takes at most "
                               f"{svc.config.max_objects} (--max-objects)")
    layout: dict[str, Any] = {"objects": request.objects}
    if request.table is not None:
        layout["table"] = request.table
    rels = None if request.relations is None else [g.model_dump() for g in request.relations]
    return await svc.run(work.check_task, layout, rels, timeout=svc.config.overrun)


@api_router.get("/layouts/{layout_id}")
def layout(layout_id: str, svc: Service = Depends(service)):
    document = svc.store.get(layout_id)
    if document is None:
        raise HTTPProblem(404, f"no layout {layout_id!r} here (the server keeps the last "
                               f"{svc.config.layouts})")
    return {"id": layout_id, "links": links(layout_id), **document}


@api_router.get("/layouts/{layout_id}/{view}.png")
async def render(layout_id: str, view: str, svc: Service = Depends(service)):
    if view not in VIEWS:
        raise HTTPProblem(404, f"no view {view!r}: topdown or render")
    document = svc.store.get(layout_id)
    if document is None:
        raise HTTPProblem(404, f"no layout {layout_id!r} here")
    png = svc.store.render(layout_id, view)
    if png is None:
        png = (await svc.run(work.render_task, document, view,
                             timeout=svc.config.overrun))["png"]
        svc.store.keep_render(layout_id, view, png)
    return Response(png, media_type="image/png")


@api_router.get("/layouts/{layout_id}/export")
async def export(layout_id: str, fmt: str = Query(..., alias="format", description="urdf, "
                                                  "mjcf, glb or usd"),
                 svc: Service = Depends(service)):
    """The layout for a simulator or viewer (docs/export.md): GLB and USD as their one file,
    URDF and MJCF as a zip of the scene file and its meshes."""
    document = svc.store.get(layout_id)
    if document is None:
        raise HTTPProblem(404, f"no layout {layout_id!r} here")
    meshes = svc.config.meshes
    out = await svc.run(work.export_task, document, fmt,
                        None if meshes is None else str(meshes), timeout=svc.config.overrun)
    return Response(out["data"], media_type=out["media_type"],
                    headers={"Content-Disposition": f'attachment; filename="{out["name"]}"'})


viewer_router = APIRouter(include_in_schema=False)
VIEWER = resources.files("setitup.serve") / "viewer"
VIEWER_TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html"}


@viewer_router.get("/")
def index():
    return FileResponse(str(VIEWER / "index.html"), media_type="text/html")


@viewer_router.get("/viewer/{name}")
def viewer_file(name: str):
    suffix = name[name.rfind("."):] if "." in name else ""
    path = VIEWER / name
    if suffix not in VIEWER_TYPES or "/" in name or not path.is_file():
        raise HTTPProblem(404, f"no viewer file {name!r}")
    return FileResponse(str(path), media_type=VIEWER_TYPES[suffix])


@viewer_router.get("/view/{layout_id}")
def view(layout_id: str):
    return RedirectResponse(f"/?layout={layout_id}")
