"""The dialogs of Edit ▸ Join…, Blend… and Merge with…: the other curve, the two ends, the continuity,
which curve moves (Join) and the bulges (Blend), chosen in combo and spin boxes, or the curve and the end
picked by a click on the curve plot (:meth:`JoinDialog.pick_end`; the dialog is not modal, so the plot
takes clicks while it is open).

A :class:`JoinChoice` is what the user chose; :func:`nearest_ends` the default (the active curve's end
nearest to another curve's nearest end). :class:`JoinDialog` says every change of the choice
(``choiceChanged``), so that the window can preview the result while it is open.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from PySide6 import QtCore, QtWidgets

from ...drawing import Drawing
from ..widgets.boxes import ok_cancel_buttons

__all__ = ["JoinChoice", "JoinDialog", "KINDS", "MOVES", "nearest_ends"]

#: The three dialogs: their titles and the continuities they offer.
KINDS = {"join": ("Join curves", (0, 1, 2, 3)), "blend": ("Blend curves", (1, 2, 3)), "merge": ("Merge curves", ())}
#: Which curve a join moves: the value, and what the dialog says.
MOVES = (("active", "the active curve"), ("other", "the other curve"), ("both", "both, half way each"))
END_TEXT = (("start", "start (t = first knot)"), ("end", "end (t = last knot)"))


@dataclass(frozen=True)
class JoinChoice:
    """The other curve's index ``other``, the active curve's end ``active_end`` and the other's ``other_end``
    (``"start"`` / ``"end"``), the ``continuity`` (0–3), which curve ``moves`` (Join: ``"active"``,
    ``"other"``, ``"both"``) and the blend's ``bulge`` (at the active curve's end, at the other's)."""

    other: int
    active_end: str = "end"
    other_end: str = "start"
    continuity: int = 2
    moves: str = "active"
    bulge: tuple[float, float] = (1.0, 1.0)


def _ends(curve) -> np.ndarray:
    lo, hi = curve.domain
    return curve.evaluate(np.array([lo, hi]))


def chosen_end_points(kind: str, drawing: Drawing, choice: JoinChoice) -> np.ndarray:
    """Where the two ends ``choice`` names lie, shape ``(2, 2)``: the active curve's, then the other's
    (for ``"merge"``, whose dialog names no ends, the two that lie nearest each other)."""
    if kind == "merge":
        choice = nearest_ends(drawing, choice.other) or choice
    mine, theirs = _ends(drawing.curve), _ends(drawing.curves[choice.other].curve)
    return np.array([mine[int(choice.active_end == "end")], theirs[int(choice.other_end == "end")]])


def nearest_ends(drawing: Drawing, other: int | None = None) -> JoinChoice | None:
    """The pair of ends, one of the active curve and one of ``other`` (of any other curve when ``None``), that
    lie nearest each other, as a choice (``None`` when the drawing has one curve)."""
    active = drawing.active
    candidates = [i for i in range(len(drawing.curves)) if i != active] if other is None else [other]
    if not candidates:
        return None
    mine = _ends(drawing.curve)
    best = None
    for i in candidates:
        theirs = _ends(drawing.curves[i].curve)
        gaps = np.hypot(*(mine[:, None, :] - theirs[None, :, :]).transpose(2, 0, 1))  # (2, 2): mine x theirs
        a, b = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
        if best is None or gaps[a, b] < best[0]:
            best = (float(gaps[a, b]), i, ("start", "end")[a], ("start", "end")[b])
    return JoinChoice(best[1], best[2], best[3])


class JoinDialog(QtWidgets.QDialog):
    """The dialog of ``kind`` (``"join"``, ``"blend"`` or ``"merge"``) on ``drawing``, set to ``choice`` at first.

    Its boxes: ``otherCurveCombo``, ``activeEndCombo``, ``otherEndCombo``, ``continuityCombo``,
    ``movesCombo`` (Join), ``bulgeActiveSpin`` and ``bulgeOtherSpin`` (Blend). Picking another curve
    sets the ends to that curve's nearest pair. :meth:`choice` is what the boxes say.
    """

    choiceChanged = QtCore.Signal(object)

    def __init__(self, kind: str, drawing: Drawing, choice: JoinChoice, parent=None):
        super().__init__(parent)
        title, levels = KINDS[kind]
        self.setWindowTitle(title)
        self.setObjectName(f"{kind}Dialog")
        self.kind, self.drawing = kind, drawing
        self._others = [i for i in range(len(drawing.curves)) if i != drawing.active]
        form = QtWidgets.QFormLayout(self)
        form.addRow(QtWidgets.QLabel(f"Active curve: {drawing.entry.name}"))
        hint = "Or click near a curve's end in the plot" if kind != "merge" else "Or click near the other curve's end in the plot"
        self.pick_hint = QtWidgets.QLabel(f"<i>{hint}</i>")
        self.pick_hint.setObjectName("pickHint")
        form.addRow(self.pick_hint)
        self.other_combo = self._combo("otherCurveCombo", [(i, drawing.curves[i].name) for i in self._others])
        form.addRow("Other curve:", self.other_combo)
        self.active_end_combo = self.other_end_combo = self.continuity_combo = self.moves_combo = None
        self.bulge_spins = ()
        if kind != "merge":
            self.active_end_combo = self._combo("activeEndCombo", END_TEXT)
            self.other_end_combo = self._combo("otherEndCombo", END_TEXT)
            self.continuity_combo = self._combo("continuityCombo", [(k, f"G{k}") for k in levels])
            self.continuity_combo.setToolTip("G0: the ends meet; G1: and the tangents agree; G2: and the curvatures; G3: and their rates")
            form.addRow("End of the active curve:", self.active_end_combo)
            form.addRow("End of the other curve:", self.other_end_combo)
            form.addRow("Continuity:", self.continuity_combo)
        if kind == "join":
            self.moves_combo = self._combo("movesCombo", MOVES)
            form.addRow("Moves:", self.moves_combo)
        if kind == "blend":
            self.bulge_spins = (self._spin("bulgeActiveSpin"), self._spin("bulgeOtherSpin"))
            form.addRow("Bulge at the active curve:", self.bulge_spins[0])
            form.addRow("Bulge at the other curve:", self.bulge_spins[1])
        buttons = ok_cancel_buttons(self)
        form.addRow(buttons)
        self._setting = False
        self.set_choice(choice)
        self.other_combo.currentIndexChanged.connect(self._other_picked)
        for box in (self.active_end_combo, self.other_end_combo, self.continuity_combo, self.moves_combo):
            if box is not None:
                box.currentIndexChanged.connect(self._changed)
        for spin in self.bulge_spins:
            spin.valueChanged.connect(self._changed)

    def _combo(self, name: str, items) -> QtWidgets.QComboBox:
        box = QtWidgets.QComboBox()
        box.setObjectName(name)
        for data, text in items:
            box.addItem(text, data)
        return box

    def _spin(self, name: str) -> QtWidgets.QDoubleSpinBox:
        spin = QtWidgets.QDoubleSpinBox()
        spin.setObjectName(name)
        spin.setRange(0.05, 10.0)
        spin.setSingleStep(0.1)
        spin.setDecimals(2)
        spin.setToolTip("The end tangent's length, in chords between the two ends")
        return spin

    @staticmethod
    def _select(box, value) -> None:
        if box is not None:
            index = box.findData(value)
            box.setCurrentIndex(max(index, 0))

    def set_choice(self, choice: JoinChoice) -> None:
        """Set every box to ``choice`` (one ``choiceChanged`` after)."""
        self._setting = True
        try:
            self._select(self.other_combo, choice.other)
            self._select(self.active_end_combo, choice.active_end)
            self._select(self.other_end_combo, choice.other_end)
            self._select(self.continuity_combo, choice.continuity)
            self._select(self.moves_combo, choice.moves)
            for spin, value in zip(self.bulge_spins, choice.bulge):
                spin.setValue(value)
        finally:
            self._setting = False
        self._changed()

    def choice(self) -> JoinChoice:
        """What the boxes say."""

        def data(box, default):
            return default if box is None else box.currentData()

        bulge = tuple(spin.value() for spin in self.bulge_spins) or (1.0, 1.0)
        return JoinChoice(
            int(self.other_combo.currentData()),
            data(self.active_end_combo, "end"),
            data(self.other_end_combo, "start"),
            int(data(self.continuity_combo, 2)),
            data(self.moves_combo, "active"),
            bulge,
        )

    def pick_end(self, index: int, end: str) -> bool:
        """A click picked curve ``index``'s ``end``: the active curve's sets the active end, another's sets the
        other curve and its end (Merge: the other curve). False (nothing changes) for a curve not offered."""
        current = self.choice()
        if index == self.drawing.active:
            if self.active_end_combo is None:
                return False
            self.set_choice(replace(current, active_end=end))
            return True
        if index not in self._others:
            return False
        self.set_choice(replace(current, other=index, other_end=end))
        return True

    def _other_picked(self, _index=None) -> None:
        if self._setting:
            return  # (set_choice sets the ends itself)
        nearest = nearest_ends(self.drawing, int(self.other_combo.currentData()))
        current = self.choice()
        self.set_choice(replace(current, active_end=nearest.active_end, other_end=nearest.other_end))

    def _changed(self, *_args) -> None:
        if not self._setting:
            self.choiceChanged.emit(self.choice())
