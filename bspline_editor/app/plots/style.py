"""The book look for a pyqtgraph plot: white background, black axes and labels.

The axes and their labels change only with the view's range, but a drag
repaints the whole plot at every move: they keep a device cache (a repaint
blits them; a new range redraws them once). Not the title: centred, it sits
at a fraction of a pixel, and a cache (drawn at a whole pixel) would move its
glyphs.
"""

from __future__ import annotations

import pyqtgraph as pg
from PySide6 import QtWidgets

__all__ = ["book_plot"]


def book_plot(title: str = "", x_label: str = "", y_label: str = "") -> pg.PlotWidget:
    """A ``PlotWidget`` with a white background, black axes, black title and labels."""
    widget = pg.PlotWidget(background="w")
    item = widget.getPlotItem()
    for name in ("left", "bottom"):
        axis = item.getAxis(name)
        axis.setPen(pg.mkPen("k"))
        axis.setTextPen(pg.mkPen("k"))
    if title:
        item.setTitle(title, color="k")
    if x_label:
        item.setLabel("bottom", x_label, color="k")
    if y_label:
        item.setLabel("left", y_label, color="k")
    item.setMenuEnabled(True)
    item.hideButtons()
    cache = QtWidgets.QGraphicsItem.CacheMode.DeviceCoordinateCache
    for name in ("left", "bottom"):
        axis = item.getAxis(name)
        for part in (axis, *axis.childItems()):  # the axis and its label
            part.setCacheMode(cache)
    return widget
