"""The basis plot of a blending spline: the ERBS basis functions ``B_k(t)`` of its knots.

``B_k`` belongs to domain knot ``t_k``: it rises as ``B(w)`` over ``[t_{k-1}, t_k]`` and falls as
``1 - B(w)`` over ``[t_k, t_{k+1}]`` (``w`` the span's local parameter), zero elsewhere: each is
non-zero on two spans only, and on every span the two that are there sum to 1 (Dechevsky,
Lakså & Bang, "Expo-rational B-splines", 2006). The blend is ``c(t) = sum_k B_k(t) c_k(t)``.
An open curve's first and last function have one span (the outer knots repeat the ends);
a closed curve's wrap round.

While the active curve is a blending spline, the basis view's B-spline functions and knot
dots (of the approximation) are hidden and this layer draws ``B_k`` in the colour of local
curve ``k`` (:mod:`.erbs_view`), with the domain knots as red dots on the t axis.

A knot dot is dragged along the t axis (an :class:`~bspline_editor.editing.erbs_drag.ErbsKnotDrag`):
the knot stays between its neighbours, the neighbouring local curves are re-mapped affinely onto
their new intervals (:mod:`~bspline_editor.editing.erbs_moves`), the functions, the blend and
the local curves follow at every move; one undo step, Esc puts it back. The first and last
knot, the ends of the domain, do not move.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from ...colours import BASIS_COLOURS
from ...core import erbs_basis
from ...document import Change
from ...editing.erbs_drag import ErbsKnotDrag
from .markers import Markers
from .palette import ANTIALIAS_LIMIT, KNOT_RED, cosmetic_pen
from .plot_view import cache_still
from .polylines import Polylines

__all__ = ["ErbsBasisView", "basis_lines", "draw_in_colours"]

#: Samples of ``B`` per span.
SAMPLES = 64


def basis_lines(erbs, samples: int = SAMPLES) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``t`` ``(S, P)`` and the rising ``B`` and falling ``1 - B`` on every span ``s`` (``[t_{s+1}, t_{s+2}]``):
    the rising part belongs to the function of the span's right knot, the falling to its left knot's."""
    k = erbs.domain_knots
    w = np.linspace(0.0, 1.0, samples)
    B = erbs_basis(w, 0, *erbs.parameters.values())[0]
    t = k[:-1, None] + w[None, :] * np.diff(k)[:, None]
    t[:, -1] = k[1:]
    rising = np.broadcast_to(B, t.shape)
    return t, rising, 1.0 - rising


def draw_in_colours(polylines: Polylines, lines: list[tuple[np.ndarray, np.ndarray]]) -> None:
    """Draw function ``k``'s line ``lines[k] = (t, y)`` with pen ``k % len(BASIS_COLOURS)`` of ``polylines``."""
    groups: list[list] = [[] for _ in BASIS_COLOURS]
    for k, line in enumerate(lines):
        groups[k % len(BASIS_COLOURS)].append(line)
    for g, mine in enumerate(groups):
        if not mine:
            polylines.set_line(g, [], [])
            continue
        x = np.concatenate([t for t, _ in mine])
        y = np.concatenate([v for _, v in mine])
        connect = np.ones(len(x), dtype=bool)
        connect[np.cumsum([len(t) for t, _ in mine]) - 1] = False
        polylines.set_line(g, x, y, connect)
    polylines.antialias = sum(len(t) for t, _ in lines) <= 2 * ANTIALIAS_LIMIT  # all colours together, as the B-spline basis
    polylines.finish()


class ErbsBasisView(QtCore.QObject):
    """The ERBS basis layer of ``basis_view`` (a :class:`BasisView`) on ``document``."""

    def __init__(self, document, basis_view, parent=None, status_bar=None):
        super().__init__(parent)
        self.document = document
        self.view = basis_view
        self.status_bar = status_bar
        self.gesture = None
        self.drawn = None  #: the ErbsCurve whose functions are drawn, or None
        self.curves = Polylines([cosmetic_pen(c) for c in BASIS_COLOURS])
        self.knot_dots = Markers("o", 9, brush=KNOT_RED, draggable=True, horizontal_only=True)
        self.knot_dots.dragStarted.connect(self._drag_started)
        self.knot_dots.dragMoved.connect(self._drag_moved)
        self.knot_dots.dragFinished.connect(self._drag_finished)
        for z, item in ((5, self.curves), (11, self.knot_dots)):
            item.setZValue(z)
            item.hide()
            basis_view.add_item(item)
        basis_view.view_box.sigRangeChanged.connect(self._view_changed)
        basis_view.view_box.sigResized.connect(self._view_changed)
        self._follow(document.drawing)
        document.subscribe(self._on_change)

    @property
    def shown(self) -> bool:
        return self.curves.isVisible()

    def functions(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """``(t, B_k(t))`` of every domain function ``k`` in order, each over its (one or) two spans."""
        erbs = self.drawn
        t, up, down = basis_lines(erbs)
        spans = len(t)
        count = spans if erbs.closed else spans + 1
        out = []
        for k in range(count):  # a loop over functions, each one array of samples
            left = (k - 1) % spans if erbs.closed else k - 1
            parts_t, parts_y = [], []
            if 0 <= left < spans:
                shift = -erbs.period if erbs.closed and k == 0 else 0.0
                parts_t.append(t[left] + shift)
                parts_y.append(up[left])
            if k < spans:
                parts_t.append(t[k])
                parts_y.append(down[k])
            out.append((np.concatenate(parts_t), np.concatenate(parts_y)))
        return out

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind != "saved":
            self._follow(change.drawing)

    def _follow(self, drawing) -> None:
        erbs = drawing.entry.erbs
        bspline_items = (self.view.curves, self.view.knot_dots)
        if erbs is None:
            if self.shown:
                for item in bspline_items:
                    item.show()
                for item in (self.curves, self.knot_dots):
                    item.hide()
                self.view.show_own_title()
            self.drawn = None
            return
        still = self.drawn is not None and (
            erbs is self.drawn or (np.array_equal(erbs.knots, self.drawn.knots) and erbs.parameters == self.drawn.parameters)
        )
        # unchanged functions and knot dots (a local-point or local-curve drag) are blitted from their device
        # cache, as the B-spline basis during a point drag; a change that reaches them draws them directly
        cache_still((self.curves, self.knot_dots), still)
        if not still:
            self.drawn = erbs
            self._draw()
        self.drawn = erbs
        if not self.shown:
            for item in bspline_items:
                item.hide()
            for item in (self.curves, self.knot_dots):
                item.show()
        self.view.show_title("ERBS basis B<sub>k</sub>(t): B(&omega;) up, 1 &minus; B(&omega;) down, two spans each")

    def _view_changed(self, *args) -> None:
        cache_still((self.curves, self.knot_dots), False)  # a cache would be rendered anew at every step of a zoom

    def _draw(self) -> None:
        draw_in_colours(self.curves, self.functions())
        knots = self.drawn.domain_knots
        self.knot_dots.set_positions(knots, np.zeros(len(knots)))
        pickable = np.ones(len(knots), dtype=bool)
        pickable[[0, -1]] = False  # the ends of the domain stay
        self.knot_dots.pickable = pickable

    def knot_scene_position(self, k: int) -> QtCore.QPointF:
        """Where domain knot ``k`` is drawn, in scene coordinates (for tests and scripts)."""
        return self.knot_dots.scene_position(k)

    # -- mouse -> gesture -----------------------------------------------------
    def _drag_started(self, k: int, x: float, y: float) -> None:
        try:
            self.gesture = ErbsKnotDrag(self.document, k, x)
        except ValueError as exc:
            self.gesture = None
            if self.status_bar is not None:
                self.status_bar.showMessage(str(exc), 8000)

    def _drag_moved(self, k: int, x: float, y: float) -> None:
        gesture = self.gesture
        if gesture is not None and gesture.active:
            gesture.move(x, snap=self.view.snapping)
            if self.status_bar is not None:
                value = self.document.drawing.entry.erbs.domain_knots[gesture.k]
                text = f"Knot {gesture.k} of the blending spline at t = {value:.6g} (Esc puts it back)"
                self.status_bar.showMessage(text, 8000)

    def _drag_finished(self, k: int) -> None:
        gesture, self.gesture = self.gesture, None
        if gesture is not None:
            gesture.finish()
