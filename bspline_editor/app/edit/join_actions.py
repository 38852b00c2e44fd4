"""The Edit menu's joins: Join… (the active curve's end matched to another curve's end with G0–G3),
Blend… (a new curve between two ends, G1–G3), Merge with… (two curves that meet become one),
Split at cursor (the active curve cut at the parameter cursor's t) and Split at… (cut where a click
on the active curve is nearest).

Each is one undo step of the document (the rules in :mod:`bspline_editor.editing.joins`); what the
core refuses (a gap, a degree too low, a t at an end) is said in the status bar and changes
nothing. The choices are asked through hooks that tests replace (:meth:`JoinActions.ask_join`,
:meth:`~JoinActions.ask_blend`, :meth:`~JoinActions.ask_merge`); while a dialog is open, the
result is previewed in the curve plot as a thin dashed line (``joinPreview``), and the two ends it
joins are marked with small filled squares (``joinChosenEnds``) until the dialog closes.

The dialogs are not modal: while one is open the curve plot picks ends (a :class:`.PlotPicker`:
the end nearest the mouse is ringed, a left click sets it in the dialog and the preview follows),
as a CAD program's "pick the end". The dialog works on the drawing it opened with, so a change of
the document meanwhile (an edit elsewhere in the window, an Undo) cancels it, saying so. Split at…
is a one-shot pick: the nearest point of the active curve within a few pixels is ringed, a click
there splits the curve at that t (:func:`~bspline_editor.editing.nearest.nearest_parameter`); Esc
(:meth:`JoinActions.cancel_pick`) ends a pick or closes the dialog.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6 import QtCore, QtGui, QtWidgets

from ...document import Change
from ...drawing import Drawing
from ...editing import joins
from ...editing.end_picking import PICK_PX, curve_ends, nearest_end
from ...editing.nearest import dense_parameters, nearest_parameter
from ..plots.palette import cosmetic_pen
from ..widgets.menus import add_action
from .join_dialogs import JoinChoice, JoinDialog, chosen_end_points, nearest_ends
from .plot_picker import PlotPicker

__all__ = ["JoinActions", "join_arguments", "joined_drawing"]

#: The preview's colour (a dark orange, apart from the curve palette's blues and greens).
PREVIEW_COLOUR = (200, 90, 0)


def join_arguments(drawing: Drawing, choice: JoinChoice) -> tuple:
    """``(moving, moving_end, other, other_end, continuity, keep)`` of the join ``choice`` asks for."""
    a = drawing.active
    if choice.moves == "other":
        return choice.other, choice.other_end, a, choice.active_end, choice.continuity, "other"
    keep = "both" if choice.moves == "both" else "other"
    return a, choice.active_end, choice.other, choice.other_end, choice.continuity, keep


def joined_drawing(kind: str, drawing: Drawing, choice: JoinChoice) -> Drawing:
    """The drawing after ``kind`` (``"join"``, ``"blend"``, ``"merge"``) with ``choice`` (``ValueError`` if refused)."""
    a = drawing.active
    if kind == "join":
        return joins.joined(drawing, *join_arguments(drawing, choice))
    if kind == "blend":
        return joins.blended(drawing, a, choice.active_end, choice.other, choice.other_end, choice.continuity, choice.bulge)
    return joins.merged(drawing, a, choice.other)


class JoinActions(QtCore.QObject):
    """The joins in the Edit ``menu`` on ``document``; messages go to ``status_bar``; ``cursor_t()`` is the
    parameter cursor's t; ``curve_view`` (optional) shows the preview. ``parent`` owns the dialogs."""

    def __init__(self, document, menu: QtWidgets.QMenu, parent: QtWidgets.QWidget, status_bar, cursor_t, curve_view=None):
        super().__init__(parent)
        self.document = document
        self.parent_widget = parent
        self.status_bar = status_bar
        self.cursor_t = cursor_t
        self.preview = None
        self.dialog = None  # the Join / Blend / Merge dialog while it is open
        self.picker = PlotPicker(curve_view, self) if curve_view is not None else None
        if curve_view is not None:
            self.preview = pg.PlotDataItem(pen=cosmetic_pen(PREVIEW_COLOUR, 1.0, QtCore.Qt.PenStyle.DashLine))
            self.preview.setObjectName("joinPreview")
            self.preview.setZValue(50)
            self.preview.hide()
            curve_view.add_item(self.preview, ignore_bounds=True)
            self.chosen_ends = pg.ScatterPlotItem(
                size=8, symbol="s", pen=cosmetic_pen(PREVIEW_COLOUR, 1.0), brush=QtGui.QBrush(QtGui.QColor(*PREVIEW_COLOUR)),
                pxMode=True,
            )
            self.chosen_ends.setObjectName("joinChosenEnds")
            self.chosen_ends.setZValue(59)  # under the pick ring
            self.chosen_ends.hide()
            curve_view.add_item(self.chosen_ends, ignore_bounds=True)
        menu.addSeparator()

        def action(name, text, slot, tip):
            act = add_action(menu, parent, text, slot, (), tip)
            act.setObjectName(name)
            return act

        self.join_action = action(
            "joinAction", "&Join…", self.join,
            "Move the active curve's end onto another curve's end with G0–G3 (G_k moves k + 1 control points)",
        )
        self.blend_action = action("blendAction", "&Blend…", self.blend, "Add a curve between two ends with G1–G3 at both")
        self.merge_action = action("mergeAction", "&Merge with…", self.merge, "Make the active curve and one it meets one curve")
        self.split_action = action(
            "splitAction", "&Split at cursor", self.split_at_cursor, "Cut the active curve in two at the parameter cursor's t"
        )
        self.split_pick_action = action(
            "splitAtClickAction", "Split &at…", self.split_at_click, "Click on the active curve where to cut it in two (Esc cancels)"
        )
        self.split_pick_action.setEnabled(self.picker is not None)
        document.subscribe(self._on_change)
        self._update()

    # -- hooks (tests replace them) ---------------------------------------------
    def ask_join(self, drawing: Drawing, default: JoinChoice) -> JoinChoice | None:
        return self._ask("join", drawing, default)

    def ask_blend(self, drawing: Drawing, default: JoinChoice) -> JoinChoice | None:
        return self._ask("blend", drawing, default)

    def ask_merge(self, drawing: Drawing, default: JoinChoice) -> JoinChoice | None:
        return self._ask("merge", drawing, default)

    def _ask(self, kind: str, drawing: Drawing, default: JoinChoice) -> JoinChoice | None:
        """Show the dialog (not modal: the plot picks ends meanwhile) and wait until it is closed."""
        dialog = JoinDialog(kind, drawing, default, self.parent_widget)
        dialog.setModal(False)
        dialog.choiceChanged.connect(lambda choice: self.show_preview(kind, drawing, choice))
        dialog.choiceChanged.connect(lambda choice: self._mark_ends(kind, drawing, choice))
        self.show_preview(kind, drawing, dialog.choice())
        self._mark_ends(kind, drawing, dialog.choice())
        loop = QtCore.QEventLoop()
        dialog.finished.connect(loop.quit)
        self.dialog = dialog
        self._update()
        self._pick_ends(drawing, dialog)
        try:
            dialog.show()
            self._place(dialog)
            loop.exec()  # as QDialog.exec does, without blocking the window
            accepted = dialog.result() == QtWidgets.QDialog.DialogCode.Accepted
            return dialog.choice() if accepted and self.document.drawing is drawing else None
        finally:
            self.dialog = None
            if self.picker is not None:
                self.picker.stop()
            self.hide_preview()
            dialog.hide()
            dialog.deleteLater()
            self._update()

    def _place(self, dialog: JoinDialog) -> None:
        """Put the dialog at the window's top right, over the side menu, where it hides least of the curve plot."""
        parent = self.parent_widget
        if parent is None or not parent.isVisible():
            return
        dialog.adjustSize()
        corner = parent.mapToGlobal(QtCore.QPoint(parent.width(), 0))
        dialog.move(max(corner.x() - dialog.frameGeometry().width() - 16, 0), corner.y() + 64)

    def _pick_ends(self, drawing: Drawing, dialog: JoinDialog) -> None:
        """Clicks on the curve plot pick the dialog's ends (the other curves' before the active one's where they lie
        on each other)."""
        if self.picker is None:
            return
        others = [i for i in range(len(drawing.curves)) if i != drawing.active]
        ends = curve_ends(drawing, others + [drawing.active])

        def find(xy, pixel):
            label = nearest_end(ends, xy, pixel)
            return None if label is None else (label, ends.point(label))

        def picked(label) -> None:
            index, end = label
            refused = not dialog.pick_end(index, end) or (self.preview is not None and not self.preview.isVisible())
            if not refused:  # (a refusal of the preview says why in the status bar: kept)
                self._message(f"Picked the {end} of {drawing.curves[index].name}")

        def missed(_xy) -> None:
            self._message("Click nearer a curve's end (it is ringed when the mouse is near)")

        self.picker.start(find, picked, missed)

    def cancel_pick(self) -> bool:
        """Esc: close the open dialog or end Split at…; True if there was one."""
        if self.dialog is not None:
            self.dialog.reject()
            return True
        if self.picker is not None and self.picker.active:
            self.picker.stop()
            self._message("Split at… cancelled")
            self._update()
            return True
        return False

    # -- the preview ----------------------------------------------------------------
    def show_preview(self, kind: str, drawing: Drawing, choice: JoinChoice) -> bool:
        """Draw the curves ``kind`` with ``choice`` would change or add (nothing where it is refused; the
        refusal is said in the status bar). True when there is a preview."""
        if self.preview is None:
            return False
        try:
            new = joined_drawing(kind, drawing, choice)
        except ValueError as exc:
            self.preview.hide()
            self.status_bar.showMessage(str(exc), 8000)
            return False
        old = {entry.key: entry.curve for entry in drawing.curves}
        changed = [e.curve for e in new.curves if old.get(e.key) is not e.curve]
        xy, connect = [], []
        for curve in changed:
            p = curve.evaluate(dense_parameters(curve, 32))
            xy.append(p)
            c = np.ones(len(p), dtype=bool)
            c[-1] = False  # no line from one curve to the next
            connect.append(c)
        if not xy:
            self.preview.hide()
            return False
        p = np.concatenate(xy)
        self.preview.setData(p[:, 0], p[:, 1], connect=np.concatenate(connect))
        self.preview.show()
        self.status_bar.clearMessage()
        return True

    def hide_preview(self) -> None:
        if self.preview is not None:
            self.preview.hide()
            self.preview.setData([], [])
            self.chosen_ends.hide()

    def _mark_ends(self, kind: str, drawing: Drawing, choice: JoinChoice) -> None:
        """Mark the two ends ``choice`` joins (the marks stay while the dialog is open)."""
        if self.preview is None:
            return
        p = chosen_end_points(kind, drawing, choice)
        self.chosen_ends.setData(p[:, 0], p[:, 1])
        self.chosen_ends.show()

    # -- the actions ------------------------------------------------------------------
    def _message(self, text: str) -> None:
        self.status_bar.showMessage(text, 8000)

    def _run(self, do, done: str) -> bool:
        try:
            do()
        except ValueError as exc:
            self._message(str(exc))
            return False
        self._message(done)
        return True

    def _chosen(self, ask, choice):
        drawing = self.document.drawing
        if self.dialog is not None or (self.picker is not None and self.picker.active):
            self._message("Finish the pick in progress first (Esc cancels it)")
            return None
        if len(drawing.curves) < 2:
            self._message("The drawing has one curve: add another to join it to (Edit ▸ New curve)")
            return None
        return ask(drawing, nearest_ends(drawing)) if choice is None else choice

    def join(self, choice: JoinChoice | None = None) -> bool:
        """Join the active curve to another (asked for when ``choice`` is ``None``)."""
        choice = self._chosen(self.ask_join, choice)
        if choice is None:
            return False
        arguments = join_arguments(self.document.drawing, choice)
        return self._run(lambda: self.document.join_curves(*arguments), f"Joined with G{choice.continuity}")

    def blend(self, choice: JoinChoice | None = None) -> bool:
        """Add a blend curve from the active curve's end to another's (asked for when ``choice`` is ``None``)."""
        choice = self._chosen(self.ask_blend, choice)
        if choice is None:
            return False
        a = self.document.drawing.active
        return self._run(
            lambda: self.document.blend_curves(a, choice.active_end, choice.other, choice.other_end, choice.continuity, choice.bulge),
            f"Added a G{choice.continuity} blend",
        )

    def merge(self, choice: JoinChoice | None = None) -> bool:
        """Merge the active curve with another it meets (asked for when ``choice`` is ``None``)."""
        choice = self._chosen(self.ask_merge, choice)
        if choice is None:
            return False
        a = self.document.drawing.active
        return self._run(lambda: self.document.merge_curves(a, choice.other), "Merged the two curves into one")

    def split_at_cursor(self, t: float | None = None) -> bool:
        """Split the active curve at ``t`` (the parameter cursor's when ``None``)."""
        t = self.cursor_t() if t is None else t
        doc = self.document
        return self._run(lambda: doc.split_curve(doc.drawing.active, t), f"Split at t = {float(t):.6g}")

    def split_at_click(self) -> bool:
        """Split at…: the next click on the active curve splits it at the nearest t (Esc cancels); False if the pick
        could not start."""
        if self.picker is None or self.dialog is not None or self.picker.active:
            return False
        self.picker.start(self._point_on_active, self._split_picked, self._split_missed)
        self.status_bar.showMessage("Split at: click on the active curve where to cut it (Esc cancels)")
        self._update()
        return True

    def _point_on_active(self, xy, pixel):
        """``(t, C(t))`` of the active curve's point nearest ``xy`` if it lies within the pick radius, else ``None``."""
        drawing = self.document.drawing
        if not drawing.entry.visible:
            return None
        curve = drawing.curve
        t, distance = nearest_parameter(curve, xy, pixel)
        if distance > PICK_PX:
            return None
        return t, curve.evaluate(np.array([t]))[0]

    def _split_picked(self, t: float) -> None:
        doc = self.document
        name = doc.drawing.entry.name
        x, y = doc.curve.evaluate(np.array([t]))[0]
        if self._run(lambda: doc.split_curve(doc.drawing.active, t), f"Split {name} at t = {t:.6g}, at ({x:.6g}, {y:.6g})"):
            self.picker.stop()
            self._update()
        # a refusal (a t at an end) is said in the status bar; the pick goes on

    def _split_missed(self, _xy) -> None:
        self.status_bar.showMessage("Split at: click on the active curve (it is ringed when the mouse is near; Esc cancels)")

    # -- state --------------------------------------------------------------------
    def _on_change(self, change: Change) -> None:
        if self.dialog is not None and change.kind != "saved":
            self.dialog.reject()  # it chose on the drawing it opened with
            self._message(f"The drawing changed: {self.dialog.windowTitle()} cancelled")
        if change.kind != "preview":
            self._update()

    def _update(self) -> None:
        """Join, Blend, Merge need a second curve; no new pick or dialog while one is open."""
        free = self.dialog is None and not (self.picker is not None and self.picker.active)
        several = len(self.document.drawing.curves) > 1
        for act in (self.join_action, self.blend_action, self.merge_action):
            act.setEnabled(several and free)
        self.split_action.setEnabled(free)
        self.split_pick_action.setEnabled(free and self.picker is not None)
