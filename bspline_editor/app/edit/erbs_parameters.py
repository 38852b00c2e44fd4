"""The side menu's "Blending spline" group: the intrinsic parameters α, β, γ, λ of ``B``.

``φ(t) = exp(−β |t − λ|^{α(1+γ)} / (t (1 − t)^γ)^α)``, ``B(t) = ∫₀ᵗ φ / ∫₀¹ φ``
(Dechevsky, Lakså & Bang, "Expo-rational B-splines", 2006; the defaults α = β = γ = 1,
λ = ½). The boxes (``erbsAlpha``, ``erbsBeta``, ``erbsGamma``, ``erbsLambda``) show the
active blending spline's values and are enabled only while the active curve is one.
A new value (Enter, an arrow, the focus leaving the box) is one undo step of the
document: the blend, its B-spline approximation and the basis plot's ``B_k`` follow at
once. A value the core refuses (λ must lie strictly between 0 and 1) is said in the
status bar and the box shows the value again.
"""

from __future__ import annotations

from PySide6 import QtWidgets

from ...core.erbs.approximation import bspline_of_erbs
from ...document import Change
from ..widgets.boxes import double_spin_box

__all__ = ["ErbsParameters", "PARAMETERS"]

#: (keyword, label, object name, minimum, maximum, step, tip) of each box.
PARAMETERS = (
    ("alpha", "α", "erbsAlpha", 1e-3, 50.0, 0.1, "α > 0: the power of the kernel's exponent (steeper B for larger α)"),
    ("beta", "β", "erbsBeta", 1e-3, 100.0, 0.1, "β > 0: the kernel's factor (a steeper B for larger β)"),
    ("gamma", "γ", "erbsGamma", 0.0, 50.0, 0.1, "γ ≥ 0: the kernel's asymmetry towards t = 1"),
    ("lam", "λ", "erbsLambda", 1e-3, 1 - 1e-3, 0.05, "0 < λ < 1: where the kernel φ is largest, B rises fastest"),
)


class ErbsParameters(QtWidgets.QGroupBox):
    """The group on ``document``; messages go to ``status_bar``."""

    def __init__(self, document, status_bar=None):
        super().__init__("Blending spline")
        self.setObjectName("erbsGroup")
        self.document = document
        self.status_bar = status_bar
        self._showing = False
        form = QtWidgets.QFormLayout(self)
        self.boxes = {}
        for key, label, name, lo, hi, step, tip in PARAMETERS:
            box = double_spin_box(name, lo, hi, step=step, tip=tip, what=label)
            box.setDecimals(6)
            box.valueChanged.connect(lambda value, key=key: self.set_parameter(key, value))
            form.addRow(label, box)
            self.boxes[key] = box
        self.hint = QtWidgets.QLabel("For a blending spline (Edit ▸ Make blending spline)")
        self.hint.setWordWrap(True)
        self.hint.setStyleSheet("color: #555;")
        form.addRow(self.hint)
        document.subscribe(self._on_change)
        self._show(document.drawing)

    def set_parameter(self, key: str, value: float) -> bool:
        """Give the active blending spline's ``B`` the parameter ``key`` = ``value``, one undo step."""
        if self._showing:
            return False
        drawing = self.document.drawing
        entry = drawing.entry
        if entry.erbs is None:
            return False
        label = f"Set {dict((k, l) for k, l, *_ in PARAMETERS)[key]} = {value:g}"
        try:
            erbs = entry.erbs.with_parameters(**{key: float(value)})
            if erbs == entry.erbs:
                return False
            curve = bspline_of_erbs(erbs).curve
            self.document.apply_drawing(drawing.with_entry(drawing.active, entry.with_erbs(erbs, curve)), label)
        except ValueError as exc:
            if self.status_bar is not None:
                self.status_bar.showMessage(f"{label}: {exc}", 8000)
            self._shown = False  # the box shows the refused value: show the curve's again
            self._show(self.document.drawing)
            return False
        return True

    def _on_change(self, change: Change) -> None:
        if change.kind != "saved" and change.drawing is not None:
            self._show(change.drawing)

    def _show(self, drawing) -> None:
        erbs = drawing.entry.erbs
        shown = None if erbs is None else erbs.parameters
        if shown == getattr(self, "_shown", False):
            return  # (a drag of a local point: the same parameters)
        self._shown = shown
        self._showing = True
        try:
            for key, box in self.boxes.items():
                box.setEnabled(erbs is not None)
                if erbs is not None:
                    box.setValue(erbs.parameters[key])
        finally:
            self._showing = False
        self.hint.setVisible(erbs is None)
