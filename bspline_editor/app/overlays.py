"""Items that show the mathematics on the two plots: a parameter cursor, the point
``C(t)``, the derivatives at ``t``, a curvature comb, and the linked highlight of a
control point ``p_k`` with its basis function(s) and the part of the curve they reach.

Each item has a small API (``set_curve(curve)``, ``set_t(t)``, ``set_index(k)``)
and samples through the core, vectorised. All pens are cosmetic and 1 px wide
(wider pens are ~100x slower in the raster painter); emphasis comes from a
translucent fill and from colour.

Attach them with ``plot_widget.addItem(item)`` (or a view's ``add_item``):
:class:`ParameterCursor` to the basis plot; :class:`PointMarker`,
:class:`DerivativeArrows`, :class:`CurvatureComb` to the curve plot; the three
items of a :class:`LinkedHighlight` to their plots (``basis_item`` to the basis
plot, ``curve_item`` and ``point_item`` to the curve plot).
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui

from ..core import Curve, SpanSampler
from ..core.differential import comb_from_samples, comb_line_data, singular_speed, suggested_comb_scale
from ..core.support import basis_function_under, basis_functions_of_point, basis_pieces, support_samples
from .palette import BASIS_COLOURS

__all__ = [
    "BasisDerivativeCurves",
    "CurvatureComb",
    "HoverLink",
    "DerivativeArrows",
    "LinkedHighlight",
    "ParameterCursor",
    "PointMarker",
]

ColourOf = Callable[[int], object]

#: Width in pixels of the highlighted part of the curve (the only pen wider than 1 px).
CURVE_HIGHLIGHT_WIDTH = 2.0


def _pen(colour, width: float = 1.0, style=None) -> QtGui.QPen:
    pen = pg.mkPen(colour, width=width)
    pen.setCosmetic(True)
    if style is not None:
        pen.setStyle(style)
    return pen


def _default_colour_of(index: int) -> QtGui.QColor:
    return QtGui.QColor(*BASIS_COLOURS[index % len(BASIS_COLOURS)])


def _curve_size(curve: Curve) -> float:
    p = curve.points
    size = float(np.hypot(*(p.max(axis=0) - p.min(axis=0))))
    return size if size > 0 else 1.0


# -- the parameter cursor -------------------------------------------------------


class ParameterCursor(pg.InfiniteLine):
    """A vertical line at ``t`` in the basis plot, dragged with the left mouse button, labelled ``t = ...``.

    ``sigMoved(t)`` is emitted whenever ``t`` changes: by a drag, by
    :meth:`set_t` (unless ``emit=False``), by :meth:`set_curve` clamping ``t``
    into a new domain, or by the mouse when :meth:`follow_mouse` is on. ``t``
    stays in the curve's domain ``[t_d, t_N]``.
    """

    sigMoved = QtCore.Signal(float)

    def __init__(self, curve: Curve | None = None, t: float | None = None, colour=(60, 60, 60), decimals: int = 4):
        self.decimals = int(decimals)
        super().__init__(
            pos=0.0,
            angle=90,
            movable=True,
            pen=_pen(colour),
            hoverPen=_pen((220, 0, 0)),
            label=f"t = {{value:.{self.decimals}f}}",
            labelOpts=dict(position=0.97, color=(30, 30, 30), fill=(255, 255, 255, 220), anchors=[(0, 0), (0, 0)]),
        )
        self.setZValue(30)
        self._quiet = False
        self._reported: float | None = None  # the last t announced by sigMoved
        self._curve: Curve | None = None
        self._follow_box = None
        self.sigPositionChanged.connect(self._position_changed)
        if curve is not None:
            self.set_curve(curve, t)

    @property
    def t(self) -> float:
        return float(self.value())

    @property
    def curve(self) -> Curve | None:
        return self._curve

    @property
    def label_text(self) -> str:
        """The label as the user reads it, e.g. ``t = 2.5000``."""
        return self.label.textItem.toPlainText()

    def set_curve(self, curve: Curve, t: float | None = None) -> None:
        """Follow ``curve``: bound the line to its domain; move to ``t`` if given, else keep ``t`` (clamped)."""
        lo, hi = curve.domain
        if t is None:
            t = self.t if self._curve is not None else 0.5 * (lo + hi)
        self._curve = curve
        self._quiet = True  # the bounds may move the line; report once, below
        try:
            self.setBounds((lo, hi))
        finally:
            self._quiet = False
        before = self._reported
        self.set_t(t, emit=False)
        if self.t != before:
            self._report()

    def set_t(self, t: float, emit: bool = True) -> None:
        """Move the line to ``t`` (clamped to the domain); ``emit=False`` stays silent."""
        t = float(t)
        if not math.isfinite(t):
            raise ValueError(f"the cursor's t must be finite, got {t}")
        if self._curve is not None:
            lo, hi = self._curve.domain
            t = min(max(t, lo), hi)
        self._quiet = not emit
        try:
            self.setValue(t)
        finally:
            self._quiet = False
        if not emit:
            self._reported = self.t

    def _position_changed(self, _line=None) -> None:
        if not self._quiet:
            self._report()

    def _report(self) -> None:
        self._reported = self.t
        self.sigMoved.emit(self.t)

    # -- following the mouse -------------------------------------------------
    def follow_mouse(self, view_box: pg.ViewBox | None) -> None:
        """Let the line follow the mouse over ``view_box`` when no button is pressed (``None``: stop)."""
        if self._follow_box is not None:
            try:
                self._follow_box.scene().sigMouseMoved.disconnect(self._mouse_moved)
            except (RuntimeError, TypeError):
                pass
        self._follow_box = view_box
        if view_box is not None:
            view_box.scene().sigMouseMoved.connect(self._mouse_moved)

    def _mouse_moved(self, scene_pos) -> None:
        box = self._follow_box
        if box is None or not box.sceneBoundingRect().contains(scene_pos):
            return
        if QtGui.QGuiApplication.mouseButtons() != QtCore.Qt.MouseButton.NoButton:
            return  # a drag (of a knot, of the view) is going on
        self.set_t(box.mapSceneToView(scene_pos).x())


# -- the point C(t) -------------------------------------------------------------


class PointMarker(pg.ScatterPlotItem):
    """The point ``C(t)`` on the curve plot: a ring with an optional label ``C(t)``."""

    def __init__(self, colour=(220, 0, 0), size: float = 12.0, label: str | None = "C(t)"):
        super().__init__(
            size=size, symbol="o", pen=_pen(colour), brush=pg.mkBrush(255, 255, 255, 0), pxMode=True
        )
        self.setZValue(40)
        self._curve: Curve | None = None
        self._t: float | None = None
        self.point = np.array([np.nan, np.nan])
        self.text = None
        if label:
            self.text = pg.TextItem(label, color=colour, anchor=(-0.15, 1.1))
            self.text.setParentItem(self)

    @property
    def t(self) -> float | None:
        return self._t

    def set_curve(self, curve: Curve) -> None:
        self._curve = curve
        if self._t is not None:
            self.set_t(self._t)

    def set_t(self, t: float) -> None:
        """Put the marker at ``C(t)`` (``t`` reduced to the domain as the curve does)."""
        self._t = float(t)
        if self._curve is None:
            return
        lo, hi = self._curve.domain
        tt = self._t if self._curve.closed else min(max(self._t, lo), hi)
        self.point = self._curve.evaluate([tt])[0]
        self.setData(x=[self.point[0]], y=[self.point[1]])
        if self.text is not None:
            self.text.setPos(*self.point)


# -- derivatives at t -------------------------------------------------------------


class DerivativeArrows(pg.ItemGroup):
    """The tangent ``C'(t)`` and the second derivative ``C''(t)`` drawn as arrows from ``C(t)``.

    The vectors are drawn as the Taylor terms over one span,
    ``h C'(t)`` and ``h^2/2 C''(t)`` (``C(t + h) ~ C(t) + h C'(t) + h^2/2 C''(t)``),
    with one ``h`` for the whole curve, the mean width of the non-empty knot
    spans, so that directions and relative sizes compare along the curve;
    :meth:`set_scale` multiplies them. Degree 1 has no second derivative to show.
    """

    def __init__(self, tangent_colour=(0, 140, 60), second_colour=(200, 0, 160), labels: bool = True):
        super().__init__()
        self.setZValue(35)
        self.scale = 1.0
        self.second_factor = 1.0  #: an extra factor for the C'' arrow only
        self._curve: Curve | None = None
        self._t: float | None = None
        self.point = np.zeros(2)
        self.tangent = np.zeros(2)  #: C'(t)
        self.second_derivative = np.zeros(2)  #: C''(t)
        self.tangent_vector = np.zeros(2)  #: what is drawn for C'(t)
        self.second_vector = np.zeros(2)  #: what is drawn for C''(t)
        self.first_scale = 1.0
        self.second_scale = 1.0
        self.show_first = True
        self.show_second = True
        self.shafts, self.heads, self.labels = [], [], []
        for colour, name in ((tangent_colour, "C'(t)"), (second_colour, "C''(t)")):
            shaft = pg.PlotCurveItem(pen=_pen(colour), skipFiniteCheck=True)
            shaft.setParentItem(self)
            head = pg.ArrowItem(headLen=11, tipAngle=28, tailLen=None, pen=_pen(colour), brush=pg.mkBrush(colour))
            head.setParentItem(self)
            self.shafts.append(shaft)
            self.heads.append(head)
            label = pg.TextItem(name, color=colour, anchor=(-0.1, 0.5)) if labels else None
            if label is not None:
                label.setParentItem(self)
            self.labels.append(label)

    @property
    def t(self) -> float | None:
        return self._t

    def set_scale(self, scale: float, second_factor: float | None = None) -> None:
        """Multiply both drawn vectors by ``scale`` (> 0), and the ``C''`` one also by ``second_factor`` if given."""
        values = [scale] if second_factor is None else [scale, second_factor]
        for v in values:
            if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v > 0):
                raise ValueError(f"the arrow scale must be a positive number, got {v!r}")
        self.scale = float(scale)
        if second_factor is not None:
            self.second_factor = float(second_factor)
        self._redraw()

    def set_show_first(self, shown: bool) -> None:
        """Show or hide the tangent arrow."""
        self.show_first = bool(shown)
        self._redraw()

    def set_show_second(self, shown: bool) -> None:
        """Show or hide the second-derivative arrow."""
        self.show_second = bool(shown)
        self._redraw()

    def set_curve(self, curve: Curve) -> None:
        self._curve = curve
        d = curve.degree
        inner = np.diff(curve.knot_values_in_domain())
        h = float(np.mean(inner[inner > 0]))
        self.first_scale = h
        self.second_scale = 0.5 * h * h if d > 1 else 0.0
        if self._t is not None:
            self.set_t(self._t)

    def set_t(self, t: float) -> None:
        self._t = float(t)
        if self._curve is None:
            return
        curve = self._curve
        lo, hi = curve.domain
        tt = self._t if curve.closed else min(max(self._t, lo), hi)
        t3 = np.array([tt])
        self.point = curve.evaluate(t3, 0)[0]
        self.tangent = curve.evaluate(t3, 1)[0]
        self.second_derivative = curve.evaluate(t3, 2)[0]
        self._redraw()

    def _redraw(self) -> None:
        if self._curve is None or self._t is None:
            return
        self.tangent_vector = self.scale * self.first_scale * self.tangent
        self.second_vector = self.scale * self.second_factor * self.second_scale * self.second_derivative
        shown = [self.show_first, self.show_second and self._curve.degree > 1]
        for k, vector in enumerate((self.tangent_vector, self.second_vector)):
            tip = self.point + vector
            visible = shown[k] and bool(np.hypot(*vector) > 0)
            self.shafts[k].setVisible(visible)
            self.heads[k].setVisible(visible)
            if self.labels[k] is not None:
                self.labels[k].setVisible(visible)
            if not visible:
                continue
            self.shafts[k].setData(x=[self.point[0], tip[0]], y=[self.point[1], tip[1]])
            self.heads[k].setPos(*tip)
            self.heads[k].setStyle(angle=self._screen_angle(vector))
            if self.labels[k] is not None:
                self.labels[k].setPos(*tip)

    def _screen_angle(self, vector: np.ndarray) -> float:
        """The ArrowItem angle (0 points left, screen y down) for a data-space direction."""
        sx, sy = 1.0, 1.0
        box = self.getViewBox()
        if box is not None:
            px = box.viewPixelSize()  # data units per pixel
            if px[0] > 0 and px[1] > 0:
                sx, sy = 1.0 / px[0], 1.0 / px[1]
        phi = math.degrees(math.atan2(vector[1] * sy, vector[0] * sx))
        return 180.0 - phi

    def viewTransformChanged(self):
        # the heads are pixel-sized: their screen angle changes if the aspect ratio does
        self._redraw()


# -- the curvature comb -----------------------------------------------------------


class CurvatureComb(pg.PlotCurveItem):
    """The curvature comb of the curve: teeth ``C(t) -> C(t) - scale * kappa(t) N(t)`` and their envelope.

    Teeth stand on the convex side (see :mod:`bspline_editor.core.differential`),
    ``samples_per_span`` per knot span, drawn span by span. ``scale=None``
    picks a scale on the first curve (most teeth up to 8 % of the curve's
    size) and keeps it, so teeth stay comparable while the user edits;
    :meth:`set_scale` sets it, :meth:`reset_scale` picks it again. Teeth are
    clipped at twice the curve's size so a near-cusp cannot blow up the view.
    """

    def __init__(self, samples_per_span: int = 24, scale: float | None = None, colour=(150, 150, 150)):
        super().__init__(pen=_pen(colour), skipFiniteCheck=True)
        self.setZValue(-5)
        self.samples_per_span = int(samples_per_span)
        self._scale = None if scale is None else self._check_scale(scale)
        self._sampler: SpanSampler | None = None
        self.comb = None  #: the last :class:`~bspline_editor.core.differential.CurvatureComb` drawn

    @staticmethod
    def _check_scale(scale) -> float:
        try:
            s = float(scale)
        except (TypeError, ValueError):
            raise ValueError(f"comb scale must be a number, got {scale!r}") from None
        if not math.isfinite(s):
            raise ValueError(f"comb scale must be finite, got {scale!r}")
        return s

    @property
    def scale(self) -> float | None:
        return self._scale

    @property
    def curve(self) -> Curve | None:
        return None if self._sampler is None else self._sampler.curve

    def set_curve(self, curve: Curve) -> None:
        """Follow ``curve`` (local resampling of the changed spans) and redraw."""
        if self._sampler is None:
            self._sampler = SpanSampler(curve, self.samples_per_span, derivatives=2)
        else:
            self._sampler.update(curve)
        self._redraw()

    def set_scale(self, scale: float) -> None:
        """Teeth ``scale * kappa`` long (negative flips them to the concave side)."""
        self._scale = self._check_scale(scale)
        self._redraw()

    def reset_scale(self) -> None:
        """Pick the scale again for the current curve."""
        self._scale = None
        self._redraw()

    def _redraw(self) -> None:
        sampler = self._sampler
        if sampler is None:
            return
        curve = sampler.curve
        size = _curve_size(curve)
        zero = singular_speed(curve)
        if self._scale is None:
            unit = comb_from_samples(sampler.t, sampler.xy, sampler.spans, 1.0, zero)
            self._scale = suggested_comb_scale(unit, size)
        self.comb = comb_from_samples(sampler.t, sampler.xy, sampler.spans, self._scale, zero, max_length=2.0 * size)
        x, y, connect = comb_line_data(self.comb.base, self.comb.tips)
        self.setData(x=x, y=y, connect=connect)


# -- linked highlighting ------------------------------------------------------------


class LinkedHighlight(QtCore.QObject):
    """Control point ``p_k``, its basis function(s) ``b_{d,j}`` and the curve they reach, highlighted together.

    Three items for two plots: ``basis_item`` (basis plot) fills the area
    under ``b_{d,j}`` with a translucent brush and outlines it with a 1-px
    pen; ``curve_item`` (curve plot) redraws the curve over
    ``[t_j, t_{j+d+1}]`` (clipped to the domain) in the point's colour; and
    ``point_item`` rings ``p_k``. For a closed curve the point's wrapped second
    function ``b_{d,k+n}`` is highlighted too. ``set_index(None)`` hides all.

    The curve part is the one pen wider than 1 px (2 px): it is short (``d + 1``
    spans), and measured at 0.09 ms per paint against 0.02 ms at 1 px.
    """

    def __init__(self, colour_of: ColourOf | None = None, samples_per_span: int = 24, fill_alpha: int = 70):
        super().__init__()
        self.colour_of = colour_of or _default_colour_of
        self.samples_per_span = int(samples_per_span)
        self.fill_alpha = int(fill_alpha)
        self._curve: Curve | None = None
        self.index: int | None = None
        self.functions: list[int] = []
        self.basis_item = pg.ItemGroup()
        self.basis_item.setZValue(-2)
        self.fills = []
        for _ in range(2):  # a point has at most two basis functions (closed curves, k < d)
            fill = pg.PlotCurveItem(fillLevel=0.0, skipFiniteCheck=True)
            fill.setParentItem(self.basis_item)
            self.fills.append(fill)
        self.curve_item = pg.PlotCurveItem(skipFiniteCheck=True)
        self.curve_item.setZValue(1.5)  # over the curve, under the markers
        self.point_item = pg.ScatterPlotItem(size=22, symbol="o", brush=pg.mkBrush(0, 0, 0, 0), pxMode=True)
        self.point_item.setZValue(2.5)
        self._hide()

    @property
    def curve(self) -> Curve | None:
        return self._curve

    def colour(self) -> QtGui.QColor | None:
        """The colour of the highlighted point (that of its basis function)."""
        return None if self.index is None else QtGui.QColor(self.colour_of(self.index))

    def set_colour_function(self, colour_of: ColourOf | None) -> None:
        self.colour_of = colour_of or _default_colour_of
        self._redraw()

    def set_curve(self, curve: Curve) -> None:
        self._curve = curve
        if self.index is not None and self.index >= curve.n:
            self.index = None
        self._redraw()

    def set_index(self, index: int | None) -> None:
        """Highlight control point ``p_index`` and its basis function(s); ``None`` clears."""
        if index is not None:
            index = int(index)
            if self._curve is not None and not 0 <= index < self._curve.n:
                raise ValueError(f"point index {index} is out of range for {self._curve.n} points")
        if index == self.index:
            return
        self.index = index
        self._redraw()

    def set_basis_index(self, j: int | None) -> None:
        """Highlight basis function ``b_{d,j}`` (and so its point ``p_{j mod n}``); ``None`` clears."""
        if j is None or self._curve is None:
            self.set_index(None)
            return
        count = len(self._curve.coefficients)
        if not 0 <= j < count:
            raise ValueError(f"basis function index {j} is out of range 0..{count - 1}")
        self.set_index(j % self._curve.n)

    def _hide(self) -> None:
        self.functions = []
        for fill in self.fills:
            fill.setData([], [])
        self.curve_item.setData([], [])
        self.point_item.setData([], [])
        for item in (self.basis_item, self.curve_item, self.point_item):
            item.setVisible(False)

    def _redraw(self) -> None:
        curve = self._curve
        if curve is None or self.index is None:
            self._hide()
            return
        colour = QtGui.QColor(self.colour_of(self.index))
        fill_colour = QtGui.QColor(colour)
        fill_colour.setAlpha(self.fill_alpha)
        self.functions = basis_functions_of_point(curve, self.index)
        pieces_x, pieces_y, pieces_connect = [], [], []
        for k, fill in enumerate(self.fills):
            if k >= len(self.functions):
                fill.setData([], [])
                fill.setVisible(False)
                continue
            t, values, xy = support_samples(curve, self.functions[k], self.samples_per_span)
            fill.setData(x=t, y=values, pen=_pen(colour), brush=pg.mkBrush(fill_colour), fillLevel=0.0)
            fill.setVisible(t.size > 0)
            if t.size:
                pieces_x.append(xy[:, 0])
                pieces_y.append(xy[:, 1])
                c = np.ones(len(t), dtype=bool)
                c[-1] = False  # no line from one function's part of the curve to the other's
                pieces_connect.append(c)
        if pieces_x:
            self.curve_item.setData(
                x=np.concatenate(pieces_x), y=np.concatenate(pieces_y), connect=np.concatenate(pieces_connect),
                pen=_pen(colour, CURVE_HIGHLIGHT_WIDTH),
            )  # fmt: skip
        else:
            self.curve_item.setData([], [])
        p = curve.points[self.index]
        self.point_item.setData(x=[p[0]], y=[p[1]], pen=_pen(colour))
        for item in (self.basis_item, self.curve_item, self.point_item):
            item.setVisible(True)


# -- derivatives of the basis functions ----------------------------------------------


class BasisDerivativeCurves(pg.ItemGroup):
    """The derivatives ``b^(r)_{d,j}(t)`` of all basis functions, in their colours, for the basis plot.

    Drawn as ``h^r b^(r)_{d,j}(t)``, ``h`` the mean width of the non-empty spans:
    on uniform knots ``h b'_{d,j} = b_{d-1,j} - b_{d-1,j+1}`` lies in ``[-1, 1]``,
    so the curves share the plot with the basis functions. One 1-px item per
    colour (a connect array breaks it between functions); pieces of one
    function join at the knots, so a jump of the derivative shows as a vertical step.
    """

    def __init__(self, colour_of: ColourOf | None = None, derivative: int = 1, samples_per_span: int = 24):
        super().__init__()
        self.setZValue(-1)
        self.colour_of = colour_of or _default_colour_of
        self.samples_per_span = int(samples_per_span)
        self.derivative = self._check_derivative(derivative)
        self.scale = 1.0
        self._curve: Curve | None = None
        self.items: dict[str, pg.PlotCurveItem] = {}
        self.data: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  #: (t, drawn values, functions) of the pieces

    @staticmethod
    def _check_derivative(r) -> int:
        if isinstance(r, bool) or not isinstance(r, (int, np.integer)) or r < 1:
            raise ValueError(f"derivative must be an integer >= 1, got {r!r}")
        return int(r)

    def set_derivative(self, r: int) -> None:
        self.derivative = self._check_derivative(r)
        self._redraw()

    def set_colour_function(self, colour_of: ColourOf | None) -> None:
        self.colour_of = colour_of or _default_colour_of
        self._redraw()

    def set_curve(self, curve: Curve) -> None:
        """Follow ``curve``; a move of control points only changes nothing here (the basis depends on the knots)."""
        old = self._curve
        self._curve = curve
        if (
            old is not None
            and self.data is not None
            and old.degree == curve.degree
            and old.closed == curve.closed
            and old.n == curve.n
            and np.array_equal(old.knots, curve.knots)
        ):
            return
        self._redraw()

    def _redraw(self) -> None:
        curve = self._curve
        if curve is None:
            return
        r = self.derivative
        t, values, functions = basis_pieces(curve, self.samples_per_span, r)
        inner = np.diff(curve.knot_values_in_domain())
        h = float(np.mean(inner[inner > 0]))
        self.scale = h**r
        values = values * self.scale
        self.data = (t, values, functions)
        names = np.array([QtGui.QColor(self.colour_of(int(j))).name() for j in range(len(curve.coefficients))])
        piece_colour = names[functions]
        P = t.shape[1]
        used = set()
        for name in np.unique(piece_colour):
            rows = np.flatnonzero(piece_colour == name)
            connect = np.ones((len(rows), P), dtype=bool)
            last_of_function = np.append(functions[rows][1:] != functions[rows][:-1], True)
            connect[last_of_function, -1] = False
            item = self.items.get(name)
            if item is None:
                item = pg.PlotCurveItem(pen=_pen(name), skipFiniteCheck=True)
                item.setParentItem(self)
                self.items[name] = item
            item.setData(t[rows].reshape(-1), values[rows].reshape(-1), connect=connect.reshape(-1))
            item.setVisible(True)
            used.add(name)
        for name, item in self.items.items():
            if name not in used:
                item.setData([], [])
                item.setVisible(False)


# -- hover wiring -------------------------------------------------------------------------


class HoverLink(QtCore.QObject):
    """Hovering links the plots: a basis function under the mouse, or a control point near it, drives a :class:`LinkedHighlight`.

    Listens to the mouse moves of the two plots' scenes (no button pressed;
    during a drag the highlight stays). Over the basis plot the function
    whose graph is within ``radius_px`` of the mouse (:func:`basis_function_under`)
    is highlighted with its point; over the curve plot the control point within
    ``radius_px``. ``sigIndexChanged(index or None)`` reports the point.
    """

    sigIndexChanged = QtCore.Signal(object)

    def __init__(self, highlight: LinkedHighlight, basis_view_box=None, curve_view_box=None, radius_px: float = 8.0):
        super().__init__()
        self.highlight = highlight
        self.radius_px = float(radius_px)
        self.enabled = True
        self.basis_box = basis_view_box
        self.curve_box = curve_view_box
        self._viewports = []
        for box, slot in ((basis_view_box, self._basis_moved), (curve_view_box, self._curve_moved)):
            if box is not None:
                box.scene().sigMouseMoved.connect(slot)
                for view in box.scene().views():  # the mouse leaving a plot ends the hover
                    view.viewport().installEventFilter(self)
                    self._viewports.append(view.viewport())

    def eventFilter(self, watched, event) -> bool:
        if event.type() == QtCore.QEvent.Type.Leave and watched in self._viewports and not self._busy():
            self._set(None)
        return False

    @property
    def curve(self) -> Curve | None:
        return self.highlight.curve

    def set_enabled(self, enabled: bool) -> None:
        """Turn hovering on or off (off clears the highlight)."""
        self.enabled = bool(enabled)
        if not self.enabled:
            self._set(None)

    def _busy(self) -> bool:
        return not self.enabled or self.curve is None or (
            QtGui.QGuiApplication.mouseButtons() != QtCore.Qt.MouseButton.NoButton
        )

    def _set(self, index) -> None:
        if index != self.highlight.index:
            self.highlight.set_index(index)
            self.sigIndexChanged.emit(index)

    def _basis_moved(self, scene_pos) -> None:
        box = self.basis_box
        if self._busy() or not box.sceneBoundingRect().contains(scene_pos):
            return
        p = box.mapSceneToView(scene_pos)
        tolerance = self.radius_px * box.viewPixelSize()[1]
        j = basis_function_under(self.curve, p.x(), p.y(), tolerance)
        self._set(None if j is None else j % self.curve.n)

    def _curve_moved(self, scene_pos) -> None:
        box = self.curve_box
        if self._busy() or not box.sceneBoundingRect().contains(scene_pos):
            return
        points = self.curve.points
        tr = box.childGroup.sceneTransform()
        sx = tr.m11() * points[:, 0] + tr.m21() * points[:, 1] + tr.m31()
        sy = tr.m12() * points[:, 0] + tr.m22() * points[:, 1] + tr.m32()
        dist = np.hypot(sx - scene_pos.x(), sy - scene_pos.y())
        k = int(np.argmin(dist))
        self._set(k if dist[k] <= self.radius_px else None)
