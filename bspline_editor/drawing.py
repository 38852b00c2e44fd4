"""What a document holds: its curves, and what else the user set up around them. No Qt.

A :class:`Drawing` is an immutable value: an ordered, non-empty sequence of
curves (:class:`CurveEntry`: the :class:`~bspline_editor.core.Curve`, a name
unique in the drawing, whether it is shown, and for the "through points" mode
the data points it interpolates and their parametrization, :class:`ThroughPoints`);
the index of the *active* curve, the one being edited; and a tracing image under
the curve plot (:class:`Background`). ``drawing.curve`` and ``drawing.fit`` are
the active curve's, so every rule written for one curve edits the active one.
The document's undo history keeps drawings, so an undo restores all of it
exactly, and a file stores all of it. :class:`CurvesChange` says what changed
in the list of curves from one drawing to the next.
"""

from __future__ import annotations

import itertools
import math
import weakref
from dataclasses import dataclass, field, replace

import numpy as np

from .core import Curve, ErbsCurve

__all__ = [
    "Background",
    "CurveEntry",
    "CurvesChange",
    "Drawing",
    "FIRST_CURVE_NAME",
    "MAX_NAME",
    "NO_CURVES_CHANGE",
    "PARAMETRIZATIONS",
    "ThroughPoints",
    "check_name",
    "new_curve_name",
    "unique_name",
]

#: How the parameters of data points are chosen (see :mod:`bspline_editor.core.fitting.fitting`).
PARAMETRIZATIONS = ("uniform", "chordal", "centripetal")
#: The longest name of a curve, in characters.
MAX_NAME = 200
#: The stem of the names of new curves: "Curve 1", "Curve 2", ...
CURVE_STEM = "Curve"
#: The name of a drawing's first curve (and of the one curve of a version 1 or 2 document).
FIRST_CURVE_NAME = f"{CURVE_STEM} 1"


@dataclass(frozen=True, eq=False)
class ThroughPoints:
    """The "through points" mode: the curve interpolates ``points`` (``(m, 2)``, read-only) at parameters
    chosen by ``parametrization`` (one of :data:`PARAMETRIZATIONS`)."""

    points: np.ndarray
    parametrization: str = "centripetal"

    def __post_init__(self):
        p = np.array(self.points, dtype=float)
        if p.ndim != 2 or p.shape[1] != 2:
            raise ValueError(f"data points must have shape (m, 2), got {p.shape}")
        bad = np.argwhere(~np.isfinite(p))
        if bad.size:
            i, c = bad[0]
            raise ValueError(f"data points must be finite, point {i} has {'xy'[c]} = {p[i, c]}")
        if self.parametrization not in PARAMETRIZATIONS:
            raise ValueError(f"parametrization must be one of {', '.join(PARAMETRIZATIONS)}, got {self.parametrization!r}")
        p.setflags(write=False)
        object.__setattr__(self, "points", p)

    def __eq__(self, other):
        if not isinstance(other, ThroughPoints):
            return NotImplemented
        return self.parametrization == other.parametrization and self.points.shape == other.points.shape and bool(
            np.array_equal(self.points, other.points)
        )

    def __hash__(self):
        return hash((self.parametrization, self.points.tobytes()))


@dataclass(frozen=True)
class Background:
    """A tracing image under the curve plot: the file ``path``, its lower-left corner at ``(x, y)``
    in curve units, ``scale`` curve units per image pixel, drawn with ``opacity`` (0..1).

    ``path`` is kept as the user gave it; a saved document stores it relative to
    the document's folder.
    """

    path: str
    x: float = 0.0
    y: float = 0.0
    scale: float = 0.01
    opacity: float = 0.5

    def __post_init__(self):
        if not isinstance(self.path, str) or not self.path:
            raise ValueError(f"a background image needs a file path, got {self.path!r}")
        for name in ("x", "y", "scale", "opacity"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"background {name} must be a finite number, got {value!r}")
            object.__setattr__(self, name, float(value))
        if self.scale <= 0:
            raise ValueError(f"background scale must be positive, got {self.scale}")
        if not 0.0 <= self.opacity <= 1.0:
            raise ValueError(f"background opacity must be between 0 and 1, got {self.opacity}")


def check_name(name) -> str:
    """``name`` if it can name a curve, else ``ValueError`` saying why.

    A name is a string of 1 to :data:`MAX_NAME` characters, without control
    characters (a line break, a tab) and without spaces at either end (a list
    shows it on one line, and " a" and "a" must not look like two names).
    """
    if not isinstance(name, str):
        raise ValueError(f"a curve's name must be text, got {type(name).__name__}")
    if not name.strip():
        raise ValueError("a curve's name must not be empty")
    if name != name.strip():
        raise ValueError(f"a curve's name must not begin or end with a space, got {name!r}")
    if len(name) > MAX_NAME:
        raise ValueError(f"a curve's name must be at most {MAX_NAME} characters, got {len(name)}")
    bad = next((c for c in name if not c.isprintable()), None)
    if bad is not None:
        raise ValueError(f"a curve's name must not contain control characters, got {bad!r} in {name!r}")
    return name


def unique_name(name: str, taken) -> str:
    """``name`` if no curve in ``taken`` has it, else ``"name 2"``, ``"name 3"``, ... the first free one."""
    taken = set(taken)
    if name not in taken:
        return name
    k = 2
    while f"{name} {k}" in taken:
        k += 1
    return f"{name} {k}"


def new_curve_name(taken) -> str:
    """The name of a new curve: ``"Curve k"`` with ``k`` one more than the highest such number in ``taken``.

    Numbers only grow, so a new curve never takes the name of one just deleted.
    """
    return numbered_name(CURVE_STEM, taken)


def numbered_name(stem: str, taken) -> str:
    """``"stem k"`` with ``k`` one more than the highest such number in ``taken``."""
    highest = 0
    for name in taken:
        head, _, number = name.rpartition(" ")
        if head == stem and number.isdigit() and number == str(int(number)):
            highest = max(highest, int(number))
    return f"{stem} {highest + 1}"


_keys = itertools.count(1)


def new_key() -> int:
    """A key no curve entry of this run has had."""
    return next(_keys)


@dataclass(frozen=True)
class CurveEntry:
    """One curve of a drawing: the ``curve``, its ``name``, whether it is ``visible``, and its
    through-points data ``fit`` (or ``None``: its control points are edited).

    ``erbs`` (or ``None``) makes the entry a blending spline (an expo-rational
    B-spline, :class:`~bspline_editor.core.ErbsCurve`); its ``curve`` is then the
    cubic B-spline approximation of it within a measured tolerance
    (:func:`~bspline_editor.core.erbs.approximation.bspline_of_erbs`), what the
    B-spline views, the exports and older readers of the file use. A blending
    spline has no through-points data. An edit of the B-spline (:meth:`with_curve`)
    makes the entry a B-spline again.

    ``key`` tells a curve apart from the others during a session: an edit, a
    rename or a move in the list keeps it (``dataclasses.replace`` copies it), a
    new or duplicated curve gets a new one. It is neither compared nor saved, so
    two entries with the same curve, name, visibility and data are equal. The
    document uses it to tell "the active curve was edited" from "another curve
    became active".
    """

    curve: Curve
    name: str = FIRST_CURVE_NAME
    visible: bool = True
    fit: ThroughPoints | None = None
    key: int = field(default_factory=new_key, compare=False, repr=False)
    erbs: ErbsCurve | None = None

    def __post_init__(self):
        if not isinstance(self.curve, Curve):
            raise ValueError(f"a drawing holds a Curve, got {type(self.curve).__name__}")
        check_name(self.name)
        if not isinstance(self.visible, bool):
            raise ValueError(f"visible must be True or False, got {self.visible!r}")
        if self.fit is not None and not isinstance(self.fit, ThroughPoints):
            raise ValueError(f"fit must be ThroughPoints or None, got {type(self.fit).__name__}")
        if self.erbs is not None:
            if not isinstance(self.erbs, ErbsCurve):
                raise ValueError(f"erbs must be an ErbsCurve or None, got {type(self.erbs).__name__}")
            if self.fit is not None:
                raise ValueError("a blending spline has no through-points data (fit must be None)")

    @property
    def kind(self) -> str:
        """``"blending spline"`` for an ERBS entry, else ``"B-spline"``."""
        return "B-spline" if self.erbs is None else "blending spline"

    def with_curve(self, curve: Curve, fit: ThroughPoints | None = None) -> "CurveEntry":
        """Another curve (with ``fit`` its through-points data) under the same name, visibility and key;
        a B-spline (``erbs`` is ``None``).

        Only the new parts are checked (a drag makes one entry a step).
        """
        if not isinstance(curve, Curve):
            raise ValueError(f"a drawing holds a Curve, got {type(curve).__name__}")
        if fit is not None and not isinstance(fit, ThroughPoints):
            raise ValueError(f"fit must be ThroughPoints or None, got {type(fit).__name__}")
        new = object.__new__(CurveEntry)
        for name, value in (("curve", curve), ("name", self.name), ("visible", self.visible), ("fit", fit), ("key", self.key)):
            object.__setattr__(new, name, value)
        object.__setattr__(new, "erbs", None)
        return new

    def with_erbs(self, erbs: ErbsCurve, curve: Curve) -> "CurveEntry":
        """The blending spline ``erbs`` with ``curve`` its B-spline approximation, under the same name,
        visibility and key (no through-points data)."""
        if not isinstance(erbs, ErbsCurve):
            raise ValueError(f"erbs must be an ErbsCurve, got {type(erbs).__name__}")
        return replace(self.with_curve(curve), erbs=erbs)

    def copy(self, name: str) -> "CurveEntry":
        """The same curve and data as a new curve (a new key) named ``name``."""
        return replace(self, name=name, key=new_key())


@dataclass(frozen=True, init=False)
class Drawing:
    """The curves (a tuple of :class:`CurveEntry`, at least one, names unique), the index
    ``active`` of the one being edited, and the tracing image ``background`` (or ``None``).

    ``Drawing(curve, fit, background)`` is a drawing of one curve named "Curve 1";
    ``Drawing(curves=[...], active=i, background=...)`` one of many. ``curve``,
    ``fit`` and ``entry`` are the active curve's.
    """

    curves: tuple[CurveEntry, ...]
    active: int
    background: Background | None

    def __init__(self, curve=None, fit=None, background=None, *, curves=None, active=0):
        if curves is None:
            if curve is None:
                raise ValueError("a drawing needs a curve (or curves=[...])")
            curves = (CurveEntry(curve, fit=fit),)
        elif curve is not None or fit is not None:
            raise ValueError("give a drawing either one curve (and its fit) or curves=[...], not both")
        if isinstance(curves, (str, bytes)) or not hasattr(curves, "__iter__"):
            raise ValueError(f"curves must be a sequence of CurveEntry, got {type(curves).__name__}")
        curves = tuple(curves)
        if not curves:
            raise ValueError("a drawing holds at least one curve")
        names = set()
        for i, entry in enumerate(curves):
            if not isinstance(entry, CurveEntry):
                raise ValueError(f"curves[{i}] must be a CurveEntry, got {type(entry).__name__}")
            if entry.name in names:
                raise ValueError(f"curves[{i}]: two curves are named {entry.name!r}; names must be unique")
            names.add(entry.name)
        if isinstance(active, bool) or not isinstance(active, int):
            raise ValueError(f"active must be an integer index, got {active!r}")
        if not 0 <= active < len(curves):
            raise ValueError(f"active must be an index 0 .. {len(curves) - 1} of the {len(curves)} curves, got {active}")
        if background is not None and not isinstance(background, Background):
            raise ValueError(f"background must be a Background or None, got {type(background).__name__}")
        object.__setattr__(self, "curves", curves)
        object.__setattr__(self, "active", int(active))
        object.__setattr__(self, "background", background)

    @property
    def entry(self) -> CurveEntry:
        """The active curve's entry."""
        return self.curves[self.active]

    @property
    def curve(self) -> Curve:
        """The active curve."""
        return self.curves[self.active].curve

    @property
    def fit(self) -> ThroughPoints | None:
        """The active curve's through-points data, or ``None`` (its control points are edited)."""
        return self.curves[self.active].fit

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(entry.name for entry in self.curves)

    def with_curve(self, curve: Curve, fit: ThroughPoints | None = None) -> "Drawing":
        """Another active curve, with ``fit`` its through-points data (``None``: an ordinary curve); the rest stays."""
        return self.with_entry(self.active, self.entry.with_curve(curve, fit))

    def with_entry(self, index: int, entry: CurveEntry) -> "Drawing":
        """Curve ``index`` replaced by ``entry``; the active index and the background stay."""
        curves = list(self.curves)
        old, curves[index] = curves[index], entry
        if not isinstance(entry, CurveEntry) or entry.name != old.name:
            return replace(self, curves=curves)  # checked: the names must stay unique
        new = object.__new__(Drawing)  # the same names: nothing to check again
        for name, value in (("curves", tuple(curves)), ("active", self.active), ("background", self.background)):
            object.__setattr__(new, name, value)
        # for the listeners: one entry of ``self`` replaced (a weak reference: no chain of old drawings kept alive)
        object.__setattr__(new, "_edit", (weakref.ref(self), index))
        return new

    def edited_from(self, old: "Drawing") -> int | None:
        """The index of the one entry :meth:`with_entry` replaced to make this drawing from ``old``, else ``None``
        (then compare the two entry by entry). A drag makes its drawings so: what changed is known at once in a
        drawing of thousands of curves."""
        edit = getattr(self, "_edit", None)
        return edit[1] if edit is not None and edit[0]() is old else None

    def with_background(self, background: Background | None) -> "Drawing":
        return replace(self, background=background)


@dataclass(frozen=True)
class CurvesChange:
    """What changed in the list of curves from one drawing to the next (computed once by the document).

    ``added`` holds the indices in the new drawing of the curves that are new,
    ``removed`` those in the old drawing of the curves that are gone, ``changed``
    those in the new drawing of the curves kept with another curve or data
    (another object: an edit makes one, and the curves are not compared, which
    costs as much as the edit), name or visibility; ``order`` is True when the curves kept are in another order.
    ``active`` is True when another curve is active (not the same curve edited):
    the document then announces the active curve as a new layout, as for a new
    document. ``index`` is True when the active index differs (also when the
    active curve only moved in the list).
    """

    added: tuple[int, ...] = ()
    removed: tuple[int, ...] = ()
    changed: tuple[int, ...] = ()
    order: bool = False
    active: bool = False
    index: bool = False

    @classmethod
    def between(cls, old: Drawing, new: Drawing) -> "CurvesChange":
        """The change from ``old`` to ``new``; a curve is the same curve when its entry's key is."""
        if old is new or old.curves is new.curves and old.active == new.active:
            return NO_CURVES_CHANGE
        a, b = old.curves, new.curves
        index = old.active != new.active
        active = a[old.active].key != b[new.active].key
        one = new.edited_from(old)
        if one is not None and a[one].key == b[one].key:  # one entry replaced, the same curve: compare it alone
            return cls(changed=(one,) if _differ(a[one], b[one]) else (), active=active, index=index)
        if len(a) == len(b) and all(x.key == y.key for x, y in zip(a, b)):  # the usual edit: same curves, same order
            changed = tuple(i for i, (x, y) in enumerate(zip(a, b)) if _differ(x, y))
            return cls(changed=changed, active=active, index=index)
        old_at = {entry.key: i for i, entry in enumerate(a)}
        new_keys = {entry.key for entry in b}
        added = tuple(i for i, entry in enumerate(b) if entry.key not in old_at)
        removed = tuple(i for i, entry in enumerate(a) if entry.key not in new_keys)
        kept = [(old_at[entry.key], i) for i, entry in enumerate(b) if entry.key in old_at]
        changed = tuple(i for j, i in kept if _differ(a[j], b[i]))
        order = [j for j, _ in kept] != sorted(j for j, _ in kept)
        return cls(added, removed, changed, order, active, index)

    @classmethod
    def everything(cls, new: Drawing) -> "CurvesChange":
        """A drawing in place of another (a new or opened document): every curve is new."""
        return cls(added=tuple(range(len(new.curves))), active=True, index=True)

    @property
    def empty(self) -> bool:
        return not (self.added or self.removed or self.changed or self.order or self.active or self.index)


def _differ(x: CurveEntry, y: CurveEntry) -> bool:
    """Whether two entries of one curve differ: another curve, data or ERBS object (what an edit makes), name or visibility."""
    return x is not y and (
        x.curve is not y.curve or x.fit is not y.fit or x.erbs is not y.erbs or x.name != y.name or x.visible != y.visible
    )


NO_CURVES_CHANGE = CurvesChange()
