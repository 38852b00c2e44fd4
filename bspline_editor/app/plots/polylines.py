"""Our own line item: thin cosmetic polylines, one ``QPainterPath`` per pen.

pyqtgraph's ``PlotCurveItem`` does a lot per ``setData`` (finite checks,
bounds, and a stroked mouse shape that its scene rebuilds for every hover test
after the data changed). The editor's lines change under the mouse at every
move and are never clicked, so this item only keeps a path per pen, the
bounds, and an empty shape (the scene's hover search skips it). Twelve
``PlotCurveItem``s for the basis plot cost about as much Python per repaint as
drawing the lines; one item with one path per colour halves that. Lines that
a change leaves as they are (the basis functions during a point drag) are
blitted from the device cache the view turns on (:meth:`.PlotView._cache_still`).

All pens should be cosmetic and 1 px wide (:func:`.palette.cosmetic_pen`):
wider pens are many times slower in Qt's raster painter.

A line broken into a few pieces (a colour of the basis plot, a chunk of the
curve) becomes a path of one polygon per piece (:func:`polyline_path`), about
five times faster than pyqtgraph's ``arrayToQPath`` with a connect array, which
packs every point into a big-endian stream that Qt then reads back.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtGui

from .bounds import PaddedBounds
from .pg_compat import polygon_buffer

__all__ = ["Polylines", "piece_bounds", "polyline_path"]

#: Up to one piece per this many points a path is built piece by piece (a few
#: microseconds a piece); more pieces go through pyqtgraph's stream (0.15 us a point).
POINTS_PER_PIECE = 25


def piece_bounds(connect: np.ndarray) -> list[tuple[int, int]] | None:
    """``(lo, hi)`` of every piece of at least two points that ``connect`` breaks a line into, or ``None``
    when the line is one piece or has too many pieces to build it piece by piece (see :func:`polyline_path`)."""
    n = len(connect)
    starts = np.flatnonzero(~connect[:-1]) + 1
    if len(starts) == 0 or len(starts) * POINTS_PER_PIECE > n:
        return None
    bounds = np.concatenate(([0], starts, [n])).tolist()
    return [(lo, hi) for lo, hi in zip(bounds[:-1], bounds[1:]) if hi - lo >= 2]


def polyline_path(x: np.ndarray, y: np.ndarray, connect: np.ndarray | None = None) -> QtGui.QPainterPath:
    """The path through ``(x[i], y[i])`` with ``connect[i]`` joining point ``i`` to ``i + 1`` (``None``: all),
    drawn as ``pg.arrayToQPath(x, y, connect)`` draws it (a lone point draws nothing)."""
    n = len(x)
    if connect is None or n < 2:
        return pg.arrayToQPath(x, y, "all")
    pieces = piece_bounds(connect)
    if pieces is None or not (np.isfinite(x).all() and np.isfinite(y).all()):
        return pg.arrayToQPath(x, y, "all" if connect[:-1].all() else connect)
    path = QtGui.QPainterPath()
    path.reserve(n)
    piece, points = polygon_buffer(max(hi - lo for lo, hi in pieces))  # resizing within the capacity keeps the buffer
    for lo, hi in pieces:
        m = hi - lo
        piece.resize(m)
        points[:m, 0] = x[lo:hi]
        points[:m, 1] = y[lo:hi]
        path.addPolygon(piece)
    return path


class _Pieces:
    """The pieces of one line as its connect array breaks it, with a polygon buffer per piece.

    A view that redraws the same layout (the basis plot during a drag: the values
    change, the pieces stay) hands the same connect array again; the pieces are
    then built with one copy into each piece's own buffer, not found, sized and
    copied coordinate by coordinate again.
    """

    def __init__(self, connect: np.ndarray, bounds: list[tuple[int, int]]):
        self.connect = connect.copy()
        self.bounds = bounds
        self.buffers = [polygon_buffer(hi - lo) for lo, hi in bounds]

    def matches(self, connect: np.ndarray) -> bool:
        return len(connect) == len(self.connect) and np.array_equal(connect, self.connect)

    def path(self, x: np.ndarray, y: np.ndarray, xy: np.ndarray | None = None) -> QtGui.QPainterPath:
        """The path through ``(x, y)`` (``xy``: the same points as one ``(m, 2)`` array, if the caller has it)."""
        if xy is None:
            xy = np.empty((len(x), 2))
            xy[:, 0] = x
            xy[:, 1] = y
        path = QtGui.QPainterPath()
        path.reserve(len(x))
        for (lo, hi), (polygon, points) in zip(self.bounds, self.buffers):
            points[:] = xy[lo:hi]
            path.addPolygon(polygon)  # the path copies the points: the buffer is free again
        return path


class Polylines(PaddedBounds):
    """``len(pens)`` polylines, each broken into pieces by a connect array, drawn with their own pens."""

    def __init__(self, pens, antialias: bool = True):
        super().__init__()
        self.pens = list(pens)
        self._data = [(np.zeros(0), np.zeros(0))] * len(self.pens)
        self._connect = [None] * len(self.pens)
        self._paths = [QtGui.QPainterPath() for _ in self.pens]
        self._bounds = [None] * len(self.pens)
        self._pieces: list[_Pieces | None] = [None] * len(self.pens)
        self.antialias = bool(antialias)

    # -- data ---------------------------------------------------------------
    def set_line(self, k: int, x, y, connect=None) -> None:
        """Set the points of line ``k``; ``connect[i]`` joins point ``i`` to ``i + 1`` (default: all joined).

        Call :meth:`finish` after the lines of one update (bounds and one repaint).
        """
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        self._data[k] = (x, y)
        self._connect[k] = None if connect is None else np.asarray(connect, dtype=bool)
        if len(x) == 0:
            self._paths[k] = QtGui.QPainterPath()
            self._bounds[k] = None
            return
        self._paths[k] = self._path(k, x, y, self._connect[k])
        self._bounds[k] = (float(x.min()), float(x.max()), float(y.min()), float(y.max()))

    def set_lines(self, lines, x, y, starts, connects) -> None:
        """:meth:`set_line` for each line ``k`` of ``lines``: points ``starts[k] .. starts[k+1]-1`` of ``x, y``,
        joined as ``connects[k]`` says. One finiteness check and one pass for the bounds of all of them
        (the basis plot sets its twelve colours so at every move of a drag). Call :meth:`finish` after."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if not (np.isfinite(x).all() and np.isfinite(y).all()):
            for k in lines:
                self.set_line(k, x[starts[k] : starts[k + 1]], y[starts[k] : starts[k + 1]], connects[k])
            return
        heads = [a for a, b in zip(starts[:-1], starts[1:]) if b > a]  # the lines' points are back to back
        if heads:
            bx, by = x[: starts[-1]], y[: starts[-1]]
            low_x, high_x = np.minimum.reduceat(bx, heads).tolist(), np.maximum.reduceat(bx, heads).tolist()
            low_y, high_y = np.minimum.reduceat(by, heads).tolist(), np.maximum.reduceat(by, heads).tolist()
            box = dict(zip(heads, zip(low_x, high_x, low_y, high_y)))
        xy = np.empty((len(x), 2))
        xy[:, 0] = x
        xy[:, 1] = y
        for k in lines:
            a, b = starts[k], starts[k + 1]
            xs, ys = x[a:b], y[a:b]
            connect = None if connects[k] is None else np.asarray(connects[k], dtype=bool)
            self._data[k], self._connect[k] = (xs, ys), connect
            if b == a:
                self._paths[k], self._bounds[k] = QtGui.QPainterPath(), None
                continue
            self._paths[k] = self._path(k, xs, ys, connect, xy[a:b])
            self._bounds[k] = box[a]

    def _path(self, k: int, x: np.ndarray, y: np.ndarray, connect: np.ndarray | None, xy=None) -> QtGui.QPainterPath:
        """Line ``k``'s path, from its kept pieces when the connect array is the one of the last call
        (``xy``: the points as one ``(m, 2)`` array, known to be finite)."""
        kept = self._pieces[k]
        if connect is None or len(x) < 2 or not (xy is not None or (np.isfinite(x).all() and np.isfinite(y).all())):
            return polyline_path(x, y, connect)
        if kept is None or not kept.matches(connect):
            bounds = piece_bounds(connect)
            if bounds is None:
                self._pieces[k] = None
                return polyline_path(x, y, connect)
            kept = self._pieces[k] = _Pieces(connect, bounds)
        return kept.path(x, y, xy)

    def set_data(self, x, y, connect=None) -> None:
        """One-line items: set line 0 and finish."""
        self.set_line(0, x, y, connect)
        self.finish()

    def set_pens(self, pens) -> None:
        """Use ``pens`` (one line each); lines beyond the old count start empty."""
        pens = list(pens)
        extra = len(pens) - len(self.pens)
        if extra > 0:
            self._data += [(np.zeros(0), np.zeros(0))] * extra
            self._connect += [None] * extra
            self._paths += [QtGui.QPainterPath() for _ in range(extra)]
            self._bounds += [None] * extra
            self._pieces += [None] * extra
        elif extra < 0:
            del self._data[len(pens) :], self._connect[len(pens) :], self._paths[len(pens) :], self._bounds[len(pens) :]
            del self._pieces[len(pens) :]
        self.pens = pens
        self.finish()

    def finish(self) -> None:
        """New bounds if they changed, and one repaint."""
        boxes = [b for b in self._bounds if b is not None]
        if boxes:
            b = np.array(boxes)
            self.set_box((float(b[:, 0].min()), float(b[:, 1].max()), float(b[:, 2].min()), float(b[:, 3].max())))
        else:
            self.set_box(None)
        self.update()

    def line(self, k: int = 0):
        """``(x, y)`` of line ``k`` as last set (for tests and other items)."""
        return self._data[k]

    def connections(self, k: int = 0) -> np.ndarray:
        """Which points of line ``k`` join the next (all of them unless a connect array was given)."""
        x = self._data[k][0]
        return np.ones(len(x), dtype=bool) if self._connect[k] is None else self._connect[k]

    @property
    def point_count(self) -> int:
        """How many points all lines have together."""
        return int(sum(len(x) for x, _ in self._data))

    def getData(self):
        """``(x, y)`` of line 0, as pyqtgraph's line items have it."""
        return self._data[0]

    # -- QGraphicsItem ------------------------------------------------------
    def shape(self) -> QtGui.QPainterPath:
        return QtGui.QPainterPath()  # never under the mouse: hover and click searches skip it

    def paint(self, painter, option, widget=None):
        painter.setRenderHint(QtGui.QPainter.RenderHint.Antialiasing, self.antialias)
        for path, pen in zip(self._paths, self.pens):
            if not path.isEmpty():
                painter.setPen(pen)
                painter.drawPath(path)


class ChunkedLine(Polylines):
    """One long polyline kept as paths of :data:`CHUNK` samples each, so that a change of a few
    samples (a dragged point reaches ``d + 1`` spans) rebuilds one or two short paths, not all of it.

    :meth:`set_data` takes the whole line; :meth:`samples_changed` tells it which
    samples of the same arrays changed since. ``getData`` and ``line(0)`` give the
    whole line, as for a one-line :class:`Polylines`.
    """

    CHUNK = 1024

    def __init__(self, pen, antialias: bool = True):
        super().__init__([], antialias)
        self.pen = pen
        self._x = self._y = np.zeros(0)
        self._joined = None

    def set_data(self, x, y, connect=None) -> None:
        self._x = np.asarray(x, dtype=float)
        self._y = np.asarray(y, dtype=float)
        self._joined = None if connect is None else np.asarray(connect, dtype=bool)
        chunks = max(1, -(-len(self._x) // self.CHUNK))
        if len(self.pens) != chunks:
            self.set_pens([self.pen] * chunks)
        for k in range(chunks):
            self._set_chunk(k)
        self.finish()

    def samples_changed(self, lo: int, hi: int) -> None:
        """Samples ``lo .. hi-1`` of the arrays given to :meth:`set_data` have new values: rebuild their chunks."""
        if hi <= lo:
            return
        first = max(0, (lo - 1) // self.CHUNK)  # a chunk also holds the first sample of the next one
        for k in range(first, min(len(self.pens), (hi - 1) // self.CHUNK + 1)):
            self._set_chunk(k)
        self.finish()

    def _set_chunk(self, k: int) -> None:
        lo, hi = k * self.CHUNK, min(len(self._x), (k + 1) * self.CHUNK + 1)
        connect = None
        if self._joined is not None:
            connect = self._joined[lo:hi].copy()
            if len(connect):
                connect[-1] = False
        self.set_line(k, self._x[lo:hi], self._y[lo:hi], connect)

    def line(self, k: int = 0):
        return self._x, self._y

    def getData(self):
        return self._x, self._y

    def connections(self, k: int = 0) -> np.ndarray:
        return np.ones(len(self._x), dtype=bool) if self._joined is None else self._joined
