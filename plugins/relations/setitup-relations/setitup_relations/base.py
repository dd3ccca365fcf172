"""The built-in relations' thresholds. The generator helpers they use are the public ones in
``setitup.plugin`` (``setitup.generation``), the same a third-party relation imports.

Thresholds are the SetItUp authors' values on their 3 x 2 table. On another table, thresholds
along x scale with ``length / 3`` and those along y with ``depth / 2`` (``Frame.sx``/``sy``);
angle and ratio thresholds do not scale.
"""

from __future__ import annotations

ALIGN_TOL = 0.1  # bottoms / centroids count as aligned within this distance
ANGLE_TOL = 0.1  # radians: aligned objects share their orientation within this
CLOSE_GAP = 0.2  # left_of / right_of: largest gap between the facing sides; the authors'
# layouts' widest is 0.18 (95% of their neighbours are within 0.15), so "immediately" means 0.2
SNUG_GAP = 0.08  # left_of and its kin prefer (not require) a gap within this: of the pairs
# the planners put beside each other, the authors' layouts leave a median gap of 0.055 (75% of
# them within 0.09), where the gap alone, anywhere up to CLOSE_GAP, came out at 0.13
Y_OVERLAP = 0.6  # left_of / right_of: least y-overlap, as a share of the smaller y extent
CENTER_TOL = 0.15  # centered / centered_table: largest centroid distance
NEAR_EDGE = 0.2  # near_*_edge: largest distance from the bounding box to the edge
SYMMETRY_TOL = 0.1  # symmetry relations: largest mismatch of a mirrored centroid, per axis
SPACING_TOL = 0.1  # lines and grids: largest spread of the centroid pitches
STACK_TOL = 0.02  # on_top_of: how far the upper box may overhang the lower one (a stack of
#                   equal magazines is never exactly aligned)
