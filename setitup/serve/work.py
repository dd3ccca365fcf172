"""What the server's worker processes run: module-level functions of plain data in and out.

Each worker loads torch, the plugins and every denoiser once (``warm``), then answers tasks.
A task never raises for its request's own errors: it returns ``{"error": ..., "status": ...}``
with the HTTP status of the error's class (the CLI's exit-code classes: bad input 422, an
unusable model 502), because an exception crossing the process boundary must pickle and a
plugin's may not.
"""

from __future__ import annotations

import contextlib
import logging
import os
import time
from typing import Any

from pydantic import ValidationError

from setitup.errors import SetItUpError

log = logging.getLogger(__name__)

#: HTTP status of each error class; the first match wins, ``SetItUpError`` is bad input.
BAD_INPUT, UNUSABLE_MODEL, INTERNAL = 422, 502, 500


def status_of(exc: BaseException) -> int:
    """The HTTP status of an error: what ``setitup`` exits 2 for is the caller's (422) or the
    model's (502); anything else is a bug (500)."""
    from setitup.providers import LLMError

    if isinstance(exc, LLMError):
        return UNUSABLE_MODEL
    if isinstance(exc, SetItUpError | ValidationError):
        return BAD_INPUT
    return INTERNAL


def failure(exc: BaseException) -> dict[str, Any]:
    """The one-line, redacted error of a task (what the CLI would print after ``error:``)."""
    from setitup.io import describe_validation_error
    from setitup.llm.redact import redact

    if isinstance(exc, ValidationError):
        text = describe_validation_error(exc, "request")
    elif isinstance(exc, SetItUpError):
        text = str(exc)
    else:
        text = f"internal error: {type(exc).__name__}: {exc}"
        log.error("a request failed with a bug (answered 500)", exc_info=exc)
    line = text.splitlines()[0] if text else type(exc).__name__
    return {"error": redact(line)[:1000], "status": status_of(exc)}


def warm() -> dict[str, Any]:
    """Load every relation's denoiser, plan every family's default request and arrange the
    first one small, so the first request pays nothing a later one does not. The worker's
    pid and what loading took.

    Every family's plan and every denoiser's folded weights, not one family's: a worker
    warmed on another family paid 0.05-0.1 s for them on the first dining request it got."""
    started = time.perf_counter()
    from setitup import api
    from setitup.arrangement import arrange
    from setitup.diffusion import stacked
    from setitup.registry import get_registry

    reg = get_registry()
    for relation in reg.relations.values():
        # A relation without weights fails when a request uses it, not here.
        with contextlib.suppress(SetItUpError):
            stacked.prepare(relation.denoiser())
    families = sorted(reg.families.values(), key=lambda f: (f.display_order, f.name))
    arranged = False
    for family in families:
        try:
            instruction, objects = family.default_request()
        except NotImplementedError:
            continue
        if not arranged:
            arrange(family.name, registry=reg, candidates=2)
            arranged = True
        else:
            api.plan(family.name, instruction, list(objects), "offline")
    return {"pid": os.getpid(), "seconds": round(time.perf_counter() - started, 3)}


def arrange_together_task(bodies: list[dict[str, Any]], llm: dict[str, Any] | None,
                          time_budget: float | None) -> list[dict[str, Any]]:
    """``POST /arrange`` for one body or several that waited together: each one's layout
    document, or its error. Those that plan one graph are drawn together
    (``arrangement.arrange_together``), each answer bit for bit what it is alone (with the
    workers' one torch thread)."""
    from setitup.arrangement import arrange_together
    from setitup.calls import ArrangeCall
    from setitup.llm.settings import LLMSettings

    started = time.perf_counter()
    settings = LLMSettings.model_validate(llm) if llm else None
    calls: list[ArrangeCall | Exception] = []
    for body in bodies:
        try:
            calls.append(ArrangeCall.model_validate(body).capped(time_budget))
        except ValidationError as exc:  # the route validated it already: a changed model
            calls.append(exc)
    valid = [c for c in calls if not isinstance(c, Exception)]
    results = iter(arrange_together(valid, llm=settings))
    answers = []
    for call in calls:
        result = call if isinstance(call, Exception) else next(results)
        if isinstance(result, Exception):
            answers.append(failure(result))
            continue
        try:
            result.timings["total"] = time.perf_counter() - started
            answers.append({"document": result.document(), "worker": os.getpid()})
        except Exception as exc:
            answers.append(failure(exc))
    return answers


def plan_task(body: dict[str, Any], llm: dict[str, Any] | None) -> dict[str, Any]:
    """``POST /plan``: the plan (as ``setitup plan --json`` prints it), or the error."""
    from setitup import api
    from setitup.llm.redact import redact_data
    from setitup.llm.settings import LLMSettings

    try:
        scene = body.get("scene")
        objects = body.get("objects") or []
        if scene is not None:
            from setitup.models import Scene

            objects = Scene.model_validate(scene)
        settings = (LLMSettings.model_validate(llm) if llm else LLMSettings()).for_request(
            body.get("api_base"))
        result = api.plan(body["family"], body.get("instruction"), objects, body["planner"],
                          model=body.get("model"), seed=body.get("seed", 0), llm=settings,
                          request=body.get("request"), relations=body.get("relations") or ())
        return {"plan": redact_data(result.model_dump(mode="json", exclude={"scene"}))}
    except Exception as exc:
        return failure(exc)


def check_task(layout: dict[str, Any], relations: list | None) -> dict[str, Any]:
    """``POST /check``: the relations that hold in a posed scene, and, for ``relations``
    (the layout's own when absent), whether each holds and by what margin, with the
    collisions and overhangs: what the viewer redraws after an object is dragged."""
    from setitup import api
    from setitup.grounding import report as reports
    from setitup.grounding.graph import compile_graph
    from setitup.models import Scene
    from setitup.registry import get_registry

    try:
        scene = Scene.model_validate(layout)
        reg = get_registry()
        holding = api.check_scene(scene, reg)
        asked = api.ground_relations(relations if relations is not None
                                     else layout.get("relations") or [])
        graph = compile_graph(scene, asked, reg.relations)
        report = reports.report(graph, scene.poses())
        return {"holds": [g.model_dump() for g in holding],
                "report": {"relations": [{"relation": c.relation.model_dump(),
                                          "holds": c.holds, "violation": c.violation,
                                          "margin": c.margin} for c in report.relations],
                           "satisfied": report.satisfied, "total": len(report.relations),
                           "collisions": [{"objects": list(c.objects), "depth": c.depth}
                                          for c in report.collisions],
                           "off_table": report.off_table,
                           "status": "ok" if report.ok else "best-effort"}}
    except Exception as exc:
        return failure(exc)


def render_task(document: dict[str, Any], view: str) -> dict[str, Any]:
    """``GET /layouts/{id}/topdown.png`` (relations drawn) or ``render.png``: PNG bytes."""
    from setitup.models import LayoutReport, Scene

    try:
        scene = Scene.model_validate(document)
        if view == "topdown":
            from setitup.render.topdown import render_topdown

            report = LayoutReport.model_validate(document.get("report") or {})
            return {"png": render_topdown(scene, report, draw_relations=True)}
        from setitup.render.scene3d import render_3d

        return {"png": render_3d(scene)}
    except Exception as exc:
        return failure(exc)


#: What ``GET /layouts/{id}/export`` answers: the one self-contained file of GLB and USD, a
#: zip of the folder (scene file, meshes) of URDF and MJCF.
EXPORT_TYPES = {"glb": "model/gltf-binary", "usd": "model/vnd.usda", "urdf": "application/zip",
                "mjcf": "application/zip"}


def export_task(document: dict[str, Any], fmt: str, base_dir: str | None) -> dict[str, Any]:
    """``GET /layouts/{id}/export?format=``: ``{"data": bytes, "name", "media_type"}``
    (``setitup.export``), its mesh files found under ``base_dir`` (the meshes folder)."""
    from setitup.document import LayoutDocument
    from setitup.export import check_format, files, zipped

    try:
        check_format(fmt)
        written = files(LayoutDocument.model_validate(document), fmt, base_dir or ".")
        if len(written) == 1:
            ((name, data),) = written.items()
        else:
            name, data = f"layout-{fmt}.zip", zipped(written)
        return {"data": data, "name": name, "media_type": EXPORT_TYPES[fmt]}
    except Exception as exc:
        return failure(exc)
