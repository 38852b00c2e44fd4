"""All local-curve handles of a blending spline are one graphics item, driven by real mouse input: hovering a part
shows its cursor, its tooltip and draws it bold; the picture has every handle's square, circle and diamond in its
local curve's colour; a drag of a handle among many moves its own local curve and the picture follows; a zoom keeps
the parts' size in pixels; a vector device gets the same handles."""

import numpy as np
import pytest
from PySide6 import QtCore, QtGui

from bspline_editor import examples
from bspline_editor.app.drive import drag, move, settle, viewport_point, wheel
from bspline_editor.app.plots.local_curve_handles import FRAME, TURN_ARM, LocalCurveHandles
from bspline_editor.colours import BASIS_COLOURS
from bspline_editor.editing.erbs_moves import knot_point
from test_plots_drag import _picture
from test_window_erbs_handles import clear_handle, data_point, handle_centre, handle_point


@pytest.fixture
def wave_window(make_window):
    w = make_window(examples.wave(60, 3), size=(1300, 900))
    assert w.erbs_actions.make_erbs(3)
    w.erbs_view.fit()
    settle(w)
    return w


def colour_near(picture, point, colour, radius=2) -> bool:
    """Some pixel within ``radius`` of viewport ``point`` has exactly ``colour`` (rgb)."""
    x, y = point.x(), point.y()
    patch = picture[max(0, y - radius) : y + radius + 1, max(0, x - radius) : x + radius + 1]
    b, g, r = patch[..., 0], patch[..., 1], patch[..., 2]  # ARGB32 is B, G, R, A in memory (little endian)
    return bool(((r == colour[0]) & (g == colour[1]) & (b == colour[2])).any())


def pixels_of(picture, centre, colour, radius) -> int:
    x, y = centre.x(), centre.y()
    patch = picture[y - radius : y + radius + 1, x - radius : x + radius + 1]
    return int(((patch[..., 2] == colour[0]) & (patch[..., 1] == colour[1]) & (patch[..., 0] == colour[2])).sum())


def test_the_handles_of_many_local_curves_are_one_item(wave_window):
    w = wave_window
    erbs = w.document.drawing.entry.erbs
    items = [item for item in w.curve_plot.scene().items() if "Handle" in type(item).__name__]
    assert items == [w.erbs_view.handles] and isinstance(items[0], LocalCurveHandles)
    assert len(w.erbs_view.handles) == len(erbs.local_curves) > 50
    for j in (0, 29, len(erbs.local_curves) - 1):
        assert np.allclose(data_point(w, handle_centre(w, j)), knot_point(erbs, j), atol=0.5 * w.curve_view.view_box.viewPixelSize()[0] + 1e-9)


def test_every_handle_is_drawn_in_its_local_curves_colour(make_window):
    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    picture = _picture(w.curve_plot)
    handles = w.erbs_view.handles
    for j in range(len(handles)):
        colour = BASIS_COLOURS[j % len(BASIS_COLOURS)]
        for kind in ("turn", "scale"):
            assert colour_near(picture, viewport_point(w.curve_plot, handles.scene_position(j, kind)), colour, 4), (j, kind)
        corner = handles.scene_position(j, "move") + QtCore.QPointF(FRAME, FRAME)
        assert colour_near(picture, viewport_point(w.curve_plot, corner), colour), j


def test_hovering_a_part_shows_its_cursor_and_tooltip_and_draws_it_bold(make_window):
    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    handles = w.erbs_view.handles
    j = clear_handle(w, ("turn",))
    colour = BASIS_COLOURS[j % len(BASIS_COLOURS)]
    circle = handle_point(w, j, "turn")
    thin = pixels_of(_picture(w.curve_plot), circle, colour, 7)
    move(w.curve_plot, circle, buttons=QtCore.Qt.MouseButton.NoButton)
    assert handles.hovered == (j, "turn")
    assert handles.cursor().shape() == QtCore.Qt.CursorShape.CrossCursor
    assert "turn" in handles.toolTip() and "scale" in handles.toolTip()
    bold = pixels_of(_picture(w.curve_plot), circle, colour, 7)
    assert bold > thin  # the circle's outline is drawn 2 px wide
    away = QtCore.QPoint(circle.x() + 200, circle.y() + 200)
    while handles.part_at(w.curve_plot.mapToScene(away)) is not None:
        away += QtCore.QPoint(17, 0)
    move(w.curve_plot, away, buttons=QtCore.Qt.MouseButton.NoButton)
    assert handles.hovered is None and handles.toolTip() == ""
    assert pixels_of(_picture(w.curve_plot), circle, colour, 7) == thin


def test_a_handle_among_many_moves_its_own_local_curve_and_the_picture_follows(wave_window):
    w = wave_window
    erbs = w.document.drawing.entry.erbs
    handles = w.erbs_view.handles
    j = clear_handle(w, ("move",), among=range(20, 40))
    colour = BASIS_COLOURS[j % len(BASIS_COLOURS)]
    start = handle_point(w, j, "move")
    end = QtCore.QPoint(start.x() + 60, start.y() + 45)
    drag(w.curve_plot, start, end)
    after = w.document.drawing.entry.erbs
    offset = data_point(w, end) - data_point(w, start)
    assert np.allclose(after.local_curves[j].points, erbs.local_curves[j].points + offset, atol=1e-9)
    assert all(a is b for k, (a, b) in enumerate(zip(after.local_curves, erbs.local_curves)) if k != j)
    assert w.document.undo_label() == f"Move local curve {j}"
    assert np.allclose(data_point(w, handle_centre(w, j)), knot_point(after, j), atol=w.curve_view.view_box.viewPixelSize()[0])
    # the square is drawn round the new knot point
    corner = handles.scene_position(j, "move") + QtCore.QPointF(-FRAME, FRAME)
    assert colour_near(_picture(w.curve_plot), viewport_point(w.curve_plot, corner), colour)
    assert handles.dragging is None


def test_a_zoom_keeps_the_parts_size_in_pixels_and_the_handles_still_work(make_window):
    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    handles = w.erbs_view.handles
    j = 4
    wheel(w.curve_plot, handle_centre(w, j), 3)
    settle(w)
    arm = handles.scene_position(j, "turn") - handles.scene_position(j, "move")
    assert np.hypot(arm.x(), arm.y()) == pytest.approx(TURN_ARM)
    before = w.document.drawing.entry.erbs
    start = handle_point(w, j, "move")
    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 20, start.y() - 30))
    assert w.document.undo_label() == f"Move local curve {j}"
    offset = data_point(w, QtCore.QPoint(start.x() + 20, start.y() - 30)) - data_point(w, start)
    assert np.allclose(w.document.drawing.entry.erbs.local_curves[j].points, before.local_curves[j].points + offset, atol=1e-9)
    colour = BASIS_COLOURS[j % len(BASIS_COLOURS)]
    assert colour_near(_picture(w.curve_plot), viewport_point(w.curve_plot, handles.scene_position(j, "turn")), colour, 4)


def test_a_vector_device_gets_the_same_handles(make_window):
    """Painted into a ``QPicture`` (a vector device, as the SVG export) the handles are paths, played back where
    they are on the screen."""
    w = make_window(size=(1300, 900), active=True)
    w.erbs_actions.make_erbs(3)
    settle(w)
    handles = w.erbs_view.handles
    for item in w.curve_view.view_box.addedItems:  # (the handles ignore the view's bounds: not among them)
        item.hide()
    screen = _picture(w.curve_plot)
    picture = QtGui.QPicture()
    painter = QtGui.QPainter(picture)
    size = w.curve_plot.viewport().size()
    source = w.curve_plot.mapToScene(QtCore.QRect(QtCore.QPoint(0, 0), size)).boundingRect()
    w.curve_plot.scene().render(painter, QtCore.QRectF(QtCore.QPointF(0, 0), QtCore.QSizeF(size)), source)
    painter.end()
    image = QtGui.QImage(size, QtGui.QImage.Format.Format_ARGB32)
    image.fill(QtGui.QColor("white"))
    painter = QtGui.QPainter(image)
    picture.play(painter)
    painter.end()
    played = np.frombuffer(image.constBits(), dtype=np.uint8).reshape(image.height(), -1)[:, : 4 * image.width()]
    played = played.reshape(image.height(), image.width(), 4).astype(int)
    for j in range(len(handles)):
        colour = BASIS_COLOURS[j % len(BASIS_COLOURS)]
        for kind in ("turn", "scale", "move"):
            p = viewport_point(w.curve_plot, handles.scene_position(j, kind) + QtCore.QPointF(0, FRAME if kind == "move" else 0))
            assert colour_near(played, p, colour, 4) and colour_near(screen, p, colour, 4), (j, kind)


@pytest.mark.parametrize("closed", [False, True])
def test_a_local_point_drag_resamples_the_two_spans_around_it_as_sampling_every_span_gives(make_window, closed):
    """Only spans ``j - 1`` and ``j`` of the moved local curve ``j`` are sampled again, the same numbers bit for bit
    as sampling every span; on a closed curve local curve 0 reaches the last span across the seam."""
    from bspline_editor.app.plots.erbs_view import SPAN_SAMPLES, local_curve_points
    from bspline_editor.core import sample_erbs
    from test_window_erbs_views import lonely_point

    w = make_window(examples.wave(12, 3, closed=closed), size=(1300, 900))
    assert w.erbs_actions.make_erbs(3)
    w.erbs_view.fit()
    settle(w)
    erbs = w.document.drawing.entry.erbs
    j = 0 if closed else 5
    before = w.erbs_view.blend_samples().copy()
    i = lonely_point(erbs, j)
    start = viewport_point(w.curve_plot, w.erbs_view.local_point_scene_position(j, i))
    assert w.erbs_view.handles.part_at(w.curve_plot.mapToScene(start)) is None
    seen = []

    def check(step):
        drawn = w.erbs_view.blend_samples()
        now = w.document.drawing.entry.erbs
        seen.append(np.array_equal(drawn, sample_erbs(now, SPAN_SAMPLES).xy[0]))
        assert np.array_equal(w.erbs_view._lines, local_curve_points(now))

    drag(w.curve_plot, start, QtCore.QPoint(start.x() + 40, start.y() - 30), during=check)
    assert w.document.undo_label() == f"Move point {i} of local curve {j}"
    assert seen and all(seen)
    drawn = w.erbs_view.blend_samples()
    S = len(drawn)
    changed = [s for s in range(S) if not np.array_equal(drawn[s], before[s])]
    assert changed == ([0, S - 1] if closed else [j - 1, j])
    w.document.undo()
    assert np.array_equal(w.erbs_view.blend_samples(), before)
