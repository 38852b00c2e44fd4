"""The through-points mode in the window: the curve interpolates data points the user edits.

The mode is the document's state, not the window's: a drawing with data
(:class:`~bspline_editor.drawing.ThroughPoints`) is in the mode, one without is
not. So undo, redo, open and save take the mode along, and everything here
follows the document's changes:

* the side-menu group (:class:`.panel.ThroughPointsPanel`) and the items
  (:class:`.items.ThroughPointsItems`) show the data, their parameters and, on
  request, the curves of the other parametrizations;
* the curve view greys its control points and stops their drags by itself
  (it reads ``change.drawing`` too).

What the user does becomes one document step each, by the Qt-free rules of
:mod:`bspline_editor.editing.through_points`: switching the mode, choosing the
parametrization, "Edit control points", adding or deleting a data point (the
click gestures route clicks here while the mode is on), a whole data-point drag
(:class:`~bspline_editor.editing.through_points.DataPointDrag`). A refusal goes
to the status bar and changes nothing.

Edits of the curve itself (a knot drag, inserting a knot, elevating the degree)
are allowed in the mode; they leave it, as ``Document.apply`` does, and the
status bar says so after the edit's own message.
"""

from __future__ import annotations

from contextlib import contextmanager

from PySide6 import QtCore, QtWidgets

from ...document import Change
from ...editing import through_points as rules
from ...notation import subscript
from .items import ThroughPointsItems
from .panel import ThroughPointsPanel

__all__ = ["ThroughPointsMode", "LEFT_MODE"]

LEFT_MODE = (
    "the curve left the through-points mode: its control points are edited now "
    "(Undo brings the data points back)"
)


class ThroughPointsMode(QtCore.QObject):
    """The mode's controller on ``document``: ``panel`` (for the side menu), ``items`` (drawn in
    ``curve_view`` and ``basis_view``), and the actions; messages go to ``status_bar``."""

    def __init__(self, document, curve_view, basis_view, status_bar: QtWidgets.QStatusBar, parent=None):
        super().__init__(parent)
        self.document = document
        self.basis_view = basis_view
        self.status_bar = status_bar
        self.panel = ThroughPointsPanel()
        self.items = ThroughPointsItems(curve_view, basis_view)
        self.gesture: rules.DataPointDrag | None = None
        self._quiet = False  # a step that replaces the data on purpose (Edit control points, an import): no note
        p = self.panel
        p.mode_combo.currentIndexChanged.connect(lambda index: self.set_mode(index == 1))
        p.parametrization_combo.currentTextChanged.connect(self.set_parametrization)
        p.compare_toggle.toggled.connect(self.set_compare)
        p.edit_button.clicked.connect(self.edit_control_points)
        markers = self.items.data_markers
        markers.dragStarted.connect(self._drag_started)
        markers.dragMoved.connect(self._drag_moved)
        markers.dragFinished.connect(self._drag_finished)
        self._show(self.document.drawing)
        self.document.subscribe(self._on_change)

    # -- state --------------------------------------------------------------
    @property
    def active(self) -> bool:
        """True while the document's curve is the interpolant of data points."""
        return self.document.fit is not None

    @property
    def compare(self) -> bool:
        return self.panel.compare_toggle.isChecked()

    def show_status(self, message: str) -> None:
        self.status_bar.showMessage(message, 8000)

    def _step(self, make, label: str) -> bool:
        """``make(drawing)`` as one undo step; a ``ValueError`` goes to the status bar and changes nothing."""
        try:
            self.document.apply_drawing(make(self.document.drawing), label)
        except ValueError as exc:
            self.show_status(f"{label}: {exc}")
            self._show(self.document.drawing)  # the widgets show the document's state again
            return False
        return True

    # -- actions ------------------------------------------------------------
    def set_mode(self, through: bool) -> bool:
        """Switch to the through-points mode (data at the Greville abscissae) or back to control points."""
        if through == self.active:
            return True
        if not through:
            return self.edit_control_points()
        kind = self.panel.parametrization_combo.currentText()
        if self._step(lambda d: rules.start(d, kind), "Through points"):
            self.basis_view.show_domain()  # the data's parameters: the domain is [0, 1] now
            self.show_status(f"Through points: the curve interpolates {self.document.curve.n} data points ({kind} parameters)")
            return True
        return False

    def set_parametrization(self, kind: str) -> bool:
        """Interpolate the same data with ``kind`` parameters (uniform, chordal or centripetal)."""
        fit = self.document.fit
        if fit is None or fit.parametrization == kind:
            return fit is not None
        return self._step(lambda d: rules.refit(d, parametrization=kind), f"Parameters: {kind}")

    def set_compare(self, on: bool) -> None:
        """Draw (or not) the curves of the other two parametrizations; a view setting, not an edit."""
        if self.panel.compare_toggle.isChecked() != bool(on):
            self.panel.compare_toggle.setChecked(bool(on))  # comes back here through the signal
            return
        drawing = self.document.drawing
        self.items.show_compare(rules.other_interpolants(drawing) if on and drawing.fit is not None else {})
        self.panel.legend.setVisible(bool(on) and drawing.fit is not None)

    @contextmanager
    def leaving_on_purpose(self):
        """Steps made inside leave the mode on purpose (Edit control points, importing points): no "left the mode" note."""
        quiet, self._quiet = self._quiet, True
        try:
            yield
        finally:
            self._quiet = quiet

    def edit_control_points(self) -> bool:
        """Keep the curve, drop the data: its control points are edited from now on (one undo step)."""
        if not self.active:
            return False
        with self.leaving_on_purpose():
            done = self._step(rules.edit_control_points, "Edit control points")
        if done:
            self.show_status("Edit control points: the same curve, its control points can be dragged now")
        return done

    # -- data points (the click gestures call these while the mode is on) -----------
    def marker_near(self, scene_pos) -> int | None:
        """The data point drawn near ``scene_pos`` (within the pick radius), or ``None``."""
        return self.items.marker_near(scene_pos) if self.active else None

    def position(self, index: int):
        """Where data point ``index`` is, ``(x, y)``."""
        return self.document.fit.points[index]

    def count(self) -> int:
        fit = self.document.fit
        return 0 if fit is None else len(fit.points)

    def add_point(self, xy) -> int | None:
        """A new data point at ``xy`` (after the nearer end, or into the nearest leg when closed); its index."""
        try:
            drawing, k = rules.with_added_point(self.document.drawing, xy)
            self.document.apply_drawing(drawing, "Add data point")
        except ValueError as exc:
            self.show_status(f"Add data point: {exc}")
            return None
        self.show_status(f"Added data point q{subscript(k)}; {self.count()} data points")
        return k

    def delete_point(self, index: int) -> bool:
        """Remove data point ``index``; refused (with a message) below ``d + 1`` data points."""
        if self._step(lambda d: rules.with_deleted_point(d, index), f"Delete data point q{index}"):
            self.show_status(f"Deleted data point q{subscript(index)}; {self.count()} data points")
            return True
        return False

    # -- the drag of a data point --------------------------------------------------
    def _drag_started(self, index: int, x: float, y: float) -> None:
        try:
            self.gesture = rules.DataPointDrag(self.document, index, (x, y))
        except ValueError:
            self.gesture = None

    def _drag_moved(self, index: int, x: float, y: float) -> None:
        gesture = self.gesture
        if gesture is not None and gesture.active:
            gesture.move((x, y))
            if gesture.problem:
                self.show_status(f"{gesture.label}: {gesture.problem}; the curve stays as it was")

    def _drag_finished(self, index: int) -> None:
        gesture, self.gesture = self.gesture, None
        if gesture is not None:
            gesture.finish()

    # -- document -> view -------------------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if change.kind == "saved":
            return
        new, old = change.drawing, change.previous_drawing
        left = new.fit is None and old is not None and old.fit is not None and not change.curves.active
        if left and change.kind == "edit" and change.label:
            if not self._quiet:  # a direct edit of the curve (not another curve made active): say so after the edit's own message
                label = change.label
                QtCore.QTimer.singleShot(0, self, lambda: self.show_status(f"{label}: {LEFT_MODE}"))
        if new.fit is old.fit and (change.diff.empty or new.fit is None) and change.kind != "replace":
            return  # the same data (or still none: outside the mode an edit of the curve shows nothing here)
        self._show(new)

    def _show(self, drawing) -> None:
        fit = drawing.fit
        through = fit is not None
        kind = fit.parametrization if through else self.panel.parametrization_combo.currentText()
        self.panel.show_mode(through, kind, len(fit.points) if through else 0)
        if not through:
            self.items.clear()
            return
        self.items.show_data(fit.points)
        self.items.show_parameters(rules.data_parameters(drawing))
        self.items.show_compare(rules.other_interpolants(drawing) if self.compare else {})
