"""The document: the current drawing (the curve and what goes with it), its undo history,
and who is told of changes. No Qt.

Data flows one way: a gesture or an action turns what the user did into a new
:class:`Curve` (or a whole :class:`~bspline_editor.drawing.Drawing`) and hands
it to the document; the document records it, works out once what changed (a
:class:`~bspline_editor.core.curve.changes.CurveChange`) and tells its listeners,
which redraw from the change. A drawing holds many curves; ``document.curve``
is the active one, and the change says both what changed in it and, in
:class:`~bspline_editor.drawing.CurvesChange`, what changed in the list of
curves. The operations on the list (:meth:`Document.add_curve` and the rest,
rules in :mod:`bspline_editor.editing.drawing_operations`) and the joins (join, blend,
merge, split: :mod:`bspline_editor.editing.joins`) are one undo step each,
but for making another curve active (:meth:`Document.activate_curve`, Tab or a
click on a row): that only says which curve the next edit changes, so it is
announced to the listeners (an ``"activate"`` change) without an undo step and
without making the document modified. An undo restores the drawing as the undone
edit found it, so it also makes the curve that edit changed active again.
A whole drag is one undo step:
:meth:`Document.begin_gesture`, any number of :meth:`Document.preview`, then
:meth:`Document.end_gesture` (or :meth:`Document.cancel_gesture`).

Every curve the document takes passes :func:`~bspline_editor.editing.limits.editable_problem`;
one it refuses raises ``ValueError`` and leaves the document as it was.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .core import Curve
from .core.curve.changes import CurveChange
from .drawing import NO_CURVES_CHANGE, CurvesChange, Drawing
from .editing import drawing_operations as ops
from .editing import joins
from .editing.limits import editable_problem

__all__ = ["Document", "Change"]


@dataclass(frozen=True)
class Change:
    """What a listener is told: the new curve, the one before, why it changed, and what changed.

    ``kind`` is one of ``"edit"`` (a finished step), ``"preview"`` (a move
    inside a gesture), ``"undo"``, ``"redo"``, ``"replace"`` (a new or opened
    document, history cleared), ``"saved"`` (only the modified flag changed),
    ``"activate"`` (another curve became active; no undo step).
    ``diff`` is computed once by the document for every listener; a
    ``"replace"`` always counts as a new layout (the views fit themselves anew).
    ``drawing`` and ``previous_drawing`` are the whole states (through-points
    data, background image) for the listeners that show more than the curve.
    ``curves`` says what changed in the drawing's list of curves; when another
    curve became active (``curves.active``), ``diff`` is a new layout, as for a
    new document, so a listener that shows only the active curve lays it out anew.
    """

    curve: Curve
    previous: Curve
    kind: str
    label: str = ""
    diff: CurveChange = CurveChange(False)
    drawing: Drawing | None = None
    previous_drawing: Drawing | None = None
    curves: CurvesChange = NO_CURVES_CHANGE


Listener = Callable[[Change], None]


class Document:
    """Holds the drawing being edited, the undo/redo stacks and the modified flag.

    Undo restores the exact previous :class:`~bspline_editor.drawing.Drawing`
    (drawings and curves are immutable, so the stacks simply keep them).
    ``curve``, ``fit`` and ``background`` are the current drawing's parts.
    ``gesture`` is the object that began the gesture in progress (a drag, see
    :mod:`bspline_editor.editing.gestures`), so that Esc can cancel it directly.
    """

    def __init__(self, curve: Curve | Drawing, path: str | None = None):
        drawing = self._as_drawing(curve)
        self._drawing = drawing
        self._undo: list[tuple[Drawing, str]] = []
        self._redo: list[tuple[Drawing, str]] = []
        self._gesture_start: Drawing | None = None
        self._gesture_label = ""
        self._gesture_owner = None
        self._saved: Drawing | None = drawing
        self.path = path
        self._listeners: list[Listener] = []

    # -- observing ----------------------------------------------------------
    def subscribe(self, listener: Listener) -> None:
        """Call ``listener(change)`` after every change of the drawing or of the modified flag."""
        self._listeners.append(listener)

    def unsubscribe(self, listener: Listener) -> None:
        self._listeners.remove(listener)

    def _emit(self, previous: Drawing, kind: str, label: str = "") -> None:
        if kind == "replace":
            diff, curves = CurveChange(True), CurvesChange.everything(self._drawing)
        elif kind == "saved":
            diff, curves = CurveChange(False), NO_CURVES_CHANGE
        else:
            curves = CurvesChange.between(previous, self._drawing)
            diff = CurveChange(True) if curves.active else CurveChange.between(previous.curve, self._drawing.curve)
        change = Change(self._drawing.curve, previous.curve, kind, label, diff, self._drawing, previous, curves)
        for listener in list(self._listeners):
            listener(change)

    def _as_drawing(self, state, known: Drawing | None = None) -> Drawing:
        """``state`` (a curve or a drawing) as a drawing the editor can take, or ``ValueError``.

        Every curve is checked but those ``known`` already holds (the same object: a drag checks one curve).
        """
        if isinstance(state, Curve):
            state = Drawing(state)
        if not isinstance(state, Drawing):
            raise ValueError(f"a document holds a Curve or a Drawing, got {type(state).__name__}")
        one = None if known is None else state.edited_from(known)
        if one is not None:  # one entry replaced (a drag): check it alone
            new = [state.curves[one]] if state.curves[one].curve is not known.curves[one].curve else []
        elif known is not None and len(known.curves) == len(state.curves):  # the usual edit: compare place by place
            new = [e for e, k in zip(state.curves, known.curves) if e.curve is not k.curve]
        else:
            held = set() if known is None else {id(entry.curve) for entry in known.curves}
            new = [e for e in state.curves if id(e.curve) not in held]
        for entry in new:
            problem = editable_problem(entry.curve)
            if problem:
                raise ValueError(problem if len(state.curves) == 1 else f"{entry.name}: {problem}")
        return state

    # -- state --------------------------------------------------------------
    @property
    def drawing(self) -> Drawing:
        return self._drawing

    @property
    def curve(self) -> Curve:
        return self._drawing.curve

    @property
    def fit(self):
        """The through-points data of the drawing, or ``None`` (the control points are edited)."""
        return self._drawing.fit

    @property
    def background(self):
        """The tracing image of the drawing, or ``None``."""
        return self._drawing.background

    @property
    def modified(self) -> bool:
        """True when the drawing differs from the one last saved or opened (which curve is active aside)."""
        saved, drawing = self._saved, self._drawing
        return saved is None or not (drawing.curves == saved.curves and drawing.background == saved.background)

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

        The curve is edited directly, so the drawing leaves the through-points
        mode (its background stays). Raises ``ValueError`` (and changes nothing)
        for a curve the editor cannot take.
        """
        self.apply_drawing(self._drawing.with_curve(self._as_drawing(curve).curve), label)

    def apply_drawing(self, drawing: Drawing, label: str) -> None:
        """Make ``drawing`` current as one undoable step named ``label`` (``ValueError`` if the editor cannot take it)."""
        drawing = self._as_drawing(drawing, self._drawing)
        if self.in_gesture:
            self.end_gesture()
        if drawing == self._drawing:
            return
        previous = self._drawing
        self._undo.append((previous, label))
        self._redo.clear()
        self._drawing = drawing
        self._emit(previous, "edit", label)

    def begin_gesture(self, label: str, owner=None) -> None:
        """Start a drag: the moves that follow are previews, merged into one undo step.

        ``owner`` (e.g. the gesture object) is what :attr:`gesture` reports until the gesture ends.
        """
        if self.in_gesture:
            self.end_gesture()
        self._gesture_start = self._drawing
        self._gesture_label = label
        self._gesture_owner = owner

    def preview(self, curve: Curve) -> None:
        """Show ``curve`` during a gesture without adding an undo step (edited directly, as in :meth:`apply`)."""
        self.preview_drawing(self._drawing.with_curve(curve))

    def preview_drawing(self, drawing: Drawing) -> None:
        """Show ``drawing`` during a gesture without adding an undo step."""
        if not self.in_gesture:
            raise RuntimeError("preview() outside a gesture; call begin_gesture() first")
        drawing = self._as_drawing(drawing, self._drawing)
        if drawing == self._drawing:
            return
        previous = self._drawing
        self._drawing = drawing
        self._emit(previous, "preview", self._gesture_label)

    def end_gesture(self) -> None:
        """Finish the gesture: one undo step if the drawing changed, none if it did not."""
        start, label = self._gesture_start, self._gesture_label
        if start is None:
            return
        self._gesture_start = None
        self._gesture_owner = None
        if self._drawing == start:
            self._emit(self._drawing, "edit", "")  # nothing changed; views may clear drag state
            return
        self._undo.append((start, label))
        self._redo.clear()
        self._emit(start, "edit", label)

    def cancel_gesture(self) -> None:
        """Abandon the gesture and go back to the drawing it started from."""
        start = self._gesture_start
        if start is None:
            return
        self._gesture_start = None
        self._gesture_owner = None
        previous = self._drawing
        self._drawing = start
        self._emit(previous, "edit", "")

    def undo(self) -> bool:
        """Step back once; returns False when there is nothing to undo."""
        if self.in_gesture:
            self.end_gesture()
        if not self._undo:
            return False
        previous = self._drawing
        drawing, label = self._undo.pop()
        self._redo.append((previous, label))
        self._drawing = drawing
        self._emit(previous, "undo", label)
        return True

    def redo(self) -> bool:
        """Step forward once; returns False when there is nothing to redo."""
        if self.in_gesture:
            self.end_gesture()
        if not self._redo:
            return False
        previous = self._drawing
        drawing, label = self._redo.pop()
        self._undo.append((previous, label))
        self._drawing = drawing
        self._emit(previous, "redo", label)
        return True

    def replace(self, state: Curve | Drawing, path: str | None = None) -> None:
        """A new or opened document: ``state`` (a curve or a drawing) becomes current and saved, the history is cleared."""
        drawing = self._as_drawing(state)
        self._gesture_start = None
        self._gesture_owner = None
        previous = self._drawing
        self._drawing = drawing
        self._undo.clear()
        self._redo.clear()
        self._saved = drawing
        self.path = path
        self._emit(previous, "replace", "")

    def mark_saved(self, path: str | None = None, drawing: Drawing | None = None) -> None:
        """Record that the current drawing (or ``drawing``, what was written) is what is on disk (at ``path`` when given)."""
        if path is not None:
            self.path = path
        self._saved = self._drawing if drawing is None else drawing
        self._emit(self._drawing, "saved", "")

    # -- the curves of the drawing (one undo step each; ValueError and no change when refused) --
    def add_curve(self, curve: Curve, name: str | None = None, fit=None) -> None:
        """Add ``curve`` as the last curve and make it active (named "Curve k" unless ``name`` is given)."""
        self.apply_drawing(ops.added(self._drawing, curve, name, fit), "New curve")

    def duplicate_curve(self, index: int, offset=(0.0, 0.0)) -> None:
        """Copy curve ``index``, moved by ``offset``, next to it; the copy becomes active."""
        self.apply_drawing(ops.duplicated(self._drawing, index, offset), f"Duplicate {self._name(index)}")

    def delete_curve(self, index: int) -> None:
        """Delete curve ``index`` (not the last one left)."""
        self.apply_drawing(ops.deleted(self._drawing, index), f"Delete {self._name(index)}")

    def rename_curve(self, index: int, name: str) -> None:
        """Name curve ``index`` ``name`` (non-empty, unique in the drawing)."""
        self.apply_drawing(ops.renamed(self._drawing, index, name), f"Rename {self._name(index)}")

    def reorder_curve(self, index: int, to: int) -> None:
        """Move curve ``index`` to place ``to`` in the list."""
        self.apply_drawing(ops.reordered(self._drawing, index, to), f"Reorder {self._name(index)}")

    def show_curve(self, index: int, visible: bool = True) -> None:
        """Show (``visible``) or hide curve ``index``."""
        label = f"{'Show' if visible else 'Hide'} {self._name(index)}"
        self.apply_drawing(ops.shown(self._drawing, index, visible), label)

    def activate_curve(self, index: int) -> None:
        """Make curve ``index`` the active curve, the one ``curve`` is and edits change (``ValueError``, and no
        change, for a bad index). Not an undo step: the listeners are told with an ``"activate"`` change; a
        gesture in progress is finished first."""
        ops.activated(self._drawing, index)  # refused before anything changes
        if self.in_gesture:
            self.end_gesture()
        drawing = ops.activated(self._drawing, index)
        if drawing is self._drawing:
            return
        previous = self._drawing
        self._drawing = drawing
        self._emit(previous, "activate")

    def move_curve(self, index: int, dx: float, dy: float) -> None:
        """Move the whole curve ``index`` by ``(dx, dy)``."""
        self.apply_drawing(ops.moved(self._drawing, index, dx, dy), f"Move {self._name(index)}")

    def rotate_curve(self, index: int, degrees: float, centre=(0.0, 0.0)) -> None:
        """Turn the whole curve ``index`` by ``degrees`` counter-clockwise about ``centre``."""
        self.apply_drawing(ops.rotated(self._drawing, index, degrees, centre), f"Rotate {self._name(index)}")

    def scale_curve(self, index: int, sx: float, sy: float | None = None, centre=(0.0, 0.0)) -> None:
        """Scale the whole curve ``index`` by ``sx`` in x and ``sy`` (default ``sx``) in y about ``centre``."""
        self.apply_drawing(ops.scaled(self._drawing, index, sx, sy, centre), f"Scale {self._name(index)}")

    def mirror_curve(self, index: int, axis_degrees: float = 0.0, centre=(0.0, 0.0)) -> None:
        """Mirror the whole curve ``index`` in the line through ``centre`` at ``axis_degrees`` to the x axis."""
        self.apply_drawing(ops.mirrored(self._drawing, index, axis_degrees, centre), f"Mirror {self._name(index)}")

    # -- joins (rules in :mod:`bspline_editor.editing.joins`; one undo step each) --
    def join_curves(self, moving: int, moving_end: str, other: int, other_end: str, continuity: int, keep: str = "other") -> None:
        """Match curve ``moving``'s ``moving_end`` to ``other_end`` of curve ``other`` with G``continuity``."""
        new = joins.joined(self._drawing, moving, moving_end, other, other_end, continuity, keep)
        self.apply_drawing(new, f"Join {self._name(moving)} to {self._name(other)} (G{continuity})")

    def blend_curves(self, a: int, a_end: str, b: int, b_end: str, continuity: int, bulge=(1.0, 1.0)) -> None:
        """Add a curve from ``a_end`` of curve ``a`` to ``b_end`` of curve ``b`` with G``continuity`` at both ends."""
        new = joins.blended(self._drawing, a, a_end, b, b_end, continuity, bulge)
        self.apply_drawing(new, f"Blend {self._name(a)} and {self._name(b)} (G{continuity})")

    def merge_curves(self, a: int, b: int) -> None:
        """Make curves ``a`` and ``b`` (which meet at an end) one curve in ``a``'s place."""
        self.apply_drawing(joins.merged(self._drawing, a, b), f"Merge {self._name(b)} into {self._name(a)}")

    def split_curve(self, index: int, t: float) -> None:
        """Split curve ``index`` at the parameter ``t`` (a closed curve opens there)."""
        self.apply_drawing(joins.split_at(self._drawing, index, t), f"Split {self._name(index)} at t = {float(t):.6g}")

    def _name(self, index) -> str:
        return self._drawing.curves[ops.curve_index(self._drawing, index)].name
