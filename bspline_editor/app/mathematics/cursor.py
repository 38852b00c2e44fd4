"""The parameter cursor: a vertical line at ``t`` in the basis plot that the user drags.

It is pyqtgraph's ``InfiniteLine`` (its own drag state, ``sigPositionChanged``)
kept inside the curve's domain, labelled ``t = ...``, and optionally following
the mouse over the basis plot.
"""

from __future__ import annotations

import math

import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

from ...core import Curve
from ..plots.palette import cosmetic_pen
from ..plots.pg_compat import text_item

__all__ = ["ParameterCursor"]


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
            pen=cosmetic_pen(colour),
            hoverPen=cosmetic_pen((220, 0, 0)),
            label=f"t = {{value:.{self.decimals}f}}",
            labelOpts=dict(position=0.97, color=(30, 30, 30), fill=(255, 255, 255, 220), anchors=[(0, 0), (0, 0)]),
        )
        self.setZValue(30)
        # the label's text is laid out anew at every paint: a still one is blitted instead (0.09 ms a repaint)
        text_item(self.label).setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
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
        return text_item(self.label).toPlainText()

    def set_curve(self, curve: Curve, t: float | None = None, emit: bool = True) -> None:
        """Follow ``curve``: bound the line to its domain; move to ``t`` if given, else keep ``t`` (clamped).
        ``sigMoved`` is emitted if ``t`` moved, unless ``emit`` is False."""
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
        if emit and self.t != before:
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


