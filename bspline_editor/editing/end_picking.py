"""Which curve end a click picks (no Qt): the end of a visible open curve nearest a point of the curve
plot, within a few pixels of it.

An open curve has two ends, ``C(t_d)`` ("start") and ``C(t_N)`` ("end"), the points at the ends of its
domain; a closed curve has none and a hidden curve is not on the screen, so neither offers an end.
Distances are measured on the screen: ``pixel = (data units per pixel in x, in y)``, as the plot's view
box gives them, so "within :data:`PICK_PX` pixels" means the same at any zoom and with unequal axis
scales. The ends are worked out once for a drawing (:func:`curve_ends`: a clamped curve's ends are its
first and last control points, as the joins' labels take them; others are evaluated) and then every
mouse move is one vectorised distance over all of them (:func:`nearest_end`).

Ends that lie on each other (two curves already joined) are equally near every point; of ends within
:data:`TIE_PX` of the nearest distance the first in the order asked for wins, so a caller that lists
the other curves before the active one picks the other curve's end there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..drawing import Drawing
from .join_finding import _ends_of

__all__ = ["CurveEnds", "PICK_PX", "TIE_PX", "curve_ends", "end_near", "nearest_end"]

#: A click (or the mouse) this many pixels from a curve's end is on it.
PICK_PX = 8.0
#: Ends whose distances differ by less than this many pixels are equally near (the first listed wins).
TIE_PX = 0.5


@dataclass(frozen=True)
class CurveEnds:
    """The ends that can be picked: ``points`` (m, 2) and, for each, ``labels[k] = (curve index, "start" / "end")``."""

    points: np.ndarray
    labels: tuple[tuple[int, str], ...]

    def point(self, label: tuple[int, str]) -> np.ndarray | None:
        """The point of the end ``label``, or ``None`` if it is not one of these ends."""
        try:
            return self.points[self.labels.index(tuple(label))]
        except ValueError:
            return None


def curve_ends(drawing: Drawing, curves=None) -> CurveEnds:
    """The ends of the visible open curves of ``drawing`` whose indices are in ``curves`` (all when ``None``),
    in the order of ``curves``, each curve's start before its end."""
    order = range(len(drawing.curves)) if curves is None else curves
    points, labels = [], []
    for i in order:
        entry = drawing.curves[int(i)]
        if not entry.visible or entry.curve.closed:
            continue
        points.append(_ends_of(entry.curve).points)
        labels += [(int(i), "start"), (int(i), "end")]
    xy = np.concatenate(points).astype(float, copy=False) if points else np.empty((0, 2))
    return CurveEnds(xy, tuple(labels))


def nearest_end(ends: CurveEnds, xy, pixel, radius_px: float = PICK_PX) -> tuple[int, str] | None:
    """The end of ``ends`` nearest the point ``xy`` (data units) on the screen, if it lies within ``radius_px``
    pixels (``pixel``: data units per pixel in x and y), else ``None``; ties (within :data:`TIE_PX`) go to
    the first listed. ``None`` too for a point or pixel size that is not finite and positive."""
    q = np.asarray(xy, dtype=float).reshape(-1)
    s = np.asarray(pixel, dtype=float).reshape(-1)
    if q.size != 2 or s.size != 2 or not (np.isfinite(q).all() and np.isfinite(s).all() and (s > 0).all()):
        return None
    if not len(ends.labels):
        return None
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.hypot(*((ends.points - q) / s).T)
    d = np.where(np.isfinite(d), d, np.inf)
    best = float(d.min())
    if not best <= radius_px:
        return None
    return ends.labels[int(np.flatnonzero(d <= best + TIE_PX)[0])]


def end_near(drawing: Drawing, xy, pixel, radius_px: float = PICK_PX, curves=None) -> tuple[int, str] | None:
    """``(curve index, "start" / "end")`` of the end of a visible open curve of ``drawing`` (of those in
    ``curves``, in that order of preference) within ``radius_px`` pixels of ``xy``, the nearest; else ``None``."""
    return nearest_end(curve_ends(drawing, curves), xy, pixel, radius_px)
