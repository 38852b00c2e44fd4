"""The document: the current curve, its undo history, and who is told of changes. No Qt.

Data flows one way: a gesture or an action turns what the user did into a new
:class:`Curve` and hands it to the document; the document records it, works out
once what changed (a :class:`~bspline_editor.core.changes.CurveChange`) and tells
its listeners, which redraw from the change. A whole drag is one undo step:
:meth:`Document.begin_gesture`, any number of :meth:`Document.preview`, then
:meth:`Document.end_gesture` (or :meth:`Document.cancel_gesture`).

Every curve the document takes passes :func:`~bspline_editor.editing.limits.editable_problem`;
one it refuses raises ``ValueError`` and leaves the document as it was.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .core import Curve
from .core.changes import CurveChange
from .editing.limits import editable_problem

__all__ = ["Document", "Change"]


@dataclass(frozen=True)
class Change:
    """What a listener is told: the new curve, the one before, why it changed, and what changed.

    ``kind`` is one of ``"edit"`` (a finished step), ``"preview"`` (a move
    inside a gesture), ``"undo"``, ``"redo"``, ``"replace"`` (a new or opened
    document, history cleared), ``"saved"`` (only the modified flag changed).
    ``diff`` is computed once by the document for every listener; a
    ``"replace"`` always counts as a new layout (the views fit themselves anew).
    """

    curve: Curve
    previous: Curve
    kind: str
    label: str = ""
    diff: CurveChange = CurveChange(False)


Listener = Callable[[Change], None]


class Document:
    """Holds the curve being edited, the undo/redo stacks and the modified flag.

    Undo restores the exact previous :class:`Curve` object (curves are
    immutable, so the stacks simply keep them). ``gesture`` is the object that
    began the gesture in progress (a drag, see :mod:`bspline_editor.editing.gestures`),
    so that Esc can cancel it directly.
    """

    def __init__(self, curve: Curve, path: str | None = None):
        self._check(curve)
        self._curve = curve
        self._undo: list[tuple[Curve, str]] = []
        self._redo: list[tuple[Curve, str]] = []
        self._gesture_start: Curve | None = None
        self._gesture_label = ""
        self._gesture_owner = None
        self._saved: Curve | None = curve
        self.path = path
        self._listeners: list[Listener] = []

    # -- observing ----------------------------------------------------------
    def subscribe(self, listener: Listener) -> None:
        """Call ``listener(change)`` after every change of the curve or of the modified flag."""
        self._listeners.append(listener)

    def unsubscribe(self, listener: Listener) -> None:
        self._listeners.remove(listener)

    def _emit(self, previous: Curve, kind: str, label: str = "") -> None:
        if kind == "replace":
            diff = CurveChange(True)
        elif kind == "saved":
            diff = CurveChange(False)
        else:
            diff = CurveChange.between(previous, self._curve)
        change = Change(self._curve, previous, kind, label, diff)
        for listener in list(self._listeners):
            listener(change)

    @staticmethod
    def _check(curve: Curve) -> None:
        if not isinstance(curve, Curve):
            raise ValueError(f"a document holds a Curve, got {type(curve).__name__}")
        problem = editable_problem(curve)
        if problem:
            raise ValueError(problem)

    # -- state --------------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def modified(self) -> bool:
        """True when the curve differs from the one last saved or opened."""
        return self._saved is None or not (self._curve == self._saved)

    @property
    def in_gesture(self) -> bool:
        return self._gesture_start is not None

    @property
    def gesture(self):
        """The object that began the gesture in progress (``None`` outside a gesture or if none was given)."""
        return self._gesture_owner if self.in_gesture else None

    def can_undo(self) -> bool:
        return bool(self._undo) and not self.in_gesture

    def can_redo(self) -> bool:
        return bool(self._redo) and not self.in_gesture

    def undo_label(self) -> str:
        return self._undo[-1][1] if self._undo else ""

    def redo_label(self) -> str:
        return self._redo[-1][1] if self._redo else ""

    # -- changing -----------------------------------------------------------
    def apply(self, curve: Curve, label: str) -> None:
        """Make ``curve`` the current curve as one undoable step named ``label``.

        Raises ``ValueError`` (and changes nothing) for a curve the editor cannot take.
        """
        self._check(curve)
        if self.in_gesture:
            self.end_gesture()
        if curve == self._curve:
            return
        previous = self._curve
        self._undo.append((previous, label))
        self._redo.clear()
        self._curve = curve
        self._emit(previous, "edit", label)

    def begin_gesture(self, label: str, owner=None) -> None:
        """Start a drag: the moves that follow are previews, merged into one undo step.

        ``owner`` (e.g. the gesture object) is what :attr:`gesture` reports until the gesture ends.
        """
        if self.in_gesture:
            self.end_gesture()
        self._gesture_start = self._curve
        self._gesture_label = label
        self._gesture_owner = owner

    def preview(self, curve: Curve) -> None:
        """Show ``curve`` during a gesture without adding an undo step."""
        if not self.in_gesture:
            raise RuntimeError("preview() outside a gesture; call begin_gesture() first")
        self._check(curve)
        if curve == self._curve:
            return
        previous = self._curve
        self._curve = curve
        self._emit(previous, "preview", self._gesture_label)

    def end_gesture(self) -> None:
        """Finish the gesture: one undo step if the curve changed, none if it did not."""
        start, label = self._gesture_start, self._gesture_label
        if start is None:
            return
        self._gesture_start = None
        self._gesture_owner = None
        if self._curve == start:
            self._emit(self._curve, "edit", "")  # nothing changed; views may clear drag state
            return
        self._undo.append((start, label))
        self._redo.clear()
        self._emit(start, "edit", label)

    def cancel_gesture(self) -> None:
        """Abandon the gesture and go back to the curve it started from."""
        start = self._gesture_start
        if start is None:
            return
        self._gesture_start = None
        self._gesture_owner = None
        previous = self._curve
        self._curve = start
        self._emit(previous, "edit", "")

    def undo(self) -> bool:
        """Step back once; returns False when there is nothing to undo."""
        if self.in_gesture:
            self.end_gesture()
        if not self._undo:
            return False
        previous = self._curve
        curve, label = self._undo.pop()
        self._redo.append((previous, label))
        self._curve = curve
        self._emit(previous, "undo", label)
        return True

    def redo(self) -> bool:
        """Step forward once; returns False when there is nothing to redo."""
        if self.in_gesture:
            self.end_gesture()
        if not self._redo:
            return False
        previous = self._curve
        curve, label = self._redo.pop()
        self._undo.append((previous, label))
        self._curve = curve
        self._emit(previous, "redo", label)
        return True

    def replace(self, curve: Curve, path: str | None = None) -> None:
        """A new or opened document: ``curve`` becomes current and saved, the history is cleared."""
        self._check(curve)
        self._gesture_start = None
        self._gesture_owner = None
        previous = self._curve
        self._curve = curve
        self._undo.clear()
        self._redo.clear()
        self._saved = curve
        self.path = path
        self._emit(previous, "replace", "")

    def mark_saved(self, path: str | None = None) -> None:
        """Record that the current curve is what is on disk (at ``path`` when given)."""
        if path is not None:
            self.path = path
        self._saved = self._curve
        self._emit(self._curve, "saved", "")
