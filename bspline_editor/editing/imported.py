"""What File > Import points makes of data points (no Qt): a curve through them or near them.

:class:`ImportChoice` is what the import dialog asks for; :func:`import_fit`
computes the :class:`~bspline_editor.core.Fit` the dialog shows live (its
measured ``max_error`` and ``rms_error``), and :func:`imported_drawing` the
drawing the document takes:

* ``"interpolate"``: the through-points mode on the data (the curve passes
  through every point, :func:`.through_points.refit`);
* ``"count"``: a least-squares curve of ``n_control`` control points;
* ``"tolerance"``: the least-squares curve of the fewest control points found
  whose largest error is within ``tolerance``
  (:func:`~bspline_editor.core.approximate`).

Both approximations give an ordinary curve, edited by its control points. A
closed curve closes itself: a last point equal to the first is left out
(:func:`closed_data`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import Fit, approximate, interpolation
from ..drawing import Drawing
from .through_points import refit

__all__ = ["IMPORT_METHODS", "ImportChoice", "closed_data", "import_fit", "imported_drawing"]

#: The ways to turn data points into a curve, as :attr:`ImportChoice.method` names them.
IMPORT_METHODS = ("interpolate", "count", "tolerance")


@dataclass(frozen=True)
class ImportChoice:
    """How to make a curve from imported points: ``method`` (one of :data:`IMPORT_METHODS`), the
    ``degree``, the ``parametrization``, open or ``closed``, and ``n_control`` (for ``"count"``) or
    ``tolerance`` (for ``"tolerance"``, in the data's units)."""

    method: str = "interpolate"
    degree: int = 3
    parametrization: str = "centripetal"
    closed: bool = False
    n_control: int | None = None
    tolerance: float | None = None

    def __post_init__(self):
        if self.method not in IMPORT_METHODS:
            raise ValueError(f"method must be one of {', '.join(IMPORT_METHODS)}, got {self.method!r}")


def closed_data(points, closed: bool) -> np.ndarray:
    """The points a curve of that kind is fitted to: for a closed curve without a last point that repeats the first."""
    p = np.asarray(points, dtype=float)
    if closed and len(p) > 2 and np.array_equal(p[0], p[-1]):
        return p[:-1]
    return p


def import_fit(points, choice: ImportChoice) -> Fit:
    """The fit ``choice`` asks for, its errors measured; ``ValueError`` (from the core) naming what is wrong."""
    q = closed_data(points, choice.closed)
    if choice.method == "interpolate":
        return interpolation(q, choice.degree, choice.parametrization, choice.closed)
    if choice.method == "count":
        return approximate(q, choice.n_control, choice.degree, choice.parametrization, choice.closed)
    return approximate(q, None, choice.degree, choice.parametrization, choice.closed, tolerance=choice.tolerance)


def imported_drawing(drawing: Drawing, points, choice: ImportChoice, fit: Fit | None = None) -> Drawing:
    """``drawing`` (its background kept) with the curve ``choice`` makes of ``points``.

    ``fit``, if given, is :func:`import_fit`'s result for the same arguments (the
    dialog computed it already). Interpolation gives the through-points mode on the
    data; an approximation gives an ordinary curve.
    """
    q = closed_data(points, choice.closed)
    if choice.method == "interpolate":
        return refit(drawing, q, choice.parametrization, choice.degree, choice.closed)
    fit = import_fit(points, choice) if fit is None else fit
    return drawing.with_curve(fit.curve)
