"""The side menu (a dock on the right, the page's "menu at the top right"):
degree, open/closed, uniform knots, and read-only n, d and the knot vector.

Its widgets send edits to the document and follow the document's curve (after
an undo too); :meth:`SideMenu.add_group` lets other parts add their own groups.
The groups sit in a scroll area, so a small screen scrolls the menu instead of
cutting it off. The wheel scrolls it over the spin boxes, combo boxes and sliders
too: they take the wheel only while they have the keyboard focus (a click or Tab
gives it), so scrolling never changes the degree, a weight or the grid spacing
that passes under the pointer (:func:`.widgets.guard_wheel`, applied to every
group, :meth:`SideMenu.add_group` included).
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets

from ...core import Curve
from ...core.machining.running_length import CurveLength
from ...document import Change, Document
from ...editing.structure import degree_range, drawing_with_degree, drawing_with_kind, drawing_with_uniform_knots
from .cached_text import CachedPlainText
from ..widgets.boxes import guard_wheel_within, spin_box

__all__ = ["SideMenu", "format_knots"]

#: During a drag the knot vector text follows every move up to this many knots;
#: a longer one (whose text costs milliseconds to set) follows on release.
LIVE_TEXT_LIMIT = 120
#: How often the curve's length follows a drag, in milliseconds.
LENGTH_INTERVAL_MS = 200
#: A drag move that changes more knots than this (the through-points mode moves them all) leaves the
#: knot vector text until the mouse rests this many milliseconds, or until the release: a text of
#: a hundred numbers all changing at every move cannot be read, and setting it costs a millisecond.
MANY_KNOTS = 16
TEXT_REST_MS = 120

MOUSE_HELP = (
    "<b>Mouse</b> (left button): drag a red knot dot left or right; drag a black "
    "pentagon (control point) anywhere; Esc during a drag puts it back. Click a point "
    "or knot to select it, Delete removes it. Double-click the t axis or the curve to "
    "insert a knot (the shape stays); Ctrl+click empty space to add a point. Drag the "
    "cursor line to move t. Drag the background to pan, turn the wheel to zoom (Alt + wheel "
    "over a point: its weight), right-click for the view menu."
)

DEGREE_TIPS = {
    False: "Polynomial degree d; the knots become uniform for the new degree",
    True: "Polynomial degree d; the curve through the points is interpolated anew",
}
CLOSED_TIPS = {
    False: "Closed curve (periodic knots) or open curve (clamped knots)",
    True: "Closed or open curve through the points, interpolated anew",
}


#: A knot vector longer than this is written in rows of ``KNOTS_PER_ROW``.
ONE_ROW_KNOTS = 16
KNOTS_PER_ROW = 6


def format_knots(knots) -> str:
    """The knot vector as the page writes it: ``{0, 0, 0, 1, 2, ..., 8, 8, 8}`` (up to 6 significant digits).

    A long one comes in rows of :data:`KNOTS_PER_ROW` knots (``t_0 .. t_5``, ``t_6 .. t_11``, ...): easier
    to count, and the text box lays out only the rows in view (one long wrapped line cost 0.6 ms a
    drag step at 104 knots, rows 0.2 ms).
    """
    values = [f"{v:.6g}" for v in np.asarray(knots, dtype=float)]
    if len(values) <= ONE_ROW_KNOTS:
        return "{" + ", ".join(values) + "}"
    rows = (", ".join(values[i : i + KNOTS_PER_ROW]) for i in range(0, len(values), KNOTS_PER_ROW))
    return "{" + ",\n ".join(rows) + "}"


class SideMenu(QtWidgets.QDockWidget):
    """Dock with a scrolling column of groups; the first is the curve's structure and facts."""

    def __init__(self, document: Document, parent=None):
        super().__init__("Menu", parent)
        self.setObjectName("sideMenu")
        self.setFeatures(QtWidgets.QDockWidget.DockWidgetFeature.DockWidgetMovable)
        self.document = document
        body = QtWidgets.QWidget()
        self.layout_ = QtWidgets.QVBoxLayout(body)
        scroll = QtWidgets.QScrollArea()
        scroll.setObjectName("sideMenuScroll")
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QtWidgets.QFrame.Shape.NoFrame)
        scroll.setHorizontalScrollBarPolicy(QtCore.Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        scroll.setWidget(body)
        self.scroll_area = scroll
        self.setWidget(scroll)

        structure = QtWidgets.QGroupBox("Curve")
        form = QtWidgets.QFormLayout(structure)
        self.degree_spin = spin_box("degreeSpin", 1, 1, DEGREE_TIPS[False])
        form.addRow("Degree d", self.degree_spin)
        self.closed_toggle = QtWidgets.QCheckBox("Closed")
        self.closed_toggle.setObjectName("closedToggle")
        form.addRow("", self.closed_toggle)
        self.uniform_button = QtWidgets.QPushButton("Uniform knots")
        self.uniform_button.setObjectName("uniformKnotsButton")
        self.uniform_button.setToolTip("Reset the knots to the uniform vector of the current kind")
        form.addRow("", self.uniform_button)
        self.layout_.addWidget(structure)

        facts = QtWidgets.QGroupBox("Knots and points")
        facts_form = QtWidgets.QFormLayout(facts)
        self.n_label = QtWidgets.QLabel()
        self.n_label.setObjectName("nLabel")
        self.d_label = QtWidgets.QLabel()
        self.d_label.setObjectName("dLabel")
        self.domain_label = QtWidgets.QLabel()
        self.domain_label.setObjectName("domainLabel")
        facts_form.addRow("n (points)", self.n_label)
        facts_form.addRow("d (degree)", self.d_label)
        facts_form.addRow("domain", self.domain_label)
        self.length_label = QtWidgets.QLabel()  # the curve's length, live during drags (only the pieces reached)
        self.length_label.setObjectName("lengthLabel")
        self.length_label.setToolTip("The length of the curve, to about 1e-12 of itself (Gauss–Legendre by piece)")
        facts_form.addRow("length", self.length_label)
        self.knot_text = CachedPlainText()  # a drag repaints it at every move: from a pixmap while it is the same
        self.knot_text.setObjectName("knotVectorText")
        self.knot_text.setReadOnly(True)
        self.knot_text.setMinimumHeight(60)
        self.knot_text.setMaximumHeight(110)
        facts_form.addRow(QtWidgets.QLabel("knot vector"))
        facts_form.addRow(self.knot_text)
        self.layout_.addWidget(facts)
        self.layout_.addStretch(1)
        self.mouse_help = QtWidgets.QLabel(MOUSE_HELP)
        self.mouse_help.setObjectName("mouseHelp")
        self.mouse_help.setWordWrap(True)
        self.mouse_help.setStyleSheet("color: #444;")
        self.layout_.addWidget(self.mouse_help)
        guard_wheel_within(body)

        self.degree_spin.valueChanged.connect(self._degree_changed)
        self.closed_toggle.toggled.connect(self._closed_toggled)
        self.uniform_button.clicked.connect(self._uniform_clicked)
        self._shown: Curve | None = None
        self.length = CurveLength(document.curve)
        # during a drag the length follows a few times a second (each update measures the pieces reached again)
        self._length_timer = QtCore.QTimer(self)
        self._length_timer.setSingleShot(True)
        self._length_timer.setInterval(LENGTH_INTERVAL_MS)
        self._length_timer.timeout.connect(lambda: self._update_length(self.document.curve))
        self._text_timer = QtCore.QTimer(self)
        self._text_timer.setSingleShot(True)
        self._text_timer.setInterval(TEXT_REST_MS)
        self._text_timer.timeout.connect(lambda: self._follow(self.document.curve, layout=False))
        self._show_length()
        self._follow(document.curve, force=True)
        self._mode_shown: bool | None = None  # the mode the widgets were last set for
        self._follow_mode(document.fit is not None)
        document.subscribe(self._on_change)

    # -- public -------------------------------------------------------------
    def add_group(self, widget: QtWidgets.QWidget) -> None:
        """Append a group (e.g. a ``QGroupBox``) below the others, above the stretch; its boxes and sliders
        take the wheel only while they have the focus (the wheel scrolls the menu)."""
        self.layout_.insertWidget(self.layout_.count() - 2, widget)
        guard_wheel_within(widget)

    # -- widgets -> document ------------------------------------------------
    def _apply(self, make, label: str) -> None:
        """``make(drawing)`` as one undo step (mode-aware: :mod:`bspline_editor.editing.structure`)."""
        drawing = self.document.drawing
        try:
            self.document.apply_drawing(make(drawing), label)
        except ValueError as exc:  # never corrupt the document; show the old state again
            QtWidgets.QToolTip.showText(self.mapToGlobal(QtCore.QPoint(0, 0)), str(exc), self)
            window = self.window()
            if isinstance(window, QtWidgets.QMainWindow):
                window.statusBar().showMessage(f"{label}: {exc}", 8000)
            self._follow(drawing.curve, force=True)

    def _degree_changed(self, value: int) -> None:
        if value != self.document.curve.degree:
            self._apply(lambda drawing: drawing_with_degree(drawing, value), f"Degree {value}")

    def _closed_toggled(self, checked: bool) -> None:
        if checked != self.document.curve.closed:
            self._apply(lambda drawing: drawing_with_kind(drawing, checked), "Close curve" if checked else "Open curve")

    def _uniform_clicked(self) -> None:
        self._apply(drawing_with_uniform_knots, "Uniform knots")

    # -- document -> widgets ------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        self._follow_mode(change.drawing.fit is not None)
        if change.diff.empty:
            return
        self._follow_length(change)
        if change.kind == "preview" and len(change.curve.knots) > LIVE_TEXT_LIMIT:
            return  # a long knot vector's text follows on release (the plot shows the dragged value)
        if change.kind == "preview" and not change.diff.layout and change.diff.knots.size > MANY_KNOTS:
            self._text_timer.start()  # (again: it waits for the mouse to rest)
            return
        self._text_timer.stop()
        self._follow(change.curve, layout=change.diff.layout, knots=change.diff.knots_moved)

    def _follow_length(self, change: Change) -> None:
        if change.kind == "preview" and not change.curves.active:
            if not self._length_timer.isActive():
                self._length_timer.start()
            return
        self._length_timer.stop()
        known = self.length.curve is change.previous and not change.curves.active  # the diff is from the one shown
        self._update_length(change.curve, change.diff if known else None)

    def _update_length(self, curve: Curve, diff=None) -> None:
        """The length of ``curve``: only the pieces that changed since the one shown are measured again
        (``diff``: the change from it, when known; else it is worked out from the two curves)."""
        self.length = self.length.updated(curve, diff)
        self._show_length()

    def _show_length(self) -> None:
        text = f"{self.length.total:.6g}"
        if text != self.length_label.text():  # the same text: no new layout of the label and the form
            self.length_label.setText(text)

    def _follow_mode(self, through_points: bool) -> None:
        """In the through-points mode the knots come from the data: no uniform knots; degree and kind re-interpolate.
        (Set when the mode changes only: three widgets' tooltips set at every move of a drag cost 0.15 ms.)"""
        if self._mode_shown == through_points:
            return
        self._mode_shown = through_points
        self.uniform_button.setEnabled(not through_points)
        self.degree_spin.setToolTip(DEGREE_TIPS[through_points])
        self.closed_toggle.setToolTip(CLOSED_TIPS[through_points])

    def _follow(self, curve: Curve, force: bool = False, layout: bool = True, knots: bool = True) -> None:
        old, self._shown = self._shown, curve
        if force or (layout and (old is None or (old.degree, old.closed, old.n) != (curve.degree, curve.closed, curve.n))):
            lo, hi = degree_range(curve)
            for widget in (self.degree_spin, self.closed_toggle):
                widget.blockSignals(True)
            self.degree_spin.setRange(lo, hi)
            self.degree_spin.setValue(curve.degree)
            self.closed_toggle.setChecked(curve.closed)
            for widget in (self.degree_spin, self.closed_toggle):
                widget.blockSignals(False)
            self.n_label.setText(str(curve.n))
            self.d_label.setText(str(curve.degree))
        if force or knots:
            lo, hi = curve.domain
            d, N = curve.degree, len(curve.coefficients)
            self.domain_label.setText(f"[t<sub>{d}</sub>, t<sub>{N}</sub>] = [{lo:.6g}, {hi:.6g}]")
            self.knot_text.replace_text(format_knots(curve.knots))
