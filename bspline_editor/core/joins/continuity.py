"""The geometric continuity at the join of two curves' ends (Rhino's GCon), and the signed curvature.

Two curves ``a`` and ``b`` meet where an end of ``a`` (``"start"`` or ``"end"``) lies on an
end of ``b``. They are run through the join in one direction, as the path ``a → b``: ``a``
toward its named end, ``b`` away from its named end (a curve run backwards has the opposite
tangent and the opposite signed curvature; the rate of curvature by arc length is the same).
Then, with ``T`` the unit tangents, ``κ`` the signed curvatures and ``κ_s = dκ/ds`` their
rates at the join (Farin, *Curves and Surfaces for CAGD*, §11.2 on geometric continuity;
the curvature of a planar parametric curve ``κ = (x' y'' − y' x'') / |C'|³`` and
``dκ/dt = (x' y''' − y' x''') / |C'|³ − 3 (x' y'' − y' x'') (x' x'' + y' y'') / |C'|⁵``):

- **G0** holds where the gap ``|a(end) − b(end)|`` is within ``gap_tolerance``;
- **G1** where also the angle between ``T_a`` and ``T_b`` is within ``angle_tolerance``;
- **G2** where also ``|κ_a − κ_b| / max(|κ_a|, |κ_b|)`` is within ``curvature_tolerance``
  (0 for two straight ends);
- **G3** where also the same relative difference of ``κ_s`` is.

At an end where the speed ``|C'|`` vanishes (coinciding control points) the tangent is the
direction of the first derivative that does not, and the curvature is not defined there:
the curvature differences are reported as 1 (100 %), so such a join is at most G1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..curve.curve import Curve, check_curve
from ..basis_functions.rational import project_derivatives
from ..sampling.differential import singular_speed

__all__ = ["Continuity", "continuity", "curvature"]

ENDS = ("start", "end")


@dataclass(frozen=True)
class Continuity:
    """The continuity at a join (see the module's docstring): ``gap`` (a distance), ``angle`` (radians),
    ``curvature`` and ``curvature_rate`` (relative differences), ``level`` (the highest G level that
    holds, −1 where even G0 fails) and the tolerances it was judged by."""

    gap: float
    angle: float
    curvature: float
    curvature_rate: float
    level: int
    gap_tolerance: float
    angle_tolerance: float
    curvature_tolerance: float

    def __str__(self) -> str:
        return f"G{self.level}" if self.level >= 0 else "apart"


def curvature(curve: Curve, t) -> np.ndarray:
    """The signed curvature ``κ(t)`` at each parameter (positive where the curve turns left), vectorised;
    0 where the speed vanishes."""
    curve = check_curve(curve)
    t = np.asarray(t, dtype=float)
    first, second = curve.evaluate(t.ravel(), 1), curve.evaluate(t.ravel(), 2)
    speed = np.hypot(first[:, 0], first[:, 1])
    cross = first[:, 0] * second[:, 1] - first[:, 1] * second[:, 0]
    ok = speed > singular_speed(curve)
    kappa = np.zeros_like(speed)
    kappa[ok] = cross[ok] / speed[ok] ** 3
    return kappa.reshape(t.shape)


def _clamped_end_derivatives(curve: Curve, end: str, up_to: int) -> list[np.ndarray] | None:
    """``[C, C', .., C^(up_to)]`` at a clamped end from the last (or first) ``up_to + 1`` control points: the
    derivative control points ``P^(r)_i = (d − r + 1) (P^(r−1)_{i+1} − P^(r−1)_i) / (u_{i+d+1} − u_{i+r})``
    (Piegl & Tiller eq. 3.8, Algorithm A3.3), whose last (first) one is ``C^(r)`` at the clamped end; for a
    rational curve those of its homogeneous points, then the quotient rule (eq. 4.8). ``None`` where the end
    is not clamped or a knot difference vanishes (the general evaluation then)."""
    k, d = curve.knots, curve.degree
    at_end = end == "end"
    if not (k[-1] == k[-d - 1] if at_end else k[0] == k[d]):
        return None
    rows = curve.homogeneous if curve.rational else curve.points
    first = len(rows) - 1 - up_to if at_end else 0
    if first < 0:
        return None
    # a handful of numbers: plain floats (numpy's cost is in the calls here, not in the arithmetic)
    q = rows[first : first + up_to + 1].tolist()
    u = k[first : first + up_to + d + 2].tolist()  # u[j] is the knot u_{first + j}
    out = [q[-1] if at_end else q[0]]
    for r in range(1, up_to + 1):
        steps = [u[j + d + 1] - u[j + r] for j in range(len(q) - 1)]
        if not all(step > 0 for step in steps):
            return None
        q = [[(d - r + 1) * (b - a) / step for a, b in zip(q[j], q[j + 1])] for j, step in enumerate(steps)]
        out.append(q[-1] if at_end else q[0])
    out = [np.array(v) for v in out]
    if curve.rational:
        return [v[0] for v in project_derivatives([v[None, :] for v in out])]
    return out


def _end_values(curve: Curve, end: str, outward: bool):
    """At ``curve``'s ``end``: the point, the unit tangent of the path, κ and κ_s along it, and whether
    the curvature is defined. ``outward``: the path leaves the curve at this end (``a``'s end);
    otherwise it enters the curve there (``b``'s end)."""
    lo, hi = curve.domain
    t = hi if end == "end" else lo
    d = curve.degree
    # a drag's join labels call this at every move: at a clamped end from the control points next to it,
    # else one evaluation for all the orders
    D = _clamped_end_derivatives(curve, end, min(d, 3))
    if D is None:
        D = [v[0] for v in curve.derivatives(np.array([t]), min(d, 3))]
    D = D + [np.zeros(2)] * max(0, 3 - d)
    # the path runs with the curve's parameter at a's end and at b's start, against it otherwise
    sign = 1.0 if (end == "end") == outward else -1.0
    speed = float(np.hypot(*D[1]))
    defined = speed > singular_speed(curve)
    if defined:
        tangent = D[1] / speed
    else:
        # C'(t) ~ C^(r)(t_end) (t - t_end)^(r-1) / (r-1)! near the end, for the first r with C^(r) != 0:
        # the direction of travel is C^(r), turned round at the end for an even r - 1
        tangent = np.zeros(2)
        for r in (2, 3):
            length = float(np.hypot(*D[r]))
            if length > 0:
                tangent = D[r] / length * (-1.0 if end == "end" and r == 2 else 1.0)
                break
    (x1, y1), (x2, y2), (x3, y3) = D[1], D[2], D[3]
    if defined:
        cross = x1 * y2 - y1 * x2
        kappa = cross / speed**3
        rate = ((x1 * y3 - y1 * x3) / speed**3 - 3 * cross * (x1 * x2 + y1 * y2) / speed**5) / speed
    else:
        kappa = rate = 0.0
    return D[0], sign * tangent, sign * kappa, rate, defined


def _relative(u: float, v: float, scale: float) -> float:
    largest = max(abs(u), abs(v))
    if largest <= scale:  # both straight (or both constant), to rounding
        return 0.0
    return abs(u - v) / largest


def continuity(
    a: Curve,
    a_end: str,
    b: Curve,
    b_end: str,
    *,
    gap_tolerance: float | None = None,
    angle_tolerance: float = 1e-9,
    curvature_tolerance: float = 1e-7,
) -> Continuity:
    """The continuity at the join of ``a``'s ``a_end`` and ``b``'s ``b_end`` (each ``"start"`` or ``"end"``).

    ``gap_tolerance`` defaults to ``1e-9`` of the curves' size (the diagonal of the bounding box
    of both control polygons). ``ValueError`` for an unknown end, a closed curve (it has no ends)
    or a negative tolerance.
    """
    a, b = check_curve(a), check_curve(b)
    for name, curve, end in (("a", a, a_end), ("b", b, b_end)):
        if end not in ENDS:
            raise ValueError(f"{name}_end must be 'start' or 'end', got {end!r}")
        if curve.closed:
            raise ValueError(f"curve {name} is closed: it has no ends to join")
    ca, cb = a.points, b.points  # the box of both control polygons, a column at a time
    width = max(ca[:, 0].max(), cb[:, 0].max()) - min(ca[:, 0].min(), cb[:, 0].min())
    height = max(ca[:, 1].max(), cb[:, 1].max()) - min(ca[:, 1].min(), cb[:, 1].min())
    size = float(np.hypot(width, height)) or 1.0
    if gap_tolerance is None:
        gap_tolerance = 1e-9 * size
    for label, value in (("gap", gap_tolerance), ("angle", angle_tolerance), ("curvature", curvature_tolerance)):
        if not (np.isfinite(value) and value >= 0):
            raise ValueError(f"the {label} tolerance must be a number >= 0, got {value!r}")
    pa, ta, ka, ra, da = _end_values(a, a_end, outward=True)
    pb, tb, kb, rb, db = _end_values(b, b_end, outward=False)
    gap = float(np.hypot(*(pa - pb)))
    angle = float(abs(np.arctan2(ta[0] * tb[1] - ta[1] * tb[0], ta @ tb)))
    if da and db:
        dk = _relative(ka, kb, 1e-12 / size)
        dr = _relative(ra, rb, 1e-12 / size**2)
    else:
        dk = dr = 1.0
    level = -1
    for holds in (gap <= gap_tolerance, angle <= angle_tolerance, dk <= curvature_tolerance, dr <= curvature_tolerance):
        if not holds:
            break
        level += 1
    return Continuity(gap, angle, dk, dr, level, float(gap_tolerance), float(angle_tolerance), float(curvature_tolerance))
