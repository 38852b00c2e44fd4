"""The geometric constructions behind the page's matrix form: de Boor, blossoms, Bézier pieces, corner cutting.

The page writes a degree-``d`` curve on the span ``t_i <= t < t_{i+1}`` as

    c(t) = T_1(t) T_2(t) ... T_d(t) [c_{i-d} .. c_i]^T,

``T_k`` the ``k x (k+1)`` matrix with rows ``[1 - w_{k,j}(t), w_{k,j}(t)]``,
``j = i-k+1 .. i``, ``w_{k,j}(t) = (t - t_j) / (t_{j+k} - t_j)``. Multiplied from the
left the product gives the basis values (Algorithm 3, :mod:`.basis`). Multiplied
from the right it is **de Boor's algorithm** (de Boor 1972, *On calculating with
B-splines*, J. Approx. Theory 6; Piegl & Tiller, *The NURBS Book*, A5.2
CurvePntByCornerCut): ``T_d [c]`` is ``d`` points on the legs of the control
polygon, ``T_{d-1} T_d [c]`` ``d - 1`` points on the legs between those, down to
the one point ``C(t)``. Level ``k`` point ``j`` (``j = i-d+k .. i``) is

    P_j^[k] = (1 - a) P_{j-1}^[k-1] + a P_j^[k-1],   a = w_{d-k+1,j}(t) = (t - t_j) / (t_{j+d+1-k} - t_j).

**Blossoms** (Ramshaw 1987/1989, *Blossoming: a connect-the-dots approach to
splines*; *Blossoms are polar forms*, CAGD 6): the polynomial piece of span ``i``
has a unique symmetric, multi-affine polar form ``f_i(u_1, .., u_d)`` with
``f_i(t, .., t) = C(t)``. It is de Boor's recursion with a different argument at
every level, and it labels the whole construction: ``c_j = f_i(t_{j+1}, .., t_{j+d})``
for ``j = i-d .. i``, and ``P_j^[k] = f_i(t_{j+1}, .., t_{j+d-k}, t, .., t)`` with
``t`` repeated ``k`` times.

From blossoms follow the **Bézier form** of every span, ``b_r = f_i(a^{d-r}, b^r)``
on ``[a, b] = [t_i, t_{i+1}]`` (the result of Piegl & Tiller A5.6 DecomposeCurve,
§5.3, computed here for all spans at once), and **knot insertion** as corner
cutting (Boehm 1980, *Inserting new knots into B-spline curves*, CAD 12; Piegl &
Tiller A5.1): inserting ``t`` into span ``k`` puts ``d`` new points
``q_j = (1 - a_j) c_{j-1} + a_j c_j`` on the legs of the old polygon,
``a_j = (t - t_j) / (t_{j+d} - t_j)``, ``j = k-d+1 .. k``.

**Rational curves.** Every recursion runs on homogeneous points ``(w x, w y, w)``
and each returned point is projected. Weights come from ``curve.weights`` when
the curve has them (``None`` or all ones: the plain B-spline path), or from the
``weights=`` keyword, ``(n,)`` positive numbers, wrapped like the points on a
closed curve.

Conventions are the core's: the span of ``t`` is the ``i`` with
``t_i <= t < t_{i+1}`` (the right end of the domain in the last non-empty span);
a closed curve reduces ``t`` modulo its period. Pure numpy; bad input raises
``ValueError`` naming the problem and the value.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .curve import Curve

__all__ = [
    "de_boor",
    "de_boor_construction",
    "DeBoorConstruction",
    "blossom",
    "blossom_arguments",
    "BlossomLabels",
    "format_blossom",
    "bezier_pieces",
    "BezierPieces",
    "bezier_segments",
    "corner_cutting",
    "CornerCutting",
]


# --------------------------------------------------------------------------
# input checks
# --------------------------------------------------------------------------
def _check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


def _check_number(name: str, value) -> float:
    """``value`` as a finite float, or ``ValueError`` (bools, strings and arrays of size > 1 are refused)."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be one real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def _span_of(curve: Curve, t) -> tuple[float, int]:
    """``(t, i)``: ``t`` checked (reduced modulo the period on a closed curve) and its span ``t_i <= t < t_{i+1}``."""
    value = _check_number("t", t)
    lo, hi = curve.domain
    if not lo <= value <= hi:
        if not curve.closed:
            raise ValueError(f"t = {value} is outside the domain [{lo}, {hi}]")
        value = float(curve.reduce_parameters([value])[0])
    knots = curve.knots
    N = len(curve.coefficients)
    i = int(np.searchsorted(knots, value, "right")) - 1
    if i >= N:  # the right end belongs to the last non-empty span
        i = int(np.searchsorted(knots, knots[N], "left")) - 1
    return value, i


def _check_span(curve: Curve, span) -> int:
    """``span`` as the index of a non-empty span ``[t_span, t_{span+1})`` of the domain, or ``ValueError``."""
    if isinstance(span, (bool, np.bool_)) or not isinstance(span, numbers.Integral):
        raise ValueError(f"span must be an integer knot index, got {span!r}")
    span = int(span)
    d, knots, N = curve.degree, curve.knots, len(curve.coefficients)
    if not d <= span < N:
        raise ValueError(f"span {span} is not a span of the domain: the domain's spans are {d} .. {N - 1}")
    if not knots[span] < knots[span + 1]:
        raise ValueError(f"span {span} is empty: t_{span} = t_{span + 1} = {knots[span]}")
    return span


def _weights(curve: Curve, weights) -> np.ndarray | None:
    """The curve's ``(n,)`` weights, checked, or ``None`` when the curve is not rational (no weights, or all ones).

    ``weights=None`` takes ``curve.weights`` if the curve has them; explicit weights
    override them (the tests' way of exercising the rational path).
    """
    if weights is None:
        if getattr(curve, "rational", None) is False:
            return None
        weights = getattr(curve, "weights", None)
        if weights is None:
            return None
    try:
        w = np.asarray(weights, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"weights must be {curve.n} positive numbers: {exc}") from None
    if w.shape != (curve.n,):
        raise ValueError(f"weights must have shape ({curve.n},), one per control point, got {w.shape}")
    bad = np.flatnonzero(~(np.isfinite(w) & (w > 0)))
    if bad.size:
        raise ValueError(f"weights must be finite and positive, weight {bad[0]} is {w[bad[0]]}")
    if np.all(w == 1.0):
        return None
    return w


def _coefficient_weights(curve: Curve, w: np.ndarray, index) -> np.ndarray:
    """The weights of the coefficients ``c_index`` (``w_{index mod n}`` on a closed curve)."""
    return w[np.asarray(index) % curve.n] if curve.closed else w[index]


def _homogeneous(points: np.ndarray, w: np.ndarray | None) -> np.ndarray:
    """``(w x, w y, w)`` for each point, or the points themselves when ``w`` is ``None``."""
    if w is None:
        return points
    return np.concatenate([points * w[..., None], w[..., None]], axis=-1)


def _project(h: np.ndarray) -> np.ndarray:
    """``(X, Y, W) -> (X / W, Y / W)``; 2-column (non-rational) arrays pass through."""
    if h.shape[-1] == 2:
        return h
    return h[..., :2] / h[..., 2:]


@functools.lru_cache(maxsize=None)
def _triangle(d: int):
    """Index offsets of de Boor's triangle, all levels at once.

    Level ``k`` (``1..d``) row ``r`` (``0..d-k``) is ``j = i-d+k+r`` and divides by
    ``t_{j+d+1-k} - t_j``: the offsets from ``i`` of ``t_j`` and of ``t_{j+d+1-k}`` are
    ``-d+k+r`` and ``1+r``. Returns ``(lower, upper, bounds)``; level ``k`` occupies
    ``bounds[k-1] : bounds[k]`` of the flat arrays.
    """
    k = np.repeat(np.arange(1, d + 1), np.arange(d, 0, -1))
    bounds = np.concatenate([[0], np.cumsum(np.arange(d, 0, -1))])
    r = np.arange(k.size) - bounds[k - 1]
    lower, upper = -d + k + r, 1 + r
    for a in (lower, upper, bounds):
        a.setflags(write=False)
    return lower, upper, tuple(int(b) for b in bounds)


# --------------------------------------------------------------------------
# de Boor's algorithm
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class DeBoorConstruction:
    """Every point of de Boor's algorithm at one ``t`` (de Boor 1972; Piegl & Tiller A5.2).

    ``levels[k]`` (shape ``(d+1-k, 2)``) is ``T_{d-k+1}(t) ... T_d(t) [c_{i-d} .. c_i]``:
    ``levels[0]`` the control points ``c_{i-d} .. c_i``, ``levels[d][0]`` the point
    ``C(t)``; row ``r`` of level ``k`` is ``P_j^[k]`` with ``j = i-d+k+r``.
    ``alphas[k-1]`` (shape ``(d+1-k,)``) are the ratios of level ``k``,
    ``a = (t - t_j) / (t_{j+d+1-k} - t_j)`` (the entries ``w_{d-k+1,j}(t)`` of
    ``T_{d-k+1}``), and ``alpha_knots[k-1]`` the pairs ``(t_j, t_{j+d+1-k})``.
    ``level_weights[k]`` are the homogeneous weights of each point (all ones for a
    non-rational curve): on a rational curve the recursion runs on
    ``(w x, w y, w)``, so a point of level ``k`` lies on the segment between its
    two parents at the ratio ``a w_right / ((1 - a) w_left + a w_right)``, not at ``a``.
    ``coefficient_indices`` are ``i-d .. i`` and ``point_indices`` the control
    points they stand for (``mod n`` on a closed curve).
    """

    t: float
    span: int
    degree: int
    levels: tuple[np.ndarray, ...]
    alphas: tuple[np.ndarray, ...]
    alpha_knots: tuple[np.ndarray, ...]
    level_weights: tuple[np.ndarray, ...]
    coefficient_indices: np.ndarray
    point_indices: np.ndarray
    rational: bool

    @property
    def point(self) -> np.ndarray:
        """``C(t)``, shape ``(2,)``."""
        return self.levels[-1][0]

    def leg_ratios(self) -> tuple[np.ndarray, ...]:
        """Where each point of level ``k >= 1`` sits on the segment between its parents in the plane.

        Equal to :attr:`alphas` on a non-rational curve; on a rational one
        ``a w_{j} / ((1 - a) w_{j-1} + a w_{j})`` with the parents' homogeneous weights.
        """
        if not self.rational:
            return self.alphas
        out = []
        for k, a in enumerate(self.alphas, start=1):
            w = self.level_weights[k - 1]
            out.append(a * w[1:] / self.level_weights[k])
        return tuple(out)


def _de_boor_kernel(curve: Curve, t, weights):
    """``(t, i, w, H, a)`` shared by :func:`de_boor` and :func:`de_boor_construction`.

    ``t`` checked (reduced on a closed curve), ``i`` its span, ``w`` the weights or
    ``None``. ``H`` (shape ``((d+1)(d+2)/2, c)``) holds all levels one after the
    other, homogeneous (``c = 3``) for a rational curve: level 0 in rows ``0 .. d``,
    then ``d`` rows of level 1, and so on; ``a`` the ratios of all levels in the
    same order (:func:`_triangle`). About ``3d + 10`` small numpy operations.
    """
    t, i = _span_of(curve, t)
    w = _weights(curve, weights)
    d, knots = curve.degree, curve.knots
    lower, upper, bounds = _triangle(d)
    left = knots[lower + i]
    a = (t - left) / (knots[upper + i] - left)  # widths > 0: span i is not empty
    a2 = a[:, None]
    b2 = 1.0 - a2
    P = curve.coefficients[i - d : i + 1]
    c = 2 if w is None else 3
    H = np.empty(((d + 1) * (d + 2) // 2, c))
    if w is None:
        H[: d + 1] = P
    else:
        cw = _coefficient_weights(curve, w, np.arange(i - d, i + 1))
        np.multiply(P, cw[:, None], out=H[: d + 1, :2])
        H[: d + 1, 2] = cw
    start = 0
    for k in range(1, d + 1):
        stop = start + d + 2 - k  # level k-1 is H[start:stop]
        out = H[stop : stop + d + 1 - k]
        s = slice(bounds[k - 1], bounds[k])
        np.multiply(b2[s], H[start : stop - 1], out=out)
        out += a2[s] * H[start + 1 : stop]
        start = stop
    return t, i, w, H, a


def _level_views(flat: np.ndarray, d: int) -> tuple[np.ndarray, ...]:
    """Split the stacked levels into ``d + 1`` views, level ``k`` of ``d + 1 - k`` rows."""
    out, start = [], 0
    for k in range(d + 1):
        out.append(flat[start : start + d + 1 - k])
        start += d + 1 - k
    return tuple(out)


def _projected_levels(curve: Curve, i: int, w, H: np.ndarray) -> tuple[np.ndarray, ...]:
    """The levels in the plane: ``H`` itself when non-rational, else projected once (level 0 the points exactly)."""
    d = curve.degree
    if w is not None:
        H = H[:, :2] / H[:, 2:]
        H[: d + 1] = curve.coefficients[i - d : i + 1]
    H.setflags(write=False)
    return _level_views(H, d)


def de_boor(curve: Curve, t, *, weights=None) -> tuple[int, tuple[np.ndarray, ...]]:
    """De Boor's algorithm at one ``t``: ``(i, levels)``.

    ``i`` is the span of ``t`` (``t_i <= t < t_{i+1}``, after reducing ``t`` modulo
    the period on a closed curve). ``levels[0]`` is the ``(d+1, 2)`` array of the
    control points ``c_{i-d} .. c_i`` (``curve.coefficients[i-d : i+1]``, points
    ``p_{j mod n}`` when closed) and ``levels[k] = T_{d-k+1}(t) @ levels[k-1]``, shape
    ``(d+1-k, 2)``: row ``r`` is ``(1 - a) levels[k-1][r] + a levels[k-1][r+1]`` with
    ``a = w_{d-k+1,j}(t)``, ``j = i-d+k+r``. ``levels[d][0]`` is ``C(t)``.

    Rational curves (``curve.weights``, or ``weights=``): the recursion runs on
    ``(w x, w y, w)`` and every level is returned projected (``levels[0]`` the
    points themselves). An open curve refuses ``t`` outside its domain.
    :func:`de_boor_construction` gives the ratios, weights and indices as well.
    """
    curve = _check_curve(curve)
    _, i, w, H, _ = _de_boor_kernel(curve, t, weights)
    return i, _projected_levels(curve, i, w, H)


def de_boor_construction(curve: Curve, t, *, weights=None) -> DeBoorConstruction:
    """:func:`de_boor` with everything the editor draws and labels: see :class:`DeBoorConstruction`."""
    curve = _check_curve(curve)
    t, i, w, H, a = _de_boor_kernel(curve, t, weights)
    d, knots = curve.degree, curve.knots
    lower, upper, bounds = _triangle(d)
    a.setflags(write=False)
    alphas = tuple(a[bounds[k - 1] : bounds[k]] for k in range(1, d + 1))
    pairs = np.column_stack([knots[lower + i], knots[upper + i]])
    pairs.setflags(write=False)
    alpha_knots = tuple(pairs[bounds[k - 1] : bounds[k]] for k in range(1, d + 1))
    coefficient_indices = np.arange(i - d, i + 1)
    point_indices = coefficient_indices % curve.n if curve.closed else coefficient_indices.copy()
    weights_flat = np.ones(len(H)) if w is None else H[:, 2].copy()
    weights_flat.setflags(write=False)
    level_weights = _level_views(weights_flat, d)
    levels = _projected_levels(curve, i, w, H)
    return DeBoorConstruction(
        t=t,
        span=i,
        degree=d,
        levels=levels,
        alphas=alphas,
        alpha_knots=alpha_knots,
        level_weights=level_weights,
        coefficient_indices=coefficient_indices,
        point_indices=point_indices,
        rational=w is not None,
    )


# --------------------------------------------------------------------------
# blossoms
# --------------------------------------------------------------------------
def _blossom_kernel(knots: np.ndarray, d: int, spans: np.ndarray, P: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The polar form by de Boor's recursion with argument ``u[..., k-1]`` at level ``k``.

    ``spans`` (shape ``S``), ``P`` the windows ``c_{s-d} .. c_s`` (``S + (d+1, c)``) and
    ``u`` (``S + (d,)``) broadcast together; the result has shape ``S + (c,)``.
    Level ``k`` row ``r`` (``j = s-d+k+r``): ``(1 - a) P_r + a P_{r+1}``,
    ``a = (u_k - t_j) / (t_{j+d+1-k} - t_j)``.
    """
    for k in range(1, d + 1):
        r = np.arange(d + 1 - k)
        left = knots[spans[..., None] - d + k + r]
        right = knots[spans[..., None] + 1 + r]
        a = ((u[..., k - 1, None] - left) / (right - left))[..., None]
        P = (1.0 - a) * P[..., :-1, :] + a * P[..., 1:, :]
    return P[..., 0, :]


def blossom(curve: Curve, u, span, *, weights=None, homogeneous: bool = False) -> np.ndarray:
    """The polar form (blossom) ``f_i(u_1, .., u_d)`` of the polynomial piece on ``[t_i, t_{i+1})``, ``i = span``.

    Ramshaw's blossom: the unique function of ``d`` arguments that is symmetric,
    affine in each argument and equals the piece on the diagonal,
    ``f_i(t, .., t) = C(t)`` for ``t`` in the span. It gives back the control points
    of the span, ``c_j = f_i(t_{j+1}, .., t_{j+d})`` for ``j = i-d .. i``, and every
    point of de Boor's algorithm. Computed by de Boor's recursion with ``u_k`` at
    level ``k`` (Ramshaw 1989; Seidel 1989).

    ``u`` has shape ``(d,)`` (result ``(2,)``) or ``(..., d)`` for several argument
    lists at once (result ``(..., 2)``); the arguments may lie outside the span
    (the polynomial is extended). ``span`` must be a non-empty span of the domain,
    ``d <= span < N`` (``N = len(curve.coefficients)``) with ``t_span < t_{span+1}``.

    Rational curves: the blossom of the homogeneous piece ``(w x, w y, w)``,
    projected, or returned as is with ``homogeneous=True`` (shape ``(..., 3)``;
    for a non-rational curve the third coordinate is 1). Only the homogeneous
    blossom is multi-affine; the projected one is symmetric and has the same
    diagonal and control points.
    """
    curve = _check_curve(curve)
    d = curve.degree
    span = _check_span(curve, span)
    try:
        args = np.array(u, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"u must be {d} numbers (the blossom's arguments): {exc}") from None
    if args.ndim == 0 or args.shape[-1] != d:
        raise ValueError(f"a degree-{d} blossom takes {d} arguments, u has shape {args.shape}")
    bad = np.argwhere(~np.isfinite(args))
    if bad.size:
        raise ValueError(f"u must be finite, u{[int(x) for x in bad[0]]} is {args[tuple(bad[0])]}")
    w = _weights(curve, weights)
    index = np.arange(span - d, span + 1)
    P = curve.coefficients[index]
    if w is not None or homogeneous:
        cw = _coefficient_weights(curve, w, index) if w is not None else np.ones(d + 1)
        P = _homogeneous(P, cw)
    result = _blossom_kernel(curve.knots, d, np.asarray(span), P, args)
    return result if homogeneous else _project(result)


def _format_number(value: float, digits: int) -> str:
    """A knot value short: ``2`` not ``2.0``, ``2.5``, ``0.3333`` (``digits`` significant digits)."""
    value = float(value)
    if value == 0.0:
        return "0"  # also -0.0
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    text = f"{value:.{digits}g}"
    if "e" not in text and "." in text:
        text = text.rstrip("0").rstrip(".")
    return text


def format_blossom(args, is_parameter=None, *, symbol: str = "t", name: str = "f", digits: int = 4) -> str:
    """A blossom label: ``format_blossom([2.0, 3.0]) == "f(2, 3)"``.

    Knots are written short (``2`` not ``2.0``, at most ``digits`` significant
    digits). ``is_parameter`` (booleans, one per argument, as in
    :class:`BlossomLabels`) writes those arguments as ``symbol`` instead:
    ``format_blossom([2, 2.5, 3], [False, True, False]) == "f(2, t, 3)"``.
    """
    values = np.asarray(args, dtype=float).reshape(-1)
    if is_parameter is None:
        mask = np.zeros(values.size, dtype=bool)
    else:
        mask = np.asarray(is_parameter, dtype=bool).reshape(-1)
        if mask.size != values.size:
            raise ValueError(f"is_parameter has {mask.size} entries for {values.size} arguments")
    parts = [symbol if m else _format_number(v, digits) for v, m in zip(values, mask)]
    return f"{name}({', '.join(parts)})"


@dataclass(frozen=True)
class BlossomLabels:
    """Blossom arguments of the control points and (at a ``t``) of de Boor's points, as numbers.

    ``coefficient_arguments[j]`` (shape ``(N, d)``) are ``t_{j+1} .. t_{j+d}``, the
    arguments of ``c_j = f(t_{j+1}, .., t_{j+d})``; ``point_arguments`` (``(n, d)``)
    those of ``p_j``: coefficient ``j`` (on a closed curve ``p_j`` for ``j < d`` is
    also coefficient ``j + n``, whose arguments are these plus the period).

    With ``t`` given: ``span`` is its span ``i`` and ``levels[k]`` (shape
    ``(d+1-k, d)``) are the arguments of level ``k`` point ``r`` of de Boor's
    algorithm (``j = i-d+k+r``): ``t_{j+1} .. t_i``, then ``t`` repeated ``k`` times,
    then ``t_{i+1} .. t_{i+r}``, in increasing order; ``parameter_masks[k]`` marks
    the entries that are ``t``. Without ``t``, ``span`` is ``None`` and both are empty.
    """

    degree: int
    closed: bool
    coefficient_arguments: np.ndarray
    point_arguments: np.ndarray
    t: float | None
    span: int | None
    levels: tuple[np.ndarray, ...]
    parameter_masks: tuple[np.ndarray, ...]

    def point_label(self, j: int, **format_options) -> str:
        """``"f(t_{j+1}, .., t_{j+d})"`` for control point ``p_j`` (see :func:`format_blossom`)."""
        return format_blossom(self.point_arguments[j], **format_options)

    def level_label(self, k: int, r: int, symbolic: bool = False, **format_options) -> str:
        """The label of de Boor point ``r`` of level ``k``; ``symbolic=True`` writes ``t`` for the parameter."""
        if self.t is None:
            raise ValueError("these labels were made without a parameter t; pass t to blossom_arguments")
        mask = self.parameter_masks[k][r] if symbolic else None
        return format_blossom(self.levels[k][r], mask, **format_options)


def blossom_arguments(curve: Curve, t=None) -> BlossomLabels:
    """The blossom arguments that label the control points and, at ``t``, de Boor's points.

    For degree 2 and the page's knots ``{0,0,0,1,2,...}``, ``p_3 = f(t_4, t_5) = f(2, 3)``.
    ``t`` is checked and reduced like :func:`de_boor`'s. See :class:`BlossomLabels`.
    """
    curve = _check_curve(curve)
    d, knots = curve.degree, curve.knots
    N = len(curve.coefficients)
    coefficient_arguments = knots[np.arange(N)[:, None] + 1 + np.arange(d)]
    point_arguments = coefficient_arguments[: curve.n]
    if t is None:
        return BlossomLabels(d, curve.closed, coefficient_arguments, point_arguments, None, None, (), ())
    t, i = _span_of(curve, t)
    levels, masks = [], []
    for k in range(d + 1):
        rows, mrows = [], []
        for r in range(d + 1 - k):
            j = i - d + k + r
            before, after = knots[j + 1 : i + 1], knots[i + 1 : i + r + 1]
            rows.append(np.concatenate([before, np.full(k, t), after]))
            mrows.append(np.concatenate([np.zeros(before.size, bool), np.ones(k, bool), np.zeros(after.size, bool)]))
        levels.append(np.array(rows).reshape(d + 1 - k, d))
        masks.append(np.array(mrows, dtype=bool).reshape(d + 1 - k, d))
    return BlossomLabels(d, curve.closed, coefficient_arguments, point_arguments, t, i, tuple(levels), tuple(masks))


# --------------------------------------------------------------------------
# Bézier pieces
# --------------------------------------------------------------------------
class BezierPieces(NamedTuple):
    """The Bézier form of every non-empty span of the domain (see :func:`bezier_pieces`).

    ``spans`` ``(S,)`` knot indices ``i``; ``left``, ``right`` ``(S,)`` the span ends
    ``t_i``, ``t_{i+1}``; ``points`` ``(S, d+1, 2)`` the Bézier control points;
    ``weights`` ``(S, d+1)`` their weights (all ones for a non-rational curve).
    """

    spans: np.ndarray
    left: np.ndarray
    right: np.ndarray
    points: np.ndarray
    weights: np.ndarray

    @property
    def rational(self) -> bool:
        """Whether any weight differs from 1."""
        return bool(np.any(self.weights != 1.0))


def bezier_pieces(curve: Curve, *, weights=None) -> BezierPieces:
    """The Bézier control points of every non-empty span of the domain, all spans at once.

    On the span ``[a, b] = [t_i, t_{i+1}]`` the piece is the degree-``d`` Bézier
    curve with control points ``b_r = f_i(a, .., a, b, .., b)`` (``d - r`` times
    ``a``, ``r`` times ``b``), ``f_i`` the span's blossom: the points Piegl & Tiller's
    A5.6 (DecomposeCurve, §5.3) obtains by raising every interior knot to
    multiplicity ``d``. Here they come from the blossom directly, one vectorised
    de Boor recursion over all spans and all ``d + 1`` points together; the
    arguments lie in the span, so every step is a convex combination.

    Rational curves: the homogeneous blossom, projected; ``weights[s, r]`` is the
    homogeneous weight of ``b_r`` on span ``s``, so the rational Bézier curve with
    these points and weights is the original piece.
    """
    curve = _check_curve(curve)
    w = _weights(curve, weights)
    d, knots = curve.degree, curve.knots
    N = len(curve.coefficients)
    s = np.arange(d, N)
    s = s[knots[s] < knots[s + 1]]
    a, b = knots[s], knots[s + 1]
    window = s[:, None] - d + np.arange(d + 1)  # (S, d+1)
    P = curve.coefficients[window]
    if w is not None:
        P = _homogeneous(P, _coefficient_weights(curve, w, window))
    # Point r takes b at levels 1..r and a at levels r+1..d. After level k the points
    # r >= k have all taken b so far and share one state: level k keeps k + 1 states,
    # the k that take a and the last one (all b) that also takes b.
    P = P[:, None]  # (S, states, window, c)
    for k in range(1, d + 1):
        r = np.arange(d + 1 - k)
        left = knots[s[:, None] - d + k + r]  # (S, d+1-k): t_j, j = s-d+k+r
        width = knots[s[:, None] + 1 + r] - left  # t_{j+d+1-k} - t_j > 0
        alpha_a = ((a[:, None] - left) / width)[:, None, :, None]
        alpha_b = ((b[:, None] - left) / width)[:, None, :, None]
        take_a = (1.0 - alpha_a) * P[:, :, :-1] + alpha_a * P[:, :, 1:]
        take_b = (1.0 - alpha_b) * P[:, -1:, :-1] + alpha_b * P[:, -1:, 1:]
        P = np.concatenate([take_a, take_b], axis=1)
    result = P[:, :, 0]  # (S, d+1, c)
    if w is None:
        points, pw = result, np.ones(result.shape[:2])
    else:
        points, pw = _project(result), result[..., 2]
    return BezierPieces(s, a, b, points, pw)


@functools.lru_cache(maxsize=1)
def _curve_takes_weights() -> bool:
    """Whether :class:`Curve` has a ``weights`` argument yet (rational curves are being added to the core)."""
    try:
        return "weights" in inspect.signature(Curve).parameters
    except (TypeError, ValueError):  # pragma: no cover - Curve always has a signature
        return False


def bezier_segments(curve: Curve, *, weights=None) -> list[Curve]:
    """One :class:`Curve` per non-empty span of the domain: the span's piece as a Bézier curve.

    Each has the curve's degree ``d``, the ``d + 1`` control points of
    :func:`bezier_pieces` and the single-span clamped knots ``[a]*(d+1) + [b]*(d+1)``
    on ``[a, b] = [t_i, t_{i+1}]``, so on its span it equals the original to
    rounding. A rational curve's segments carry their weights (``weights=``); this
    needs :class:`Curve` to take weights, and raises ``ValueError`` until it does.
    """
    pieces = bezier_pieces(curve, weights=weights)
    d = curve.degree
    rational = pieces.rational
    if rational and not _curve_takes_weights():
        raise ValueError("this curve is rational, but Curve does not take weights yet: use bezier_pieces")
    out = []
    for a, b, p, w in zip(pieces.left, pieces.right, pieces.points, pieces.weights):
        knots = np.concatenate([np.full(d + 1, a), np.full(d + 1, b)])
        out.append(Curve(p, d, knots, weights=w) if rational else Curve(p, d, knots))
    return out


# --------------------------------------------------------------------------
# knot insertion as corner cutting
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class CornerCutting:
    """Boehm's knot insertion drawn as corner cutting (see :func:`corner_cutting`).

    ``old_points`` ``(n, 2)`` and ``new_points`` ``(n+1, 2)`` are the polygons before
    and after (closed polygons when ``closed``), ``new_points`` in the order of
    ``curve.insert_knot(t).points``; ``new_knots`` the knot vector after. New point
    ``m`` lies on the old leg ``legs[m] = (a, b)`` (indices into ``old_points``):
    ``new_points[m] = (1 - ratios[m]) old_points[a] + ratios[m] old_points[b]``.
    ``cut[m]`` marks the ``d`` points the insertion computes; the others are old
    points kept (``a == b``, ratio 0). ``alphas`` are Boehm's
    ``a_j = (t - t_j) / (t_{j+d} - t_j)``; on a rational curve they blend the
    homogeneous points, so the ratio in the plane is
    ``a w_b / ((1 - a) w_a + a w_b)`` and ``new_weights`` the blended weights
    (``old_weights`` and ``new_weights`` are ``None`` for a non-rational curve).
    ``span`` is the span ``k`` of ``t`` before insertion (``t`` becomes knot ``k + 1``).
    """

    t: float
    span: int
    degree: int
    closed: bool
    old_points: np.ndarray
    new_points: np.ndarray
    new_knots: np.ndarray
    legs: np.ndarray
    ratios: np.ndarray
    alphas: np.ndarray
    cut: np.ndarray
    old_weights: np.ndarray | None
    new_weights: np.ndarray | None

    def curve(self) -> Curve:
        """The curve after the insertion (with ``new_weights`` once :class:`Curve` takes weights)."""
        if self.new_weights is None:
            return Curve(self.new_points, self.degree, self.new_knots, closed=self.closed)
        if not _curve_takes_weights():
            raise ValueError("this curve is rational, but Curve does not take weights yet")
        return Curve(self.new_points, self.degree, self.new_knots, closed=self.closed, weights=self.new_weights)


def _insertion_parameter(curve: Curve, t) -> tuple[float, int]:
    """``t`` checked for insertion as :meth:`Curve.insert_knot` checks it, and its span ``k``."""
    value = _check_number("knot value t", t)
    lo, hi = curve.domain
    if curve.closed:
        value = float(curve.reduce_parameters([value])[0]) if not lo <= value <= hi else value
        if value == hi:
            value = lo
    elif not lo <= value <= hi:
        raise ValueError(f"cannot insert a knot at t = {value}: it is outside the domain [{lo}, {hi}]")
    knots, d = curve.knots, curve.degree
    m = int(np.searchsorted(knots, value, "right") - np.searchsorted(knots, value, "left"))
    if m + 1 > d:
        if not curve.closed and m == d + 1 and value in (lo, hi):
            end = "start" if value == lo else "end"
            raise ValueError(
                f"cannot insert a knot at t = {value}: it is the clamped {end} of the domain, "
                f"where the knot already has multiplicity {d + 1}"
            )
        raise ValueError(
            f"cannot insert knot t = {value}: its multiplicity {m} would become {m + 1}, above the degree {d}"
        )
    return value, _span_of(curve, value)[1]


def _extended_knots(curve: Curve, j: np.ndarray) -> np.ndarray:
    """Knots ``t_j`` of a closed curve for any index, ``t_{j+n} = t_j + T``; stored values where stored."""
    knots, n, T = curve.knots, curve.n, curve.period
    size = len(knots)
    r = np.where(j < 0, -((-j + n - 1) // n), np.where(j >= size, (j - size) // n + 1, 0))
    return knots[j - r * n] + r * T


def corner_cutting(curve: Curve, t, *, weights=None) -> CornerCutting:
    """Knot insertion at ``t`` as corner cutting: the old polygon, the new one, and where each new point sits.

    Boehm's algorithm (Boehm 1980; Piegl & Tiller A5.1): for ``t`` in span
    ``t_k <= t < t_{k+1}`` the new coefficients are ``c_j`` (``j <= k-d``),
    ``(1 - a_j) c_{j-1} + a_j c_j`` with ``a_j = (t - t_j) / (t_{j+d} - t_j)``
    (``k-d+1 <= j <= k``: ``d`` points cut into the legs ``c_{j-1} c_j``), and
    ``c_{j-1}`` beyond. On a closed curve the periodic copies ``t + rT`` are
    inserted too (the new coefficients repeat with period ``n + 1``) and the new
    polygon is numbered as :meth:`Curve.insert_knot` numbers it. ``t`` is checked
    as ``insert_knot`` checks it: in the domain (reduced modulo the period when
    closed) and the knot's multiplicity at most ``d`` afterwards. Rational:
    see :class:`CornerCutting`.
    """
    curve = _check_curve(curve)
    w = _weights(curve, weights)
    t, k = _insertion_parameter(curve, t)
    d, knots, n = curve.degree, curve.knots, curve.n
    j = np.arange(k - d + 1, k + 1)  # the cut points; t_j .. t_{j+d} are stored knots
    width = knots[j + d] - knots[j]
    a = np.where(width > 0, (t - knots[j]) / np.where(width > 0, width, 1.0), 0.0)
    if curve.closed:
        # one period of new coefficients, j = k-d+1 .. k+n+1-d; new point m is the one with j = m mod (n+1)
        jj = np.arange(k - d + 1, k + n + 2 - d)
        first, second = (jj - 1) % n, jj % n
        m = jj % (n + 1)
        order = np.argsort(m)
        jj, first, second = jj[order], first[order], second[order]
        cut = jj <= k
    else:
        jj = np.arange(n + 1)
        cut = (jj >= k - d + 1) & (jj <= k)
        first = np.where(jj <= k - d, jj, jj - 1)
        second = np.where(cut, jj, first)
    alphas = np.zeros(n + 1)
    alphas[cut] = a[jj[cut] - (k - d + 1)]
    second = np.where(cut, second, first)
    P = curve.points
    if w is None:
        ratios = alphas
        new_points = (1.0 - ratios)[:, None] * P[first] + ratios[:, None] * P[second]
        new_weights = None
    else:
        H = _homogeneous(P, w)
        Hn = (1.0 - alphas)[:, None] * H[first] + alphas[:, None] * H[second]
        new_weights = Hn[:, 2]
        ratios = alphas * w[second] / new_weights
        new_points = _project(Hn)
        new_points[~cut] = P[first[~cut]]
    if curve.closed:
        new_knots = _closed_knots_after(curve, t, k)
    else:
        new_knots = np.insert(knots, k + 1, t)
    legs = np.column_stack([first, second])
    return CornerCutting(
        t=t,
        span=k,
        degree=d,
        closed=curve.closed,
        old_points=P,
        new_points=new_points,
        new_knots=new_knots,
        legs=legs,
        ratios=ratios,
        alphas=alphas,
        cut=cut,
        old_weights=None if w is None else w.copy(),
        new_weights=new_weights,
    )


def _closed_knots_after(curve: Curve, t: float, k: int) -> np.ndarray:
    """The ``n + 2d + 2`` knots ``s_0 ..`` of a closed curve after inserting ``t`` (span ``k``) and its copies.

    Numbered as :meth:`Curve.insert_knot` numbers them, so that ``s_d = t_d``:
    ``s_j = t_j`` for ``k-n < j <= k``, ``s_{k+1} = t``, ``s_j = t_{j-1}`` for
    ``k+2 <= j <= k+n+1``, and the copies ``t -/+ T`` at ``k-n`` and ``k+n+2``
    (``t_j`` extended by the period where the stored vector ends). A copy is
    placed relative to its neighbouring knot, as ``insert_knot`` does, so rounding
    never makes the vector decrease.
    """
    n, d = curve.n, curve.degree
    s = np.arange(n + 2 * d + 2)
    old = np.where(s < k - n, s + 1, np.where(s <= k, s, np.where(s <= k + n + 1, s - 1, s - 2)))
    out = _extended_knots(curve, old)
    out[s == k + 1] = t
    offset = t - curve.knots[k]
    for copy, base in ((k - n, k - n), (k + n + 2, k + n)):
        if 0 <= copy < out.size:
            lo_knot, hi_knot = _extended_knots(curve, np.array([base, base + 1]))
            out[copy] = min(max(lo_knot + offset, lo_knot), hi_knot)
    return out
