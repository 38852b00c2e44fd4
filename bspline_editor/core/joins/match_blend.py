"""Match a curve's end to another curve, and blend two ends with a new curve, with G0–G3 continuity.

Both read the join as the path ``a → b`` (see :mod:`.continuity`) and work with the path's
derivatives ``D_r`` (``r = 0 .. k``) at each end. Matching the derivatives up to order ``k``
under a linear change of parameter ``t ↦ λ t`` (``D_r ↦ λ^r D_r``) is C^k of a
reparametrization, which is G^k (Farin, *Curves and Surfaces for CAGD*, §11.2); the scale ``λ``
keeps the moving curve's own speed at its end.

- :func:`match` (Rhino's Match): at a clamped end the ``r``-th derivative depends only on the
  last ``r + 1`` control points, through the lower triangular matrix of the basis functions'
  derivatives there (Piegl & Tiller eq. 3.8, A2.3); so for G_k only the last ``k + 1`` points
  of ``a`` move, solved from that triangle, and every other point stays bit for bit. A
  rational ``a`` is matched in homogeneous coordinates with its weights kept:
  ``(w C)^(r) = Σ_i binom(r, i) w^(i) C^(r-i)`` (Piegl & Tiller eq. 4.8).
- :func:`blend` (Rhino's BlendCrv): a Bézier curve of degree ``2k + 1`` from ``a``'s end to
  ``b``'s whose derivatives up to ``k`` at both ends are the path's (``d^r/dt^r`` of a Bézier
  curve at its ends: ``n!/(n-r)! Δ^r P_0`` and ``n!/(n-r)! ∇^r P_n``, Piegl & Tiller eq. 1.10,
  Farin §5.3), the first derivatives ``bulge`` times the chord long.
"""

from __future__ import annotations

import math

import numpy as np

from ..basis_functions.basis import basis_matrix
from ..curve.clamping import clamped
from ..curve.curve import Curve, check_curve
from ..curve.operations import insert_knot
from .continuity import ENDS
from .split_merge import reversed_curve

__all__ = ["blend", "match"]


def _check(a: Curve, a_end: str, b: Curve, b_end: str, level: int, lowest: int) -> int:
    for name, curve, end in (("a", a, a_end), ("b", b, b_end)):
        if end not in ENDS:
            raise ValueError(f"{name}_end must be 'start' or 'end', got {end!r}")
        if curve.closed:
            raise ValueError(f"curve {name} is closed: it has no ends to join")
    if isinstance(level, bool) or not isinstance(level, (int, np.integer)) or not lowest <= level <= 3:
        raise ValueError(f"the continuity must be an integer G{lowest} .. G3 ({lowest} .. 3), got {level!r}")
    return int(level)


def _path_derivatives(curve: Curve, end: str, outward: bool, k: int) -> list[np.ndarray]:
    """``D_0 .. D_k`` of the path ``a → b`` at ``curve``'s ``end`` (``outward``: the path leaves the curve there)."""
    lo, hi = curve.domain
    t = np.array([hi if end == "end" else lo])
    sign = 1.0 if (end == "end") == outward else -1.0
    return [sign**r * curve.evaluate(t, r)[0] for r in range(k + 1)]


def _scaled(D: list[np.ndarray], factor: float) -> list[np.ndarray]:
    return [d * factor**r for r, d in enumerate(D)]


#: An end whose tangent, times its curve's parameter width, is shorter than this part of the curves'
#: size has no direction to match (its last control points coincide, to rounding).
NO_TANGENT = 1e-9


def _check_tangents(ends, size: float) -> None:
    """``ValueError`` naming the first of ``ends`` (``(name, curve, D)``) whose end has no tangent."""
    for name, curve, D in ends:
        lo, hi = curve.domain
        if not float(np.hypot(*D[1])) * (hi - lo) > NO_TANGENT * size:
            raise ValueError(
                f"curve {name} has no tangent at its end (its last control points coincide): "
                f"there is no direction to join along; move them apart"
            )


def _size(a: Curve, b: Curve) -> float:
    """The diagonal of the box around both curves' control points (1 for a single point)."""
    p = np.vstack([a.points, b.points])
    diagonal = float(np.hypot(*(p.max(axis=0) - p.min(axis=0))))
    return diagonal if diagonal > 0 else 1.0


def _speed_scale(own: list[np.ndarray], other: list[np.ndarray]) -> float:
    """λ with ``|λ other_1| = |own_1|`` (1 where either has no speed)."""
    if len(own) < 2:
        return 1.0
    s_own, s_other = float(np.hypot(*own[1])), float(np.hypot(*other[1]))
    return s_own / s_other if s_own > 0 and s_other > 0 else 1.0


def _with_end_derivatives(curve: Curve, targets: list[np.ndarray]) -> Curve:
    """``curve`` (open, clamped, its end the path's end: derivatives taken with its parameter) with its last
    ``len(targets)`` control points solved so that its derivatives at the end are ``targets``."""
    k = len(targets) - 1
    d = curve.degree
    hi = curve.domain[1]
    while curve.n < k + 2 or d < k:  # the start must not move: at least k + 2 points (and derivatives up to k exist)
        if d < k:
            raise ValueError(f"a curve of degree {d} cannot be matched with G{k}: raise its degree to {k} first")
        knots = curve.knot_values_in_domain()
        widths = np.diff(knots)
        last = int(np.flatnonzero(widths > 0)[-1])
        curve = insert_knot(curve, 0.5 * (knots[last] + knots[last + 1]))
    n = curve.n
    M = np.array([basis_matrix(curve.knots, d, [hi], r)[0, n - k - 1 :] for r in range(k + 1)])  # (k+1, k+1)
    points = curve.points.copy()
    if curve.rational:
        w = curve.weights
        wd = [float(basis_matrix(curve.knots, d, [hi], r)[0] @ w) for r in range(k + 1)]  # w^(r) at the end
        H = [sum(math.comb(r, i) * wd[i] * targets[r - i] for i in range(r + 1)) for r in range(k + 1)]
        fixed = np.array([basis_matrix(curve.knots, d, [hi], r)[0, : n - k - 1] @ (points[: n - k - 1] * w[: n - k - 1, None]) for r in range(k + 1)])
        solved = np.linalg.solve(M * w[None, n - k - 1 :], np.array(H) - fixed)
    else:
        fixed = np.array([basis_matrix(curve.knots, d, [hi], r)[0, : n - k - 1] @ points[: n - k - 1] for r in range(k + 1)])
        solved = np.linalg.solve(M, np.array(targets) - fixed)
    points[n - k - 1 :] = solved
    return curve.with_points(points)


def match(a: Curve, a_end: str, b: Curve, b_end: str, continuity: int, keep: str = "b"):
    """``a`` with its ``a_end`` moved to meet ``b``'s ``b_end`` with G``continuity`` (0–3); ``b`` unchanged.

    With ``keep="both"`` both ends move half way and ``(a, b)`` is returned. Only the last
    ``continuity + 1`` control points of ``a`` (at its named end) move; if ``a`` has too few,
    knots are inserted in its end span first (the shape kept). ``ValueError`` for a closed
    curve, an unknown end or ``keep``, a continuity outside 0–3 or above ``a``'s degree.
    """
    a, b = check_curve(a), check_curve(b)
    k = _check(a, a_end, b, b_end, continuity, 0)
    if keep not in ("b", "both"):
        raise ValueError(f"keep must be 'b' or 'both', got {keep!r}")
    # run a toward its named end and b away from its named end, both clamped
    a_run = clamped(a if a_end == "end" else reversed_curve(a))
    b_run = clamped(b if b_end == "start" else reversed_curve(b))
    A = _path_derivatives(a_run, "end", True, k)
    B = _path_derivatives(b_run, "start", False, k)
    if k >= 1:  # the scale λ = |a'| / |b'|: a vanishing speed on either side makes it 0 or without bound
        _check_tangents((("a", a_run, A), ("b", b_run, B)), _size(a, b))
    B_on_a = _scaled(B, _speed_scale(A, B))
    targets = B_on_a if keep == "b" else [(x + y) / 2 for x, y in zip(A, B_on_a)]
    new_a = _with_end_derivatives(a_run, targets)
    new_a = new_a if a_end == "end" else reversed_curve(new_a)
    if keep == "b":
        return new_a
    # b's start, run backwards (its end toward the join), takes the same targets in its own speed
    b_back = reversed_curve(b_run)
    scale = _speed_scale(_path_derivatives(b_back, "end", True, k), targets)
    b_targets = [(-1.0) ** r * t for r, t in enumerate(_scaled(targets, scale))]
    new_b = reversed_curve(_with_end_derivatives(b_back, b_targets))
    return new_a, (new_b if b_end == "start" else reversed_curve(new_b))


def blend(a: Curve, a_end: str, b: Curve, b_end: str, continuity: int, bulge=(1.0, 1.0)) -> Curve:
    """A new curve from ``a``'s ``a_end`` to ``b``'s ``b_end`` with G``continuity`` (1–3) at both ends.

    A Bézier curve of degree 3, 5 or 7 on ``[0, 1]``; ``bulge`` scales the two end tangents
    (1: as long as the chord between the ends). ``ValueError`` for bad ends, a closed curve, a
    continuity outside 1–3, a bulge that is not positive, or ends that coincide.
    """
    a, b = check_curve(a), check_curve(b)
    k = _check(a, a_end, b, b_end, continuity, 1)
    try:
        ba, bb = (float(v) for v in bulge)
    except (TypeError, ValueError):
        raise ValueError(f"bulge must be two positive numbers, got {bulge!r}") from None
    if not (ba > 0 and bb > 0 and math.isfinite(ba) and math.isfinite(bb)):
        raise ValueError(f"bulge must be two positive numbers, got {bulge!r}")
    A = _path_derivatives(a, a_end, True, k)
    B = _path_derivatives(b, b_end, False, k)
    chord = float(np.hypot(*(B[0] - A[0])))
    if chord == 0:
        raise ValueError("the two ends coincide: there is nothing to blend (match them instead)")
    _check_tangents((("a", a, A), ("b", b, B)), _size(a, b))
    A = _scaled(A, ba * chord / float(np.hypot(*A[1])))
    B = _scaled(B, bb * chord / float(np.hypot(*B[1])))
    n = 2 * k + 1
    P = np.zeros((n + 1, 2))
    for r in range(k + 1):  # Δ^r P_0 = (n-r)!/n! A_r and ∇^r P_n = (n-r)!/n! B_r
        f = math.factorial(n - r) / math.factorial(n)
        P[r] = f * A[r] - sum(math.comb(r, j) * (-1) ** (r - j) * P[j] for j in range(r))
        P[n - r] = ((-1) ** r) * (f * B[r] - sum(math.comb(r, j) * (-1) ** j * P[n - j] for j in range(r)))
    return Curve(P, n, np.concatenate([np.zeros(n + 1), np.ones(n + 1)]))
