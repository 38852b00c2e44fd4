"""What the basis view and the curve view share: a plot in the book's look that follows
the document, a level-of-detail layout set by the screen, and the drag of a marker.

Per change of the document a view is handed the change's ``diff`` (computed once
by the document) and redraws only what it names. The samples each span gets,
and the part of the span they cover, come from the core's plan for the view
(:mod:`bspline_editor.core.sampling.level_of_detail`); the layout is redone only when the
plan asks for it (:func:`~bspline_editor.core.sampling.level_of_detail.needs_relayout`:
clearly more or fewer samples, or a part of a span leaving its window), with
headroom so that a span growing under a drag does not re-lay out at every move.

A drag is one :class:`~bspline_editor.editing.gestures.Gesture`: the view
creates it when its marker item reports a press, passes it the moves and
finishes it on release. Esc cancels it through ``document.gesture`` directly.
A view's ``snapping`` (an :class:`~bspline_editor.editing.snapping.Snapping`,
or ``None``) is the snap rule its drags pass to the gesture, and
:meth:`PlotView.drag_modifiers` the keyboard modifiers of the move (Shift).

Items that a change leaves as they are (the control points during a knot
drag, the knots and the basis functions during a point drag) are drawn from
their device cache: one blit a repaint instead of a symbol per point (0.5 ms of
a 1.9 ms repaint of the curve plot at n = 1000). A change that reaches them, or
a new view, draws them directly again, so no cache is rendered for one paint.

A view whose plot has no pixels (a splitter collapsed to zero) draws and
computes nothing and catches up when it gets its size back.
"""

from __future__ import annotations

import math

from PySide6 import QtCore, QtWidgets

from ...core.sampling.level_of_detail import Plan, apply_plan
from ...document import Change, Document
from .style import book_plot, set_title

__all__ = ["PlotView", "cache_still"]


def cache_still(items, still: bool) -> None:
    """Draw ``items`` from their device cache if ``still`` (a change left them as they are), else directly."""
    modes = QtWidgets.QGraphicsItem.CacheMode
    mode = modes.DeviceCoordinateCache if still else modes.NoCache
    for item in items:
        if item.cacheMode() != mode:
            item.setCacheMode(mode)


class PlotView(QtCore.QObject):
    """A plot (``plot_widget``, ``view_box``) following ``document``.

    Subclasses implement :meth:`_follow` (a change of the document),
    :meth:`_plan` and :meth:`_laid_out` (level of detail),
    :meth:`_redraw_all` (everything, e.g. after the view got its size back),
    :meth:`_leaves_still` (which changes leave :attr:`still_items` as they are) and,
    for a drag, :meth:`_begin_gesture` and :meth:`_move_gesture`.
    """

    def __init__(self, document: Document, title: str, x_label: str, y_label: str, parent=None):
        super().__init__(parent)
        self.document = document
        self.plot_widget = book_plot(title, x_label, y_label)
        self.view_box = self.plot_widget.getPlotItem().getViewBox()
        self.gesture = None
        self.snapping = None  # what the drags snap to (editing.snapping.Snapping), or None
        self._drag_items = []
        self.sampler = None
        self._plan_of = None  # (plan, view rect, pixel size) of the last plan, for the next one during a drag
        self._title = None
        self._stale = False  # a change arrived while the plot had no pixels
        self.still_items = ()  # drawn from their device cache while changes leave them as they are

    def _start_following(self) -> None:
        """Connect to the view's range and size and to the document (call at the end of ``__init__``)."""
        self.view_box.sigRangeChanged.connect(self._view_changed)
        self.view_box.sigResized.connect(self._view_changed)
        self.document.subscribe(self._on_change)

    # -- public -------------------------------------------------------------
    def add_item(self, item, ignore_bounds: bool = False) -> None:
        """Add a graphics item to the plot (data coordinates)."""
        self.plot_widget.addItem(item, ignoreBounds=ignore_bounds)

    @property
    def curve(self):
        return self.document.curve

    def show_title(self, title: str) -> None:
        """Put ``title`` (rich text) over the plot, if it is new: a new title lays the plot out again."""
        if title != self._title:
            self._title = title
            set_title(self.plot_widget, title)

    def pixel_size(self) -> tuple[float, float] | None:
        """Data units per pixel ``(px, py)``, or ``None`` while the plot has no pixels."""
        if self.view_box.width() < 1 or self.view_box.height() < 1:
            return None
        px, py = self.view_box.viewPixelSize()
        if not (math.isfinite(px) and math.isfinite(py) and px > 0 and py > 0):
            return None
        return float(px), float(py)

    def shows(self, curve) -> bool:
        """Whether what the plot draws is ``curve``, to the last bit (for checks; a plot without pixels may lag behind)."""
        return self.sampler is not None and (self.sampler.curve is curve or self.sampler.curve == curve)

    def cancel_drag(self) -> bool:
        """Cancel this view's drag in progress (the curve goes back); True if there was one."""
        gesture = self.gesture
        if gesture is None or not gesture.active:
            return False
        gesture.cancel()
        return True

    # -- document -> plot ---------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        if self.pixel_size() is None:
            self._stale = True  # nothing to draw into; catch up when the plot gets pixels
            return
        self._cache_still(self._leaves_still(change.diff))
        self._follow(change)

    def _follow(self, change: Change) -> None:
        raise NotImplementedError

    def _leaves_still(self, diff) -> bool:
        """Whether a change with ``diff`` leaves :attr:`still_items` as they are."""
        return False

    def _cache_still(self, still: bool) -> None:
        """Draw :attr:`still_items` from their device cache if ``still``, else directly."""
        cache_still(self.still_items, still)

    def _redraw_all(self) -> None:
        raise NotImplementedError

    # -- level of detail ----------------------------------------------------
    def view_rect(self) -> tuple[float, float, float, float]:
        """``(x0, x1, y0, y1)``: what the plot shows, in data units."""
        (x0, x1), (y0, y1) = self.view_box.viewRange()
        return float(x0), float(x1), float(y0), float(y1)

    def _plan(self, view, pixel, previous: Plan | None, blocks) -> Plan:
        """The core's plan of samples for ``view`` at ``pixel`` size; with ``previous`` (this view's last plan)
        only ``blocks`` are planned again."""
        raise NotImplementedError

    def _laid_out(self) -> None:
        """The sampler was laid out anew: draw everything it holds."""
        raise NotImplementedError

    def _relayout(self, force: bool = False, changed: tuple[int, int] | None = None) -> bool:
        """Lay the samples out anew when the plan asks for it (or ``force``); True if it did.

        ``changed``: the blocks ``lo .. hi-1`` whose pieces a change replaced, when
        only they did. In the same view as the last plan (a drag) only those blocks
        are planned and checked again: every other block passed the last check and
        is as it was.
        """
        pixel = self.pixel_size()
        if pixel is None:
            return False
        view, last, blocks = self.view_rect(), self._plan_of, changed
        previous = None
        if (
            blocks is not None and not force and last is not None and last[1:] == (view, pixel)
        ):  # fmt: skip
            previous = last[0]
        plan = self._plan(view, pixel, previous, blocks if previous is not None else None)
        self._plan_of = (plan, view, pixel)
        if not apply_plan(self.sampler, plan, force):  # a patched plan: only its changed blocks are checked
            return False
        self._laid_out()
        return True

    def _view_changed(self, *args) -> None:
        self._cache_still(False)  # a cache would be rendered anew at every step of a zoom
        if self.pixel_size() is None:
            return
        if self._stale:
            self._stale = False
            self._redraw_all()
        else:
            self._relayout()

    # -- mouse -> gesture ---------------------------------------------------
    def _connect_drags(self, markers) -> None:
        self._drag_items.append(markers)
        markers.dragStarted.connect(self._drag_started)
        markers.dragMoved.connect(self._drag_moved)
        markers.dragFinished.connect(self._drag_finished)

    def drag_modifiers(self) -> QtCore.Qt.KeyboardModifier:
        """The keyboard modifiers of the drag's mouse event being handled (none outside a drag)."""
        for markers in self._drag_items:
            if markers.dragging is not None:
                return markers.drag_modifiers
        return QtCore.Qt.KeyboardModifier.NoModifier

    def _begin_gesture(self, index: int, x: float, y: float):
        raise NotImplementedError

    def _move_gesture(self, gesture, x: float, y: float) -> None:
        raise NotImplementedError

    def _drag_started(self, index: int, x: float, y: float) -> None:
        self.gesture = self._begin_gesture(index, x, y)

    def _drag_moved(self, index: int, x: float, y: float) -> None:
        gesture = self.gesture
        if gesture is not None and gesture.active:
            self._move_gesture(gesture, x, y)

    def _drag_finished(self, index: int) -> None:
        gesture, self.gesture = self.gesture, None
        if gesture is not None:
            gesture.finish()
        self._gesture_ended()

    def _gesture_ended(self) -> None:
        """After a drag ended (finished or cancelled); e.g. hide a drag label."""
