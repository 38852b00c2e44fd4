"""The mathematics of bspline-editor: pure numpy, no Qt.

Knot vectors (:mod:`.knots`), basis functions by the page's Algorithm 3 and the
book's Algorithm 4 (:mod:`.basis`), the curve value (:mod:`.curve`) and the
span-by-span samplers the editor draws from (:mod:`.sampling` with a fixed count per
span, :mod:`.lod_sampling` with a count per span chosen by the views), shape-preserving
editing (:mod:`.operations`) and curvature (:mod:`.differential`).
"""

from .basis import basis, basis_factors, basis_matrix
from .curve import Curve
from .knots import clamped_uniform_knots, find_spans, multiplicities, periodic_uniform_knots
from .sampling import SpanSampler
from .operations import add_point, can_elevate_degree, delete_point, elevate_degree, insert_knot, remove_knot
from .construction import (
    BezierPieces,
    BlossomLabels,
    CornerCutting,
    DeBoorConstruction,
    bezier_pieces,
    bezier_segments,
    blossom,
    blossom_arguments,
    corner_cutting,
    de_boor,
    de_boor_construction,
    format_blossom,
)
from .fitting import Fit, approximate, interpolate, interpolation
from .parametrization import greville, parameters

__all__ = [
    "BezierPieces",
    "BlossomLabels",
    "CornerCutting",
    "DeBoorConstruction",
    "bezier_pieces",
    "bezier_segments",
    "blossom",
    "blossom_arguments",
    "corner_cutting",
    "de_boor",
    "de_boor_construction",
    "format_blossom",
    "Curve",
    "SpanSampler",
    "add_point",
    "can_elevate_degree",
    "delete_point",
    "elevate_degree",
    "insert_knot",
    "remove_knot",
    "basis",
    "basis_factors",
    "basis_matrix",
    "clamped_uniform_knots",
    "find_spans",
    "multiplicities",
    "periodic_uniform_knots",
    "Fit",
    "approximate",
    "interpolate",
    "interpolation",
    "greville",
    "parameters",
]
