"""Drive the plots with real mouse events (for tests, the drag benchmark and scripts).

Events go to a ``PlotWidget``'s viewport through ``QTest``, exactly as a user's
mouse would: press, moves, release; clicks, double-clicks (press, release,
double-click, release, as a mouse sends them), the wheel. pyqtgraph drops moves
that come less than 10 ms apart, so callers pause between moves (``pause`` below).
"""

from __future__ import annotations

import time

from PySide6 import QtCore, QtWidgets
from PySide6.QtTest import QTest

__all__ = [
    "viewport_point", "settle", "press", "move", "release", "drag", "pause", "click", "double_click", "wheel", "wheel_over",
]  # fmt: skip

LEFT = QtCore.Qt.MouseButton.LeftButton
NO_MODIFIER = QtCore.Qt.KeyboardModifier.NoModifier


def viewport_point(plot_widget, scene_pos: QtCore.QPointF) -> QtCore.QPoint:
    """Viewport pixel of a scene position (scene: what ``item.mapToScene`` gives)."""
    return plot_widget.mapFromScene(scene_pos)


def _layout_state(widget) -> str:
    """Where every plot of ``widget`` (a window or a plot widget) lies and what it shows, with its axes' sizes."""
    import pyqtgraph as pg

    plots = [widget] if isinstance(widget, pg.PlotWidget) else widget.findChildren(pg.PlotWidget)
    state = []
    for plot in plots:
        item = plot.getPlotItem()
        box = item.getViewBox()
        axes = [item.getAxis(name) for name in ("left", "bottom")]
        state.append((plot.size().toTuple(), box.sceneBoundingRect().getRect(), box.viewRange(), [a.size().toTuple() for a in axes]))
    return repr(state)  # a collapsed plot's range may be NaN, which no float equals


def settle(widget, rounds: int = 50) -> None:
    """Paint ``widget`` and process events until its plots' layout stops changing.

    pyqtgraph measures an axis's tick labels when it paints them, and a new width
    of the labels resizes the view box in a layout request that the event loop
    handles later; a locked aspect then changes the view's range. So after a new
    curve, a fit or a resize, the view a user sees is final only after a paint and
    the turn of the event loop that follows it, however long that takes on a busy
    machine. Tests and scripts that map points through the view call this first,
    instead of waiting a number of milliseconds.
    """
    app = QtWidgets.QApplication.instance()
    app.processEvents()
    before = _layout_state(widget)
    for _ in range(rounds):
        widget.repaint()
        views = [widget] if isinstance(widget, QtWidgets.QGraphicsView) else widget.findChildren(QtWidgets.QGraphicsView)
        for view in views:
            view.viewport().repaint()
        app.processEvents()
        after = _layout_state(widget)
        if after == before:
            return
        before = after
    raise RuntimeError(f"the layout of {widget!r} did not settle in {rounds} paints")


def pause(ms: float = 15.0) -> None:
    """Let ``ms`` milliseconds pass while processing events (more than pyqtgraph's 10 ms move limit)."""
    end = time.perf_counter() + ms / 1000.0
    app = QtWidgets.QApplication.instance()
    while True:
        app.processEvents()
        if time.perf_counter() >= end:
            break
        time.sleep(0.001)


def press(plot_widget, point: QtCore.QPoint, button=LEFT, modifiers=NO_MODIFIER) -> None:
    QTest.mousePress(plot_widget.viewport(), button, modifiers, point)


def move(plot_widget, point: QtCore.QPoint, modifiers=NO_MODIFIER, buttons=LEFT) -> None:
    """Move the mouse to ``point``; with ``modifiers`` (e.g. Shift held during a drag) the move event carries
    them and the ``buttons`` held (QTest's own moves carry no modifiers)."""
    if modifiers == NO_MODIFIER:
        QTest.mouseMove(plot_widget.viewport(), point)
        return
    from PySide6 import QtGui

    viewport = plot_widget.viewport()
    event = QtGui.QMouseEvent(
        QtCore.QEvent.Type.MouseMove,
        QtCore.QPointF(point),
        QtCore.QPointF(viewport.mapToGlobal(point)),
        QtCore.Qt.MouseButton.NoButton,
        buttons,
        modifiers,
    )
    QtWidgets.QApplication.sendEvent(viewport, event)


def release(plot_widget, point: QtCore.QPoint, button=LEFT, modifiers=NO_MODIFIER) -> None:
    QTest.mouseRelease(plot_widget.viewport(), button, modifiers, point)


def click(plot_widget, point: QtCore.QPoint, modifiers=NO_MODIFIER, wait_ms: float = 15.0) -> None:
    """Press and release the left button at ``point`` (with ``modifiers``, e.g. Ctrl)."""
    press(plot_widget, point, modifiers=modifiers)
    pause(wait_ms)
    release(plot_widget, point, modifiers=modifiers)
    pause(wait_ms)


def double_click(plot_widget, point: QtCore.QPoint, wait_ms: float = 15.0) -> None:
    """What a mouse sends for a double-click: press, release, double-click (the second press), release."""
    click(plot_widget, point, wait_ms=wait_ms)
    QTest.mouseDClick(plot_widget.viewport(), LEFT, NO_MODIFIER, point)
    pause(wait_ms)
    release(plot_widget, point)
    pause(wait_ms)


def _wheel_event(widget, point: QtCore.QPoint, steps: int, modifiers):
    """The event of ``steps`` notches of the wheel over ``point`` of ``widget``, as the mouse sends it."""
    from PySide6 import QtGui

    return QtGui.QWheelEvent(
        QtCore.QPointF(point),
        QtCore.QPointF(widget.mapToGlobal(point)),
        QtCore.QPoint(0, 0),
        QtCore.QPoint(0, 120 * int(steps)),
        QtCore.Qt.MouseButton.NoButton,
        modifiers,
        QtCore.Qt.ScrollPhase.NoScrollPhase,
        False,
    )


def wheel(plot_widget, point: QtCore.QPoint, steps: int, modifiers=NO_MODIFIER) -> None:
    """Turn the wheel by ``steps`` notches (positive: away from the user, zoom in) over ``point``."""
    viewport = plot_widget.viewport()
    QtWidgets.QApplication.sendEvent(viewport, _wheel_event(viewport, point, steps, modifiers))


def wheel_over(widget, point: QtCore.QPoint, steps: int, modifiers=NO_MODIFIER):
    """Turn the wheel by ``steps`` notches over ``point`` of ``widget`` (any widget, e.g. the side menu's
    scroll area's viewport) as the mouse does; returns the widget that took the event (``None``: none did).

    The event goes to the deepest widget under ``point`` and, while ignored, on to its parents, as Qt
    passes on a wheel event from the mouse (``QApplication::notify``; an event sent from code goes to
    its receiver only).
    """
    target = widget.childAt(point) or widget
    pos = target.mapFrom(widget, point) if target is not widget else QtCore.QPoint(point)
    while target is not None:
        event = _wheel_event(target, pos, steps, modifiers)
        handled = QtWidgets.QApplication.sendEvent(target, event)  # (False from a disabled widget: not taken)
        if handled and event.isAccepted():
            return target
        if target.isWindow() or target.testAttribute(QtCore.Qt.WidgetAttribute.WA_NoMousePropagation):
            return None
        pos = target.mapToParent(pos)
        target = target.parentWidget()
    return None


def drag(
    plot_widget, start: QtCore.QPoint, end: QtCore.QPoint, steps: int = 8, during=None, wait_ms: float = 15.0, modifiers=NO_MODIFIER
):
    """Press at ``start``, move in ``steps`` straight steps to ``end``, release (all with ``modifiers`` held).

    ``during(i)`` (if given) is called after each move, before the release,
    so that a test can look at the live state of the drag.
    """
    press(plot_widget, start, modifiers=modifiers)
    pause(wait_ms)
    for i in range(1, steps + 1):
        f = i / steps
        p = QtCore.QPoint(round(start.x() + (end.x() - start.x()) * f), round(start.y() + (end.y() - start.y()) * f))
        move(plot_widget, p, modifiers)
        pause(wait_ms)
        if during is not None:
            during(i)
    release(plot_widget, end, modifiers=modifiers)
    pause(wait_ms)
