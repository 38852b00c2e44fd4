"""The book look for a pyqtgraph plot: white background, black axes and labels.

The axes and their labels change only with the view's range, but a drag
repaints the whole plot at every move: they keep a device cache (a repaint
blits them; a new range redraws them once). Not the title: centred, it sits
at a fraction of a pixel, and a cache (drawn at a whole pixel) would move its
glyphs.
"""

from __future__ import annotations

import pyqtgraph as pg
from PySide6 import QtCore, QtWidgets
from .pg_compat import title_label, title_text_item

__all__ = ["book_plot", "fit_title", "set_title"]

#: A title wider than its plot is drawn smaller, down to this fraction of its size.
SMALLEST_TITLE = 0.5
#: Room left beside the title, in pixels.
_TITLE_MARGIN = 24.0


def set_title(widget: pg.PlotWidget, title: str) -> None:
    """Put ``title`` (rich text, black) over the plot, fitted to its width (:func:`fit_title`)."""
    widget.getPlotItem().setTitle(title, color="k")
    fit_title(widget)


def fit_title(widget: pg.PlotWidget) -> None:
    """Draw the title smaller where it is wider than the plot.

    pyqtgraph makes a title's width the plot's minimum width. On a plot narrower than
    its title the view then became wider than its widget (its right part off screen),
    and a longer title (the curve becoming rational) widened the view and so, with the
    aspect locked, changed its range: the points moved under a still mouse.
    """
    item = widget.getPlotItem()
    label = title_label(item)
    text = title_text_item(item)
    natural = text.boundingRect().width()
    room = widget.width() - item.getAxis("left").width() - _TITLE_MARGIN
    scale = 1.0 if natural <= room or room <= 0 else max(SMALLEST_TITLE, room / natural)
    if abs(text.scale() - scale) > 1e-3:
        text.setScale(scale)
        label.setText(label.text)  # pyqtgraph measures the scaled text again: its minimum width, its centre
    if room > 0 and label.minimumWidth() > room:
        label.setMinimumWidth(room)  # too wide even at its smallest: its ends are cut, the plot keeps to its widget


class _TitleFitter(QtCore.QObject):
    """Fits the plot's title to its width at every resize of the plot widget, and
    whenever its y axis (whose labels take part of that width) changes size."""

    def __init__(self, widget: pg.PlotWidget):
        super().__init__(widget)
        self.widget = widget
        widget.installEventFilter(self)
        widget.getPlotItem().getAxis("left").geometryChanged.connect(lambda: fit_title(widget))

    def eventFilter(self, watched, event) -> bool:
        if event.type() == QtCore.QEvent.Type.Resize:
            fit_title(self.widget)
        return False


def book_plot(title: str = "", x_label: str = "", y_label: str = "") -> pg.PlotWidget:
    """A ``PlotWidget`` with a white background, black axes, black title and labels."""
    widget = pg.PlotWidget(background="w")
    item = widget.getPlotItem()
    for name in ("left", "bottom"):
        axis = item.getAxis(name)
        axis.setPen(pg.mkPen("k"))
        axis.setTextPen(pg.mkPen("k"))
        # the curve's own numbers on the ticks: no "y (x0.001)" with ticks of 500 for a drawing of size 1.5
        axis.enableAutoSIPrefix(False)
        # major and minor ticks only: pyqtgraph's third level (ticks at a tenth of the major step) is
        # barely seen at 1 px but costs 40% of the axes' repaint at every step of a pan or zoom
        axis.setStyle(maxTickLevel=1, maxTextLevel=1)
    widget.title_fitter = _TitleFitter(widget)
    if title:
        set_title(widget, title)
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
