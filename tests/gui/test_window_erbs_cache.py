"""What a drag of a blending spline leaves as it is is blitted from its device cache, not painted again at
every move: a local-point drag leaves the ERBS basis (its functions and knot dots); a knot drag changes the
functions, so they are drawn directly. The picture from the cache is the one the items paint themselves."""

import numpy as np
from PySide6 import QtCore, QtWidgets

from bspline_editor.app.drive import move, pause, press, release, settle, viewport_point
from bspline_editor.app.plots.polylines import Polylines
from bspline_editor.editing.erbs_drag import LocalPointDrag
from test_plots_drag import _drawn_the_same_without_cache
from test_window_erbs_views import lonely_point

CACHED = QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache


def test_a_local_point_drag_does_not_paint_the_erbs_basis_again(make_window, monkeypatch):
    painted = []
    paint = Polylines.paint

    def counting(item, *args):
        painted.append(item)
        return paint(item, *args)

    monkeypatch.setattr(Polylines, "paint", counting)  # before the items are made: Qt looks the override up then
    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    basis = w.erbs_basis_view
    items = (basis.curves, basis.knot_dots)
    erbs = w.document.drawing.entry.erbs
    j = 4
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, lonely_point(erbs, j)))
    press(w.curve_plot, start)
    for step, dx in enumerate((4, 10, 20, 30, 40)):
        pause(15)
        move(w.curve_plot, QtCore.QPoint(start.x() + dx, start.y() - dx // 2))
        w.basis_plot.viewport().repaint()
        if step == 1:
            painted.clear()  # the first moves render the caches
    assert w.document.drawing.entry.erbs is not erbs  # the drag is live
    assert all(item.cacheMode() == CACHED for item in items)
    assert painted and not any(item is basis.curves for item in painted)  # blitted, not painted
    assert _drawn_the_same_without_cache(w.basis_plot, items)
    release(w.curve_plot, QtCore.QPoint(start.x() + 40, start.y() - 20))
    settle(w)
    # a knot drag moves the functions: drawn directly
    start = viewport_point(w.basis_plot, basis.knot_scene_position(3))
    knots = w.document.drawing.entry.erbs.domain_knots.copy()
    press(w.basis_plot, start)
    for dx in (3, 6, 10, 14):
        pause(15)
        move(w.basis_plot, QtCore.QPoint(start.x() + dx, start.y()))
    assert not np.array_equal(w.document.drawing.entry.erbs.domain_knots, knots)
    assert not any(item.cacheMode() == CACHED for item in items)
    release(w.basis_plot, QtCore.QPoint(start.x() + 14, start.y()))


def test_a_local_point_drag_repaints_only_the_lines_near_the_local_curve(make_window, monkeypatch):
    """Of a blending spline of 80 local curves, a repaint during a local-point drag paints a part of the blend's,
    the local curves' and the polygons' points (the items of the spans and local curves it changes); the
    rest is blitted, and the picture is the one painted directly."""
    from bspline_editor import examples

    painted = []
    paint = Polylines.paint

    def counting(item, *args):
        painted.append(item.point_count)
        return paint(item, *args)

    monkeypatch.setattr(Polylines, "paint", counting)  # before the items are made: Qt looks the override up then
    w = make_window(examples.wave(80, 3), size=(1300, 900))
    assert w.erbs_actions.make_erbs(3)
    w.erbs_view.fit()
    settle(w)
    erbs = w.document.drawing.entry.erbs
    lines = [item for item in w.curve_view.view_box.addedItems if isinstance(item, Polylines) and item.isVisible()]
    every = sum(item.point_count for item in lines)
    j = len(erbs.local_curves) // 2
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, lonely_point(erbs, j)))
    press(w.curve_plot, start)
    for dx in (4, 8, 12, 16, 20):
        pause(15)
        move(w.curve_plot, QtCore.QPoint(start.x() + dx, start.y() + dx // 2))
    pause(15)  # Qt's own repaint of the last move
    painted.clear()
    w.curve_plot.viewport().repaint()
    assert isinstance(w.erbs_view.gesture, LocalPointDrag)
    assert w.document.drawing.entry.erbs.local_curves[j] is not erbs.local_curves[j]  # the drag is live
    assert 0 < sum(painted) <= every / 2  # the items of the changed spans and local curve, a third of them here
    still = [item for item in lines if item.cacheMode() == CACHED]
    assert still and _drawn_the_same_without_cache(w.curve_plot, still)
    release(w.curve_plot, QtCore.QPoint(start.x() + 20, start.y() + 10))
