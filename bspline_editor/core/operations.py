"""Editing operations on curves: pure numpy, each returns a new :class:`Curve`.

Shape-preserving (the curve is the same to rounding error):

* :func:`insert_knot` -- Boehm's algorithm: a knot ``t`` in span
  ``t_k <= t < t_{k+1}`` replaces the points ``p_{k-d+1} .. p_k`` by
  ``q_i = (1 - a_i) p_{i-1} + a_i p_i`` with ``a_i = (t - t_i) / (t_{i+d} - t_i)``
  and adds one point.
* :func:`elevate_degree` -- degree ``d + 1`` with every knot's multiplicity one
  higher, by Prautzsch's averaging: each new point is the mean of ``d + 1``
  points of the curve on refined knot vectors (the degree-``d + 1`` blossom is
  the mean of the degree-``d`` blossoms that leave out one argument), so only
  knot insertion and averaging are needed: exact to rounding, no error growth.

Shape-changing (what the user asked for, as locally as possible):

* :func:`remove_knot` -- Tiller's knot removal, solved as a small least-squares
  problem: exact when the curve allows it, otherwise the closest points in the
  least-squares sense to the ones the removed knot's insertion would give back.
* :func:`delete_point`, :func:`add_point` -- one point and one knot fewer/more.

Closed curves are edited through their periodic extension: the knot vector and
the points are unrolled over several periods, every periodic copy of the change
is made there, and one period is cut out again, so the result is periodic with
the closed model's ``n`` points and ``n + 2d + 1`` knots.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .curve import Curve

__all__ = [
    "insert_knot",
    "elevate_degree",
    "can_elevate_degree",
    "remove_knot",
    "delete_point",
    "add_point",
    "added_point_index",
    "removal_error",
]


def _copies(curve: Curve) -> range:
    """The periodic copies ``r`` (shift by ``r`` periods) of an edit that reach the cut-out period.

    The cut-out knots span ``n + 2d + 1`` indices, so copies up to
    ``ceil((2d + 1) / n) + 1`` periods away matter; listed right to left so that
    editing one copy leaves the indices of the ones still to come unchanged.
    """
    reach = -(-(2 * curve.degree + 1) // curve.n) + 1
    return range(reach, -reach - 1, -1)


# --------------------------------------------------------------------------
# array kernels (open representation: knots U, coefficients C, degree d)
# --------------------------------------------------------------------------
def _boehm(U: np.ndarray, C: np.ndarray, d: int, t: float, k: int):
    """Insert ``t`` (with ``U[k] <= t <= U[k+1]``) once into span ``k``: new ``(U, C)``.

    ``q_i = (1 - a_i) c_{i-1} + a_i c_i`` for ``k-d+1 <= i <= k``, one numpy
    expression over the ``d`` changed points.
    """
    i = np.arange(k - d + 1, k + 1)
    width = U[i + d] - U[i]
    a = np.where(width > 0, (t - U[i]) / np.where(width > 0, width, 1.0), 0.0)[:, None]
    blended = (1.0 - a) * C[i - 1] + a * C[i]
    C2 = np.concatenate([C[: k - d + 1], blended, C[k:]])
    U2 = np.concatenate([U[: k + 1], [t], U[k + 1 :]])
    return U2, C2


def _cluster(U: np.ndarray, j: int) -> tuple[int, int]:
    """Index range ``lo <= i < hi`` of the knots equal to ``U[j]``."""
    v = U[j]
    return int(np.searchsorted(U, v, "left")), int(np.searchsorted(U, v, "right"))


def _removal_system(U: np.ndarray, C: np.ndarray, d: int, j: int):
    """The equations of removing one copy of knot ``U[j]``.

    With ``V`` the knots without it and ``k = last - 1`` (``last`` the end of
    ``U[j]``'s run of ``s`` equal knots), inserting ``u = U[j]`` into ``V`` gives
    back ``C`` from the unknown ``P``:  ``C_i = P_i`` (``i <= k-d``),
    ``C_i = (1 - a_i) P_{i-1} + a_i P_i`` (``k-d < i <= k-s+1``), ``C_i = P_{i-1}``
    beyond.  Returns ``(V, k, s, A, b)``: the ``d - s + 1`` by ``d - s``
    least-squares system ``A x = b`` for ``P_{k-d+1} .. P_{k-s}``.
    """
    lo, hi = _cluster(U, j)
    s = hi - lo
    last = hi - 1
    u = U[last]
    V = np.delete(U, last)
    k = last - 1
    rows = np.arange(k - d + 1, k - s + 2)  # the equations with 0 < a_i < 1
    a = (u - V[rows]) / (V[rows + d] - V[rows])
    m = d - s  # unknowns
    A = np.zeros((m + 1, m))
    b = C[rows].copy()
    e = np.arange(m + 1)
    left_known = C[k - d]
    right_known = C[k - s + 2]
    # coefficient (1 - a_i) multiplies P_{i-1}: unknown column e-1, known P_{k-d} for e = 0
    A[e[1:], e[1:] - 1] = 1.0 - a[1:]
    b[0] -= (1.0 - a[0]) * left_known
    # coefficient a_i multiplies P_i: unknown column e, known P_{k-s+1} for e = m
    A[e[:-1], e[:-1]] = a[:-1]
    b[m] -= a[m] * right_known
    return V, k, s, A, b


def _remove_once(U: np.ndarray, C: np.ndarray, d: int, j: int):
    """Remove one copy of knot ``U[j]``: new ``(U, C, residual)``.

    The ``d - s`` changed points solve the removal equations in the
    least-squares sense; ``residual`` is the largest misfit, zero (to rounding)
    when the curve is unchanged by the removal.
    """
    lo, hi = _cluster(U, j)
    if hi - lo == d + 1:  # a break: the curve's two end points there merge into their midpoint
        V = np.delete(U, hi - 1)
        mid = 0.5 * (C[lo - 1] + C[lo])
        P = np.concatenate([C[: lo - 1], mid[None], C[lo + 1 :]])
        return V, P, float(np.max(np.abs(C[lo] - C[lo - 1]))) / 2
    V, k, s, A, b = _removal_system(U, C, d, j)
    m = d - s
    if m > 0:
        x, *_ = np.linalg.lstsq(A, b, rcond=None)
        residual = float(np.max(np.abs(A @ x - b))) if len(b) else 0.0
    else:
        x = np.zeros((0, 2))
        residual = float(np.max(np.abs(b)))
    # new P: C[: k-d+1], x, C[k-s+2:]  (P_{k-s+1..} = C_{k-s+2..})
    P = np.concatenate([C[: k - d + 1], x, C[k - s + 2 :]])
    return V, P, residual


def _boehm_many(U: np.ndarray, C: np.ndarray, d: int, values: np.ndarray, spans: np.ndarray):
    """Boehm's insertion of several knots at once, each into its span of ``U``.

    The spans must be more than ``d`` apart, so that no insertion touches the
    points or knots another one reads; then all are one numpy expression.
    """
    i = spans[:, None] - d + 1 + np.arange(d)  # (B, d): the points each insertion changes
    width = U[i + d] - U[i]
    a = np.where(width > 0, (values[:, None] - U[i]) / np.where(width > 0, width, 1.0), 0.0)[..., None]
    blended = (1.0 - a) * C[i - 1] + a * C[i]  # (B, d, 2)
    C2 = np.insert(C, spans, 0.0, axis=0)
    shift = np.arange(len(spans))[:, None]  # insertions before each one
    C2[i + shift] = blended
    return np.insert(U, spans + 1, values), C2


def _refine(U: np.ndarray, C: np.ndarray, d: int, new_knots: np.ndarray):
    """The coefficients on ``U`` plus ``new_knots`` (sorted, inside the domain, each in its own span).

    Boehm's algorithm (convex combinations only), in ``d + 1`` vectorised rounds:
    every ``(d+1)``-th new knot per round, so the insertions of a round are
    independent.
    """
    last = int(np.searchsorted(U, U[len(U) - d - 1], "left")) - 1
    for r in range(d + 1):
        values = new_knots[r :: d + 1]
        if values.size == 0:
            continue
        spans = np.minimum(np.searchsorted(U, values, "right") - 1, last)
        U, C = _boehm_many(U, C, d, values, spans)
        last += int(values.size)
    return U, C


def _elevate_piece(U: np.ndarray, C: np.ndarray, d: int):
    """Raise a clamped spline whose interior knots have multiplicity ``<= d`` to degree ``d + 1``.

    Prautzsch's averaging: with ``u`` the knots with every multiplicity one higher,
    the new coefficient ``i`` is the elevated blossom
    ``P(u_{i+1}, .., u_{i+d+1}) = 1/(d+1) sum_l P(.. without u_{i+l} ..)`` and each
    term is a coefficient of the curve on a refinement of ``U``: for
    ``l = 0 .. d`` the refinement is ``u`` without the knots ``u_j``, ``j = l mod (d+1)``
    (ends kept at multiplicity ``d + 1``). Only knot insertion and averaging, so
    convex combinations throughout: no error growth.
    """
    values, counts = np.unique(U, return_counts=True)
    u = np.repeat(values, counts + 1)
    L = len(u)
    N2 = L - d - 2
    out = np.zeros((N2, 2))
    i = np.arange(N2)
    idx = np.arange(L)
    interior_values = values[1:-1]
    run_start = np.concatenate([[0], np.cumsum(counts + 1)])  # run r is u[run_start[r] : run_start[r+1]]
    for l in range(d + 1):
        removed = idx % (d + 1) == l
        # how many knots of each run this refinement keeps
        kept = np.add.reduceat(~removed, run_start[:-1])
        pre = d + 1 - kept[0]  # clamped ends stay at multiplicity d + 1
        extra = interior_values[kept[1:-1] > counts[1:-1]]  # runs that keep m + 1 copies: one insertion
        _, Cl = _refine(U, C, d, extra)
        p = i + 1 + (l - (i + 1)) % (d + 1)  # the omitted argument's index in u
        first = np.where(p == i + 1, i + 2, i + 1)
        below = (first - l + d) // (d + 1)  # removed indices < first
        q = first - below + pre - 1
        out += Cl[q]
    out /= d + 1
    out[0], out[-1] = C[0], C[-1]  # the clamped ends: P(a, .., a) = C(a) = c_0, exactly
    return u, out


def _elevate_clamped(U: np.ndarray, C: np.ndarray, d: int):
    """Raise a clamped spline (ends of multiplicity ``d + 1``) to degree ``d + 1``: new ``(U, C)``.

    An interior knot of multiplicity ``d + 1`` (where the curve may jump) splits it
    into independent pieces, each raised by :func:`_elevate_piece`.
    """
    values, first, counts = np.unique(U, return_index=True, return_counts=True)
    breaks = first[1:-1][counts[1:-1] == d + 1]
    if breaks.size == 0:
        return _elevate_piece(U, C, d)
    starts = np.concatenate([[0], breaks])
    ends = np.concatenate([breaks, [len(C)]])
    knots, coeffs = [], []
    for e, (a, b) in enumerate(zip(starts, ends)):
        Ue, Ce = _elevate_piece(U[a : b + d + 1], C[a:b], d)
        knots.append(Ue if e == 0 else Ue[d + 2 :])
        coeffs.append(Ce)
    return np.concatenate(knots), np.concatenate(coeffs)


def _elevate_any(U: np.ndarray, C: np.ndarray, d: int):
    """Elevate any open representation on its whole knot range.

    The ends are padded to multiplicity ``d + 1`` with zero coefficients (which
    leaves the function unchanged), so :func:`_elevate_clamped` applies. Returns
    ``(U2, C2, new_index)`` where ``new_index(j, side)`` maps knot index ``j``
    of ``U`` to the corresponding index of ``U2`` (``side=+1``: the new copy of
    a knot counts as before it, ``-1``: after it).
    """
    lo, hi = _cluster(U, 0)
    pad_left = d + 1 - (hi - lo)
    lo, hi = _cluster(U, len(U) - 1)
    pad_right = d + 1 - (hi - lo)
    Up = np.concatenate([np.full(pad_left, U[0]), U, np.full(pad_right, U[-1])])
    Cp = np.concatenate([np.zeros((pad_left, 2)), C, np.zeros((pad_right, 2))])
    U2, C2 = _elevate_clamped(Up, Cp, d)
    values = np.unique(Up)

    def new_index(j: int, side: int) -> int:
        jp = j + pad_left
        before = int(np.searchsorted(values, Up[jp], "left"))  # runs before this one
        return jp + before + (1 if side > 0 else 0)

    return U2, C2, new_index


# --------------------------------------------------------------------------
# closed curves: the periodic extension
# --------------------------------------------------------------------------
def _unroll(curve: Curve, periods: int | None = None):
    """The closed curve's knots and coefficients over ``2 * periods`` more periods.

    By default one period more on each side than :func:`_copies` reaches.

    Returns ``(K, C, o)`` with ``K[o + j] = t_j`` (the stored knots, exactly) and
    ``C[o + i] = p_{i mod n}``; outside, ``K[j + n] = K[j] + T``.
    """
    t, n, d, T = curve.knots, curve.n, curve.degree, curve.period
    if periods is None:
        periods = _copies(curve).start + 1
    K = t.copy()
    for _ in range(periods):
        K = np.concatenate([K[:n] - T, K, K[-n:] + T])
    o = periods * n
    # rounding in K[j] -/+ T must not make the vector decrease next to equal knots
    K[: o + 1] = np.minimum.accumulate(K[: o + 1][::-1])[::-1]
    K[o + len(t) - 1 :] = np.maximum.accumulate(K[o + len(t) - 1 :])
    C = curve.points[np.arange(-o, len(K) - d - 1 - o) % n]
    return K, C, o


def _cut_period(K: np.ndarray, C: np.ndarray, start: int, n: int, d: int) -> Curve:
    """The closed curve of ``n`` points whose knots are ``K[start : start + n + 2d + 1]``."""
    return Curve(C[start : start + n], d, K[start : start + n + 2 * d + 1], closed=True)


def _track_insert(pos: int, at: int) -> int:
    """Index ``pos`` after inserting an element at index ``at``."""
    return pos + 1 if at <= pos else pos


def _track_remove_knot(pos: int, lo: int, hi: int) -> int:
    """Index ``pos`` after removing one knot of the run ``lo <= i < hi``; stays in the run if it survives."""
    if pos < lo:
        return pos
    if pos >= hi:
        return pos - 1
    s = hi - lo
    return lo + min(pos - lo, s - 2) if s >= 2 else lo


# --------------------------------------------------------------------------
# checks
# --------------------------------------------------------------------------
def _check_curve(curve) -> Curve:
    if not isinstance(curve, Curve):
        raise ValueError(f"expected a Curve, got {type(curve).__name__}")
    return curve


def _check_index(name: str, index, size: int) -> int:
    if isinstance(index, bool) or not isinstance(index, numbers.Integral):
        raise ValueError(f"{name} index must be an integer, got {index!r}")
    index = int(index)
    if not -size <= index < size:
        raise ValueError(f"{name} index {index} is out of range for {size} {name}s")
    return index % size


def _check_parameter(curve: Curve, t) -> float:
    """``t`` as a float in the domain; a closed curve's ``t`` is first reduced modulo the period."""
    try:
        value = float(t)
    except (TypeError, ValueError):
        raise ValueError(f"knot value must be a number, got {t!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"knot value must be finite, got {value}")
    lo, hi = curve.domain
    if curve.closed:
        value = float(curve.reduce_parameters([value])[0])
    if not lo <= value <= hi:
        raise ValueError(f"cannot insert a knot at t = {value}: it is outside the domain [{lo}, {hi}]")
    return value


def _multiplicity(knots: np.ndarray, t: float) -> int:
    return int(np.searchsorted(knots, t, "right") - np.searchsorted(knots, t, "left"))


# --------------------------------------------------------------------------
# knot insertion
# --------------------------------------------------------------------------
def insert_knot(curve: Curve, t, times: int = 1) -> Curve:
    """The same curve with the knot ``t`` inserted ``times`` times (Boehm's algorithm).

    Each insertion adds one control point; the curve is unchanged to rounding
    error. ``t`` must lie in the domain and the knot's multiplicity stay at most
    the degree (a clamped end already has ``d + 1``, so nothing can be inserted
    there). On a closed curve the periodic copies ``t + kT`` are inserted too,
    any ``t`` counts as its copy in the domain (the right end as the left end).
    """
    curve = _check_curve(curve)
    if isinstance(times, bool) or not isinstance(times, numbers.Integral) or times < 1:
        raise ValueError(f"times must be an integer >= 1, got {times!r}")
    times = int(times)
    t = _check_parameter(curve, t)
    d = curve.degree
    lo, hi = curve.domain
    if curve.closed and t == hi:
        t = lo
    knots = curve.knots
    m = _multiplicity(_unroll(curve, 1)[0] if curve.closed else knots, t)
    if m + times > d:
        if not curve.closed and m == d + 1 and t in (lo, hi):
            end = "start" if t == lo else "end"
            raise ValueError(
                f"cannot insert a knot at t = {t}: it is the clamped {end} of the domain, "
                f"where the knot already has multiplicity {d + 1}"
            )
        where = "at the end of the domain" if t in (lo, hi) and not curve.closed else "inside the domain"
        raise ValueError(
            f"cannot insert knot t = {t} {times} time(s): its multiplicity {m} would become {m + times}, "
            f"above the degree {d} ({where}, a degree-{d} curve allows at most {d} equal knots there)"
        )
    result = curve
    for _ in range(times):
        result = _insert_closed(result, t) if curve.closed else _insert_open(result, t)
    return result


def _insert_open(curve: Curve, t: float) -> Curve:
    U, C, d = curve.knots, curve.points, curve.degree
    N = curve.n
    k = int(np.searchsorted(U, t, "right")) - 1
    k = min(k, int(np.searchsorted(U, U[N], "left")) - 1)  # the right end is in the last span
    U2, C2 = _boehm(U, C, d, t, k)
    return Curve(C2, d, U2)


def _insert_closed(curve: Curve, t: float) -> Curve:
    n, d = curve.n, curve.degree
    K, C, o = _unroll(curve)
    k0 = int(np.searchsorted(K, t, "right")) - 1  # span of t, o+d <= k0 < o+n+d
    offset = t - K[k0]
    pos = o + d  # the domain's first knot
    for r in _copies(curve):  # right to left: earlier indices stay valid
        k = k0 + r * n
        value = float(np.clip(K[k] + offset, K[k], K[k + 1])) if r else t
        K, C = _boehm(K, C, d, value, k)
        pos = _track_insert(pos, k + 1)
    return _cut_period(K, C, pos - d, n + 1, d)


# --------------------------------------------------------------------------
# degree elevation
# --------------------------------------------------------------------------
def can_elevate_degree(curve: Curve) -> tuple[bool, str]:
    """Whether :func:`elevate_degree` applies to ``curve``, and if not, why (for a tooltip).

    Elevation is exact for open and closed curves alike, so this is ``(True, "")``
    for every valid curve; the UI may still use it to enable the action.
    """
    if not isinstance(curve, Curve):
        return False, "no curve"
    return True, ""


def elevate_degree(curve: Curve) -> Curve:
    """The same curve with degree ``d + 1`` and every knot's multiplicity one higher.

    Exact to rounding error. An open curve of ``n`` points with ``D`` distinct
    knots in its domain gets ``n + D - 1`` points; a closed one with ``D``
    distinct knots per period gets ``n + D``.
    """
    curve = _check_curve(curve)
    ok, reason = can_elevate_degree(curve)
    if not ok:
        raise ValueError(f"cannot elevate the degree: {reason}")
    d = curve.degree
    if curve.closed:
        n = curve.n
        # margin for the cut-out period: its n' + 2d + 3 knots and the padding's reach of d + 2
        K, C, o = _unroll(curve, -(-(2 * d + 4) // n) + 1)
        K2, C2, new_index = _elevate_any(K, C, d)
        start = new_index(o + d, +1)
        t = curve.knots
        distinct = int(np.count_nonzero(t[d : n + d] != t[d - 1 : n + d - 1]))  # runs starting in a period
        return _cut_period(K2, C2, start - (d + 1), n + distinct, d + 1)
    U, C, N = curve.knots, curve.points, curve.n
    U2, C2, new_index = _elevate_any(U, C, d)
    start, end = new_index(d, +1), new_index(N, -1)
    first = start - (d + 1)
    return Curve(C2[first:end], d + 1, U2[first : end + d + 2])


# --------------------------------------------------------------------------
# knot removal
# --------------------------------------------------------------------------
def removal_error(curve: Curve, index: int, samples_per_span: int = 32) -> float:
    """How far the curve moves when :func:`remove_knot` removes knot ``index``.

    The largest distance between the curve before and after, sampled at
    ``samples_per_span`` parameters per span and at every knot; zero to rounding
    when the knot is redundant. Raises ``ValueError`` where ``remove_knot`` would.
    """
    curve = _check_curve(curve)
    new = remove_knot(curve, index)
    edges = np.unique(np.concatenate([curve.knot_values_in_domain(), new.knot_values_in_domain()]))
    if curve.closed:
        lo, hi = curve.domain
        edges = np.unique(np.concatenate([edges[(edges >= lo) & (edges <= hi)], [lo, hi]]))
    s = np.arange(samples_per_span) / samples_per_span
    t = np.concatenate([(edges[:-1, None] + s * np.diff(edges)[:, None]).reshape(-1), edges[-1:]])
    return float(np.max(np.hypot(*(curve.evaluate(t) - new.evaluate(t)).T)))


def _removal_setup(curve: Curve, index):
    """Validate a knot removal; return the representation and index to remove at."""
    d, n = curve.degree, curve.n
    knots = curve.knots
    index = _check_index("knot", index, len(knots))
    if n - 1 < d + 1:
        raise ValueError(
            f"cannot remove a knot: the curve would have {n - 1} control points, "
            f"but degree {d} needs at least {d + 1}" + (" on a closed curve" if curve.closed else "")
        )
    if curve.closed:
        j = d + (index - d) % n  # the copy in the first period
        K, C, o = _unroll(curve)
        return K, C, o + j, o
    N = n
    if not d < index < N:
        raise ValueError(
            f"cannot remove knot {index} (t = {knots[index]}): the end knots t_0..t_{d} and "
            f"t_{N}..t_{N + d} of an open curve bound its domain; only t_{d + 1}..t_{N - 1} can be removed"
        )
    return knots, curve.points, index, 0


def remove_knot(curve: Curve, index: int) -> Curve:
    """The curve with knot ``index`` removed and one control point fewer.

    Tiller's knot removal: the points that inserting the knot back would have
    produced are found by least squares, ``d - s`` of them for a knot of
    multiplicity ``s``; the other points stay. Where the curve allows it (the
    knot is redundant) the shape is unchanged to rounding error, otherwise the
    change is local to the supports of the changed points. A knot of
    multiplicity ``d + 1`` (where the curve may jump) loses one copy by merging
    the two points on either side of the jump into their midpoint.
    On a closed curve, removing the knot that starts the domain moves the domain
    to start at the next knot (the period stays). Open curves: only interior
    knots ``t_{d+1} .. t_{n-1}``. Closed curves: any index, all its periodic
    copies go. Refused when fewer than ``d + 1`` points would remain.
    """
    curve = _check_curve(curve)
    U, C, j, o = _removal_setup(curve, index)
    d = curve.degree
    if not curve.closed:
        V, P, _ = _remove_once(U, C, d, j)
        return Curve(P, d, V)
    n = curve.n
    pos = o + d
    for r in _copies(curve):
        lo, hi = _cluster(U, j + r * n)
        U, C, _ = _remove_once(U, C, d, j + r * n)
        pos = _track_remove_knot(pos, lo, hi)
    return _cut_period(U, C, pos - d, n - 1, d)


# --------------------------------------------------------------------------
# points
# --------------------------------------------------------------------------
def _greville(knots: np.ndarray, i: int, d: int) -> float:
    """``(t_{i+1} + ... + t_{i+d}) / d``: where point ``i`` pulls the curve most."""
    return float(np.mean(knots[i + 1 : i + d + 1]))


def _nearest_knot(knots: np.ndarray, candidates: np.ndarray, target: float, centre: float) -> int:
    """Of ``candidates`` (knot indices), the one nearest ``target`` in value, then ``centre`` in index."""
    order = np.lexsort((np.abs(candidates - centre), np.abs(knots[candidates] - target)))
    return int(candidates[order[0]])


def delete_point(curve: Curve, index: int) -> Curve:
    """The curve without control point ``index``, and one knot fewer to match.

    The other points stay as they are. The knot removed is the interior knot
    nearest the middle of the point's support (its Greville abscissa
    ``(t_{i+1} + ... + t_{i+d}) / d``), so the change stays local. A closed curve
    loses the knot's periodic copies too. Refused when fewer than ``d + 1``
    points would remain.
    """
    curve = _check_curve(curve)
    n, d = curve.n, curve.degree
    i = _check_index("point", index, n)
    if n - 1 < d + 1:
        raise ValueError(
            f"cannot delete point {i}: a degree-{d} curve needs at least {d + 1} control points, it has {n}"
        )
    g = _greville(curve.knots, i, d)
    centre = i + (d + 1) / 2
    if not curve.closed:
        U = curve.knots
        interior = np.arange(d + 1, n)
        inside = interior[(interior >= i + 1) & (interior <= i + d)]
        j = _nearest_knot(U, inside if inside.size else interior, g, centre)
        return Curve(np.delete(curve.points, i, axis=0), d, np.delete(U, j))
    K, C, o = _unroll(curve)
    j = _nearest_knot(K, o + np.arange(i + 1, i + d + 1), g, o + centre)
    start = o
    for r in _copies(curve):
        K = np.delete(K, j + r * n)
        q = o + i + r * n
        C = np.delete(C, q, axis=0)
        start = start - 1 if q < start else start
    return _cut_period(K, C, start, n - 1, d)


def _check_xy(xy) -> np.ndarray:
    try:
        p = np.array(xy, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"a point must be two numbers (x, y), got {xy!r}") from None
    if p.shape != (2,) or not np.all(np.isfinite(p)):
        raise ValueError(f"a point must be two finite numbers (x, y), got {xy!r}")
    return p


def _segment_distances(xy: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from ``xy`` to each segment ``a[i] b[i]``."""
    ab = b - a
    length2 = np.einsum("ij,ij->i", ab, ab)
    s = np.where(length2 > 0, np.einsum("ij,ij->i", xy - a, ab) / np.where(length2 > 0, length2, 1.0), 0.0)
    foot = a + np.clip(s, 0.0, 1.0)[:, None] * ab
    return np.hypot(*(xy - foot).T)


def added_point_index(curve: Curve, xy) -> int:
    """The index the point ``xy`` gets in :func:`add_point`'s result (to select it afterwards)."""
    curve = _check_curve(curve)
    p = _check_xy(xy)
    P = curve.points
    if not curve.closed:
        return 0 if np.hypot(*(p - P[0])) < np.hypot(*(p - P[-1])) else curve.n
    return int(np.argmin(_segment_distances(p, P, np.roll(P, -1, axis=0)))) + 1


def add_point(curve: Curve, xy) -> Curve:
    """The curve with a new control point at ``xy`` and one knot more.

    Open curve: the point goes after the nearer end of the control polygon
    (before ``p_0`` or after ``p_{n-1}``) and the domain grows by one span of
    the mean span length at that end; a clamped end stays clamped, the other
    knots stay where they are. Closed curve: the point goes into the nearest leg
    ``p_i p_{i+1}`` of the polygon and a knot splits the span in the middle of
    its support (with its periodic copies), so the period is unchanged; the
    other points keep their order (if the new knot falls before the domain's
    start, the domain starts there). :func:`added_point_index` says where the
    new point is.
    """
    curve = _check_curve(curve)
    p = _check_xy(xy)
    n, d, P = curve.n, curve.degree, curve.points
    if not curve.closed:
        U = curve.knots
        lo, hi = curve.domain
        spans = int(np.count_nonzero(np.diff(U[d : n + 1]) > 0))
        h = (hi - lo) / spans
        at_start = added_point_index(curve, p) == 0
        if at_start:
            clamped = _multiplicity(U, U[0]) == d + 1
            knots = (
                np.concatenate([np.full(d + 1, lo - h), U[d:]]) if clamped else np.concatenate([[U[0] - h], U])
            )
            return Curve(np.vstack([p, P]), d, knots)
        clamped = _multiplicity(U, U[-1]) == d + 1
        knots = np.concatenate([U[: n + 1], np.full(d + 1, hi + h)]) if clamped else np.concatenate([U, [U[-1] + h]])
        return Curve(np.vstack([P, p]), d, knots)
    q = added_point_index(curve, p)  # after p_{q-1}, on the nearest leg
    K, C, o = _unroll(curve)
    # knot interval (K[a], K[a+1]) to split: the middle of the new point's support, non-empty
    a0 = o + q + (d + 2) // 2 - 1
    widths = np.diff(K)
    for delta in sorted(range(-n, n + 1), key=lambda x: (abs(x), x)):
        if widths[a0 + delta] > 0:
            a = a0 + delta
            break
    start = o
    for r in _copies(curve):
        ar = a + r * n
        value = 0.5 * (K[ar] + K[ar + 1])
        K = np.insert(K, ar + 1, value)
        qr = o + q + r * n
        C = np.insert(C, qr, p, axis=0)
        start = start + 1 if qr <= start else start  # the new point after p_{n-1}, not before p_0
    return _cut_period(K, C, start, n + 1, d)
