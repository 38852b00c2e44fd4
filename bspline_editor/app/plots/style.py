"""The book look for a pyqtgraph plot: white background, black axes and labels."""

from __future__ import annotations

import pyqtgraph as pg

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
    return widget
