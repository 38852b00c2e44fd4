"""The mathematics of bspline-editor: pure numpy, no Qt.

Knot vectors (:mod:`.knots`), basis functions by the page's Algorithm 3 and the
book's Algorithm 4 (:mod:`.basis`), the curve value (:mod:`.curve`) and the
span-by-span samplers the editor draws from (:mod:`.sampling` with a fixed count per
span, :mod:`.lod_sampling` with a count per span chosen by the views), shape-preserving
editing (:mod:`.operations`), curvature (:mod:`.differential`) and the constructions
of the matrix form (:mod:`.construction`: :mod:`.de_boor`, :mod:`.blossom`,
:mod:`.bezier`, :mod:`.corner_cutting`).
"""

from .basis import basis, basis_factors, basis_matrix
from .curve import Curve
from .knots import clamped_uniform_knots, find_spans, multiplicities, periodic_uniform_knots
from .sampling import SpanSampler
from .operations import add_point, can_elevate_degree, delete_point, elevate_degree, insert_knot, remove_knot
from .de_boor import DeBoorConstruction, de_boor, de_boor_construction
from .blossom import BlossomLabels, blossom, blossom_arguments, format_blossom
from .bezier import BezierPieces, bezier_pieces, bezier_segments
from .corner_cutting import CornerCutting, corner_cutting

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
]
