"""Where the Panda's hand takes hold of an object: which way round and where along it.

A top-down hand is much larger than what it picks: the Panda's hand is 21 cm across its
fingers' direction and 7 cm the other way, 3.5 cm above the grasp point. Lowered onto a
perfume bottle beside a mirror with its long side towards the mirror, it knocks the mirror
over; turned a quarter (where the grasp allows it) or moved along the object, it does not. So a
grasp is chosen among candidates by how deep the hand's footprint, at the pick and at the
place, would cut into what stands taller than the hand's underside there, then by how far off
the object's centre it holds, then by how near the wrist stays to the middle of its range.

Geometry only (metres, radians, table frame); the simulation measures the obstacles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from setitup import geometry

#: The hand's footprint (m) in its own frame: x across the fingers, y along their closing.
PALM = (0.072, 0.212)
#: The palm's underside above the grasp point (m).
PALM_ABOVE = 0.035
#: One finger's footprint (m) and how far below the grasp point its tip reaches.
FINGER = (0.025, 0.02)
FINGERTIP = 0.011
#: Kept between the hand and what stands beside it (m).
HAND_MARGIN = 0.005
#: Closed fingertips resting on an object stay this far inside its footprint (m).
TOP_INSET = 0.02
#: How far the wrist (joint 7, limits +-2.97 rad) is asked to turn from its middle.
WRIST_RANGE = 2.9
#: The Panda's fingers open to 2 x 4 cm; they open this much wider than what they pinch
#: (both sides together): fully open they sweep 2 cm beyond it and push its neighbours.
FINGER_OPENING = 0.08
FINGER_SLACK = 0.012
#: Thinner than this (m) an object lying flat cannot be pinched from above.
MIN_PINCH_HEIGHT = 0.01
#: A pinchable object held from above instead ranks as if the hand cut this deep (m).
ASSIST_PENALTY = 0.005


def kind_of(size: tuple[float, float], height: float) -> str:
    """``fingers`` where the hand can pinch the object across a side, ``assisted`` where it
    is wider than the opening every way or too flat (plates, trays, laptops, napkins): those
    are held once the closed fingertips touch their top, as a suction cup would."""
    return "fingers" if _pinchable(size, height) else "assisted"


def _pinchable(size: tuple[float, float], height: float) -> list[int]:
    """The object's local axes (0: x, 1: y) the fingers can close along."""
    if height < MIN_PINCH_HEIGHT:
        return []
    # The fingers must open FINGER_SLACK wider than the object to let go of it: a 7 cm
    # perfume bottle in the 8 cm hand stays wedged between the pads and rises with them.
    return [i for i in (0, 1) if size[i] + FINGER_SLACK <= FINGER_OPENING]


@dataclass(frozen=True)
class Obstacle:
    """Another object as the hand sees it: footprint ``size`` (m) at ``pose`` (x, y in m,
    theta) and the height of its top (m)."""

    size: tuple[float, float]
    pose: tuple[float, float, float]
    top: float


@dataclass(frozen=True)
class Grasp:
    """Hold at ``offset`` (m, in the object's own frame) with the hand's yaw ``yaw`` at the
    pick, turned by ``turn`` on the way (both unwrapped: the way round the wrist will go)."""

    kind: str
    offset: tuple[float, float]
    yaw: float
    turn: float
    #: How wide the fingers open before closing (m; 0: closed, resting on top).
    opening: float
    #: The grasp point's height above the object's base (m).
    grip: float
    #: Summed depth (m) the hand would cut into its neighbours, pick and place together.
    collision: float
    #: The farther end from the wrist's middle (rad).
    wrist: float
    #: What ranks it, lowest best: the cut (a centimetre outweighs all else), then how far off
    #: the object's centre it holds, then the wrist.
    key: float = 0.0


def grip_height(kind: str, height: float) -> float:
    """Where the grasp point sits above the object's base (m): the fingertips reach FINGERTIP
    below it, so a pinch is at mid-height (no lower than the tips clear what it stands on,
    no deeper than 3 cm), a hold from above rests the closed tips on the top."""
    if kind == "fingers":
        return max(0.5 * height, height - 0.03, FINGERTIP + 0.002)
    return height + FINGERTIP - 0.001


def holds(size: tuple[float, float], height: float, theta: float, goal_theta: float,
          pick_xy, place_xy, pick_base: float, place_base: float,
          at_pick: list[Obstacle], at_place: list[Obstacle]) -> list[Grasp]:
    """Every way to hold an object with footprint ``size`` and ``height`` (m) at ``theta``
    to be placed at ``goal_theta``, with the depth the hand would cut into its neighbours;
    ``*_base`` are the heights it stands on at the pick and at the place, the obstacles what
    else stands there. The yaw is not yet turned to suit the wrist (``ranked`` does that).

    A pinch where the object can be pinched (``kind_of``); a hold from above otherwise, and
    also as the fallback for a pinchable object wedged among tall neighbours, where the hand
    turned to any angle fits and across the object's sides it does not (a mouse at 45 degrees
    to the monitor beside it). That fallback ranks as if it cut ``ASSIST_PENALTY`` metres."""
    turn0 = math.remainder(goal_theta - theta, 2 * math.pi)
    pinch = kind_of(size, height) == "fingers"
    cands = list(_candidates(size, theta, pinch))
    offsets = np.array([c[2] for c in cands], float)
    yaws = np.array([c[1] for c in cands], float)
    openings = np.array([c[3] for c in cands], float)
    grips = np.array([grip_height(c[0], height) for c in cands], float)
    pick = np.asarray(pick_xy, float) + offsets @ geometry.rotation(theta).T
    place = np.asarray(place_xy, float) + offsets @ geometry.rotation(goal_theta).T
    hit = (_cuts(pick, yaws, pick_base + grips, openings, at_pick)
           + _cuts(place, yaws + turn0, place_base + grips, openings, at_place))
    out = []
    for (kind, yaw0, offset, opening), grip, cut in zip(cands, grips, hit, strict=True):
        key = (100 * float(cut) + 0.5 * float(np.hypot(*offset))
               + (100 * ASSIST_PENALTY if pinch and kind == "assisted" else 0.0))
        out.append(Grasp(kind=kind, offset=(float(offset[0]), float(offset[1])), yaw=yaw0,
                         turn=turn0, opening=opening, grip=float(grip), collision=float(cut),
                         wrist=0.0, key=key))
    return out


def ranked(options: list[Grasp], neutral_pick: float, neutral_place: float) -> list[Grasp]:
    """``holds`` best first, each turned the way (of the hand's half turns and the object's
    full ones) that keeps the wrist nearest the middle of its range, ``neutral_*`` being the
    hand yaw with the wrist in the middle at the pick and at the place."""
    out = []
    for g in options:
        wrist, yaw, turn = min(
            (max(abs(g.yaw + j * math.pi - neutral_pick),
                 abs(g.yaw + j * math.pi + g.turn + w * 2 * math.pi - neutral_place)),
             g.yaw + j * math.pi, g.turn + w * 2 * math.pi)
            for j in range(-3, 4) for w in (-1, 0, 1))
        key = g.key + 0.01 * wrist + (1e3 if wrist > WRIST_RANGE else 0.0)
        out.append(replace(g, yaw=yaw, turn=turn, wrist=wrist, key=key))
    return sorted(out, key=lambda g: g.key)


def _candidates(size: tuple[float, float], theta: float, pinch: bool):
    """``(kind, hand yaw, offset, opening)``. The fingers close across any side they can
    pinch (the hand's y axis along the object's y when its yaw is the object's theta) and may
    slide along the other; a hold from above may turn any sixteenth of a turn and sit
    anywhere on top, the fingers closed."""
    if pinch:
        for axis in _pinchable(size, 1.0):
            yaw = theta if axis == 1 else theta + math.pi / 2
            opening = min(FINGER_OPENING, size[axis] + FINGER_SLACK)
            free = max(0.0, size[1 - axis] / 2 - FINGER[0] / 2 - 0.005)
            for s in np.linspace(-free, free, 7) if free > 0.005 else [0.0]:
                yield "fingers", yaw, ((s, 0.0) if axis == 1 else (0.0, s)), opening
    ax = max(0.0, size[0] / 2 - TOP_INSET)
    ay = max(0.0, size[1] / 2 - TOP_INSET)
    for m in range(8):
        for sx in sorted({-ax, 0.0, ax}):
            for sy in sorted({-ay, 0.0, ay}):
                yield "assisted", theta + m * math.pi / 8, (sx, sy), 0.0


def _cuts(xy: np.ndarray, yaw: np.ndarray, z: np.ndarray, opening: np.ndarray,
          obstacles: list[Obstacle]) -> np.ndarray:
    """``(C,)``: how deep (m, summed) the hand cuts into the obstacles taller than its parts'
    undersides, for each of C hand poses: grasp point at ``xy`` ``(C, 2)`` and height ``z``,
    turned by ``yaw``, the fingers open to ``opening``."""
    if not obstacles or not len(xy):
        return np.zeros(len(xy))
    sizes = np.array([o.size for o in obstacles], float)[None]
    poses = np.array([o.pose for o in obstacles], float)[None]
    tops = np.array([o.top for o in obstacles], float)[None]
    c, s = np.cos(yaw), np.sin(yaw)
    half = opening / 2 + FINGER[1] / 2
    total = np.zeros(len(xy))
    for part, side, bottom in ((PALM, 0.0, z + PALM_ABOVE), (FINGER, -1.0, z - FINGERTIP),
                               (FINGER, 1.0, z - FINGERTIP)):
        # The part's centre: along the hand's y axis (rotated) by side * half.
        centre = xy + np.stack([-s, c], -1) * (side * half)[:, None]
        pose = np.concatenate([centre, yaw[:, None]], -1)[:, None]
        depth, _ = geometry.separation(np.array(part)[None, None], pose, sizes, poses)
        cut = np.maximum(depth + HAND_MARGIN, 0.0) * (tops > bottom[:, None])
        total += cut.sum(1)
    return total
