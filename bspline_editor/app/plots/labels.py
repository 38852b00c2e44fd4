"""Text labels at points of a plot, for many points: a pool of ``pg.TextItem``s reused, only those in view.

A curve may have a thousand control points; a label for each would cost a
thousand items to lay out and paint. The labels of the curve plot (blossoms,
weights) take the points in view, at most a few dozen of them, those nearest the
middle of the view (:func:`points_in_view`), and show them with items from a
pool that grows to the most ever shown at once and is reused after
(:func:`use_labels`): setting a label's position or text costs no new item.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtWidgets
from .pg_compat import text_item

__all__ = ["LABEL_Z", "label_item", "points_in_view", "use_labels"]

LABEL_Z = 45
TEXT_COLOUR = (30, 30, 30)


def label_item(anchor=(0.5, 1.15), colour=TEXT_COLOUR) -> pg.TextItem:
    """A label that the mouse passes through, on a light background, cached as device pixels."""
    item = pg.TextItem("", color=colour, anchor=anchor, fill=pg.mkBrush(255, 255, 255, 190))
    item.setZValue(LABEL_Z)
    item.setAcceptedMouseButtons(QtCore.Qt.MouseButton.NoButton)
    item.setAcceptHoverEvents(False)
    # a repaint of an unchanged label is a blit (40 labels: 0.1 ms instead of 0.7 ms a repaint)
    item.setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
    text_item(item).setCacheMode(QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache)
    return item


def use_labels(view_box, pool: list, count: int, anchor=(0.5, 1.15), colour=TEXT_COLOUR) -> list:
    """The first ``count`` labels of ``pool`` (made as needed, added to ``view_box``) shown, the others hidden."""
    while len(pool) < count:
        item = label_item(anchor, colour)
        view_box.addItem(item, ignoreBounds=True)
        pool.append(item)
    for item in pool[count:]:
        if item.isVisible():
            item.setVisible(False)
    for item in pool[:count]:
        if not item.isVisible():
            item.setVisible(True)
    return pool[:count]


def points_in_view(points: np.ndarray, view_range, limit: int, among: np.ndarray | None = None) -> np.ndarray:
    """Indices (ascending) of the ``points`` inside ``view_range`` ``((x0, x1), (y0, y1))``, at most ``limit``
    of them, those nearest the middle of the view; ``among`` restricts the choice to those indices."""
    (x0, x1), (y0, y1) = view_range
    p = points if among is None else points[among]
    inside = np.flatnonzero((p[:, 0] >= x0) & (p[:, 0] <= x1) & (p[:, 1] >= y0) & (p[:, 1] <= y1))
    if inside.size > limit:
        cx, cy, sx, sy = 0.5 * (x0 + x1), 0.5 * (y0 + y1), max(x1 - x0, 1e-300), max(y1 - y0, 1e-300)
        distance = np.hypot((p[inside, 0] - cx) / sx, (p[inside, 1] - cy) / sy)
        inside = np.sort(inside[np.argpartition(distance, limit - 1)[:limit]]) if limit > 0 else inside[:0]
    return inside if among is None else np.asarray(among)[inside]
