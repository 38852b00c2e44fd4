"""The mathematics layer: the parameter cursor, ``C(t)``, the derivative arrows, the
curvature comb, the linked highlight, the basis derivatives and the constructions
of the matrix form (de Boor's levels, Bézier polygons, blossom labels, corner
cutting: :mod:`.construction`) of one document, kept in step with it, and the
matrix panel beside them.

Attaching it to a window is a few lines::

    layer = MathLayer(window.document, window.basis_plot, window.curve_plot, panel)
    window.side_menu.add_group(MathControls(layer))

Per change of the document (or move of the cursor) the layer evaluates ``C``,
``C'`` and ``C''`` at ``t`` once (:func:`.at_cursor.cursor_point`) and hands the
numbers to the marker and the arrows, and computes de Boor's construction once
for the items that draw and label it; the panel gets the curve and ``t``, and for a
blending spline its ERBS curve too (it shows the blend; a drag of a local point changes only
the ERBS curve, and the panel and ``C(t)`` follow it). Hidden items are brought up to date
when they are shown again.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui

from ...core import Curve
from ...document import Change, Document
from ..plots.palette import BASIS_COLOURS, function_colours
from .at_cursor import DerivativeArrows, PointMarker, cursor_point
from .basis_derivatives import BasisDerivativeCurves
from .animation import ParameterAnimation
from .comb import CurvatureComb
from .construction import ConstructionOverlay
from .cursor import ParameterCursor
from .highlight import HoverLink, LinkedHighlight
from .panel import MathPanel

__all__ = ["MathLayer"]


class MathLayer(QtCore.QObject):
    """The parameter cursor, ``C(t)``, derivatives, curvature comb, linked highlight and basis derivatives of one document.

    Items: ``cursor``, ``highlight.basis_item`` and ``basis_derivatives`` in the
    basis plot; ``marker``, ``arrows``, ``comb``, ``highlight.curve_item`` and
    ``highlight.point_item`` in the curve plot; ``hover`` links the two by the
    mouse. ``colour_of(j)`` is the colour of basis function ``b_{d,j}`` (and of
    point ``p_{j mod n}``); by default the basis plot's colours
    (:func:`function_colours` over :data:`BASIS_COLOURS`).

    ``constructions`` (:class:`~.construction.ConstructionOverlay`) draws de Boor's
    construction at the cursor, the Bézier polygons, the blossom labels and, after
    a knot insertion, the old polygon; ``animation`` moves the cursor (``Animate t``).

    Shown at first: the cursor with ``C(t)`` and the panel, hover highlighting.
    Off at first: the derivative arrows, the comb, the basis derivatives, de Boor's
    construction, the Bézier polygons, the blossom labels.
    ``togglesChanged`` is emitted when a toggle changes (so the side menu's boxes follow code).
    """

    togglesChanged = QtCore.Signal()

    #: During a drag the panel's layout (5-40 ms) waits until the mouse rests this long.
    DRAG_SETTLE_MS = 120

    def __init__(
        self, document: Document, basis_plot, curve_plot, panel: MathPanel | None = None, colour_of=None, points_item=None
    ):
        super().__init__()
        self.document = document
        self.basis_plot = basis_plot
        self.curve_plot = curve_plot
        self.panel = panel
        self._custom_colour = colour_of
        self._curve: Curve = document.curve
        self._colour_indices = None
        self.state = None  #: the :class:`~.at_cursor.CursorPoint` last computed

        self.cursor = ParameterCursor()
        self.marker = PointMarker()
        self.arrows = DerivativeArrows()
        self.comb = CurvatureComb()
        self.highlight = LinkedHighlight(self.colour_of)
        self.basis_derivatives = BasisDerivativeCurves(self.colour_of)
        basis_box = basis_plot.getPlotItem().getViewBox()
        curve_box = curve_plot.getPlotItem().getViewBox()
        self.hover = HoverLink(self.highlight, basis_box, curve_box, points_item=points_item)
        for item in (self.cursor, self.highlight.basis_item, self.basis_derivatives):
            basis_plot.addItem(item, ignoreBounds=True)
        for item in (self.comb, self.highlight.curve_item, self.highlight.point_item, self.arrows, self.marker):
            curve_plot.addItem(item, ignoreBounds=True)
        self.constructions = ConstructionOverlay(curve_plot, document.curve)
        self.animation = ParameterAnimation(self, parent=self)
        curve_plot.destroyed.connect(self.animation.stop)  # a closed window's cursor is not moved on
        if panel is not None:
            panel.set_colour_function(self.colour_of)
            panel.levelHovered.connect(self.constructions.highlight_level)

        self.cursor_shown = True
        self.tangent_shown = False
        self.second_shown = False
        self.comb_shown = False
        self.comb_factor = 1.0
        self._comb_base_scale: float | None = None
        self.basis_derivative = 0
        self.follow_mouse = False
        self.de_boor_shown = False
        self.de_boor_level: int | None = None  #: highest level of the construction drawn (``None``: all)
        self.bezier_shown = False
        self.blossom_shown = False
        self._basis_y_range = None
        self._stale = {"comb": True, "derivatives": True}
        self.arrows.setVisible(False)
        self.comb.setVisible(False)
        self.basis_derivatives.setVisible(False)

        self.cursor.sigMoved.connect(self._t_changed)
        self.set_curve(document.curve)
        document.subscribe(self._on_change)

    # -- colours --------------------------------------------------------------
    def colour_of(self, j: int) -> QtGui.QColor:
        """The colour of basis function ``b_{d,j}`` and of control point ``p_{j mod n}``."""
        if self._custom_colour is not None:
            return QtGui.QColor(self._custom_colour(j))
        curve = self._curve
        if self._colour_indices is None:
            self._colour_indices = function_colours(curve.n, curve.degree, curve.closed)
        rgb = BASIS_COLOURS[int(self._colour_indices[j % curve.n]) % len(BASIS_COLOURS)]
        return QtGui.QColor(*rgb)

    # -- following the document -------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def t(self) -> float:
        """The cursor's parameter."""
        return self.cursor.t

    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        if change.diff.empty:
            if change.drawing is not None and change.previous_drawing is not None:
                if change.drawing.entry.erbs is not change.previous_drawing.entry.erbs:  # a local point moved
                    self._show_at(self.cursor.t, settle_ms=self.DRAG_SETTLE_MS if change.kind == "preview" else 0)
            return
        self.set_curve(change.curve, change.diff, preview=change.kind == "preview")

    def set_curve(self, curve: Curve, diff=None, preview: bool = False) -> None:
        """Bring every shown item to ``curve`` (the document does this by itself)."""
        old = self._curve
        self._curve = curve
        if (curve.n, curve.degree, curve.closed) != (old.n, old.degree, old.closed):
            self._colour_indices = None
        degree_changed = curve.degree != old.degree
        self.constructions.set_curve(curve, diff, preview)
        self.arrows.set_curve(curve)
        self.highlight.set_curve(curve)
        self._diff = diff
        self._stale = {"comb": True, "derivatives": True}
        self._refresh_hidden()
        self.cursor.set_curve(curve, emit=False)  # t is clamped into the new domain
        # during a drag (a preview) the panel's costly layout waits for the mouse to rest
        self._show_at(self.cursor.t, settle_ms=self.DRAG_SETTLE_MS if preview else 0)
        if degree_changed:
            self.togglesChanged.emit()  # the level control's range follows the degree

    def _refresh_hidden(self) -> None:
        if self.comb_shown and self._stale["comb"]:
            self.comb.set_curve(self._curve)
            self._stale["comb"] = False
        if self.basis_derivative and self._stale["derivatives"]:
            self.basis_derivatives.set_curve(self._curve, self._diff)
            self._stale["derivatives"] = False

    def _t_changed(self, t: float) -> None:
        """The cursor moved to ``t``."""
        self._show_at(t)

    def _show_at(self, t: float, settle_ms: int = 0) -> None:
        """``t`` or the curve changed: evaluate once, hand the numbers to everything shown."""
        if not self.cursor_shown:
            return
        self.state = cursor_point(self._curve, t)
        erbs = self.document.drawing.entry.erbs
        # a blending spline's own point (its B-spline is made anew only when a drag ends)
        self.marker.set_point(self.state.point if erbs is None else erbs.evaluate([t])[0])
        self.constructions.set_t(t)
        if self.tangent_shown or self.second_shown:
            self.arrows.set_state(self.state)
        if self.panel is not None:
            self.panel.set_state(self._curve, t, settle_ms=settle_ms, erbs=erbs)

    # -- toggles -------------------------------------------------------------------
    def set_t(self, t: float) -> None:
        """Move the cursor to ``t`` (and with it ``C(t)``, the arrows, the panel)."""
        self.cursor.set_t(t)

    def set_cursor_shown(self, shown: bool) -> None:
        """The cursor line, ``C(t)``, the arrows and the panel's numbers (hidden: the panel shows its hint)."""
        self.cursor_shown = bool(shown)
        self.cursor.setVisible(self.cursor_shown)
        self.marker.setVisible(self.cursor_shown)
        self._show_arrows()
        self.constructions.set_at_cursor(self.cursor_shown)
        if self.cursor_shown:
            self._t_changed(self.cursor.t)
        elif self.panel is not None:
            self.panel.clear()
        self.togglesChanged.emit()

    def set_follow_mouse(self, follow: bool) -> None:
        """Let the cursor follow the mouse over the basis plot."""
        self.follow_mouse = bool(follow)
        self.cursor.follow_mouse(self.basis_plot.getPlotItem().getViewBox() if follow else None)
        self.togglesChanged.emit()

    def set_tangent_shown(self, shown: bool) -> None:
        self.tangent_shown = bool(shown)
        self._show_arrows()
        self.togglesChanged.emit()

    def set_second_shown(self, shown: bool) -> None:
        self.second_shown = bool(shown)
        self._show_arrows()
        self.togglesChanged.emit()

    def _show_arrows(self) -> None:
        on = self.cursor_shown and (self.tangent_shown or self.second_shown)
        self.arrows.setVisible(on)
        self.arrows.set_shown(self.tangent_shown, self.second_shown)
        if on:
            self.state = cursor_point(self._curve, self.cursor.t)
            self.arrows.set_state(self.state)

    def set_comb_shown(self, shown: bool) -> None:
        self.comb_shown = bool(shown)
        self._refresh_hidden()
        if self.comb_shown and self._comb_base_scale is None:
            self._comb_base_scale = self.comb.scale
            self.comb.set_scale(self._comb_base_scale * self.comb_factor)
        self.comb.setVisible(self.comb_shown)
        self.togglesChanged.emit()

    def set_comb_factor(self, factor: float) -> None:
        """Teeth ``factor`` times as long as the scale picked when the comb was first shown."""
        factor = float(factor)
        if not (np.isfinite(factor) and factor > 0):
            raise ValueError(f"the comb scale factor must be a positive number, got {factor}")
        self.comb_factor = factor
        if self._comb_base_scale is not None:
            self.comb.set_scale(self._comb_base_scale * factor)
        self.togglesChanged.emit()

    def set_basis_derivative(self, r: int) -> None:
        """Show ``h^r b^(r)_{d,j}`` in the basis plot (``r = 1, 2``), or nothing (``r = 0``)."""
        r = int(r)
        if r < 0:
            raise ValueError(f"derivative must be 0 (off) or positive, got {r}")
        box = self.basis_plot.getPlotItem().getViewBox()
        if r and not self.basis_derivative:
            self._basis_y_range = tuple(box.viewRange()[1])
        self.basis_derivative = r
        if r:
            self.basis_derivatives.set_derivative(r)
            self._stale["derivatives"] = False
            self.basis_derivatives.set_curve(self._curve)
            reach = 1.1 * 2.0 ** (r - 1)  # uniform knots: h^r b^(r) lies in [-2^(r-1), 2^(r-1)]
            low, high = self._basis_y_range or (-0.05, 1.05)
            box.setYRange(min(low, -reach), max(high, reach), padding=0)
        elif self._basis_y_range is not None:
            box.setYRange(*self._basis_y_range, padding=0)
            self._basis_y_range = None
        self.basis_derivatives.setVisible(bool(r))
        self.togglesChanged.emit()

    def set_rational_basis(self, shown: bool) -> None:
        """The highlight and the basis derivatives follow ``R_{d,j}`` of a rational curve (``shown``) or ``b_{d,j}``."""
        rational = None if shown else False
        self.highlight.set_rational(rational)
        if self.basis_derivative:
            self.basis_derivatives.set_rational(rational)
        else:
            self.basis_derivatives.rational = rational  # drawn so when they are shown
        self.togglesChanged.emit()

    def set_hover_enabled(self, enabled: bool) -> None:
        self.hover.set_enabled(enabled)
        self.togglesChanged.emit()

    # -- the constructions of the matrix form ---------------------------------------
    def set_de_boor_shown(self, shown: bool) -> None:
        """De Boor's construction at the cursor: the points and legs of every level, one colour a level."""
        self.de_boor_shown = bool(shown)
        self.constructions.set_de_boor_shown(self.de_boor_shown)
        if self.panel is not None:
            self.panel.set_read_from_the_right(self.de_boor_shown)  # the same numbers, in the level colours
        self.togglesChanged.emit()

    def set_de_boor_level(self, level: int | None) -> None:
        """Draw the construction's levels ``0 .. level`` (``None``, or the degree or more: all)."""
        level = None if level is None else max(0, int(level))
        if level is not None and level >= self._curve.degree:
            level = None
        self.de_boor_level = level
        self.constructions.set_level(level)
        self.togglesChanged.emit()

    def set_bezier_shown(self, shown: bool) -> None:
        """Each span's Bézier control polygon."""
        self.bezier_shown = bool(shown)
        self.constructions.set_bezier_shown(self.bezier_shown)
        self.togglesChanged.emit()

    def set_blossom_shown(self, shown: bool) -> None:
        """Blossom labels ``p_j = f(t_{j+1}, .., t_{j+d})`` (and, with the construction, those of its points)."""
        self.blossom_shown = bool(shown)
        self.constructions.set_blossom_shown(self.blossom_shown)
        self.togglesChanged.emit()

    def set_animating(self, running: bool) -> None:
        """Start or stop moving the cursor through the domain (see :mod:`.animation`)."""
        self.animation.set_running(running)

    def show_corner_cutting(self, previous: Curve, t: float) -> None:
        """After a knot insertion at ``t`` into ``previous``: its polygon stays, dashed, until the next change."""
        self.constructions.show_corner_cutting(previous, t)
