"""Every number of an ERBS curve's blend at one parameter, for the matrix panel (no Qt).

On the span ``[t_k, t_{k+1})`` the curve is the page's degree-1 factor
``T_1 = [1 - w, w]`` with ``w`` replaced by ``B(w)`` and its two points by two local curves
(Dechevsky, Lakså & Bang, "Expo-rational B-splines", 2006; Lakså, *Blending techniques in
Curve and Surface constructions*):

``w = (t - t_k) / (t_{k+1} - t_k)``, ``B(w) = int_0^w phi / int_0^1 phi``,
``c(t) = (1 - B(w)) c_{k-1}(t) + B(w) c_k(t)``.

:func:`erbs_blend_at` returns them as an :class:`ErbsBlendAt`: the span, ``w``, both
integrals and ``B``, the two local curves' points, the blend, and for comparison the
straight ``T_1`` blend ``(1 - w) c_{k-1}(t) + w c_k(t)``. Local curve ``j`` belongs to knot
``t_{j+1}``, so on span ``[t_k, t_{k+1}]`` the local curves are ``k - 1`` and ``k``
(a closed curve's last span takes local curve 0 again).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .basis import erbs_basis, erbs_integral
from .curve import ErbsCurve

__all__ = ["ErbsBlendAt", "erbs_blend_at"]


@dataclass(frozen=True)
class ErbsBlendAt:
    """The blend at ``t``: ``knot_index`` ``k`` with ``span = (t_k, t_{k+1})``; ``omega`` = ``w``;
    ``integral`` ``int_0^w phi`` and ``total`` ``int_0^1 phi`` (so ``basis = integral / total`` = ``B(w)``);
    ``local_indices`` ``(k - 1, k)`` (mod the local curves' count when closed) with their points
    ``left_point`` ``c_{k-1}(t)`` and ``right_point`` ``c_k(t)``; ``point`` = ``c(t)`` as
    :meth:`ErbsCurve.evaluate` gives it; ``linear_point`` = ``(1 - w) c_{k-1}(t) + w c_k(t)``, the page's
    ``T_1`` applied to the same two points."""

    t: float
    knot_index: int
    span: tuple[float, float]
    omega: float
    integral: float
    total: float
    basis: float
    local_indices: tuple[int, int]
    left_point: np.ndarray
    right_point: np.ndarray
    point: np.ndarray
    linear_point: np.ndarray
    parameters: dict
    closed: bool

    @property
    def blend_weights(self) -> tuple[float, float]:
        """``(1 - B(w), B(w))``: the row that multiplies ``[c_{k-1}(t), c_k(t)]``."""
        return 1.0 - self.basis, self.basis

    @property
    def linear_weights(self) -> tuple[float, float]:
        """``(1 - w, w)``: the page's ``T_1`` at ``w``."""
        return 1.0 - self.omega, self.omega

    @property
    def blend(self) -> np.ndarray:
        """``(1 - B) c_{k-1}(t) + B c_k(t)``, written out (equal to :attr:`point` up to rounding)."""
        return (1.0 - self.basis) * self.left_point + self.basis * self.right_point


def erbs_blend_at(erbs: ErbsCurve, t: float) -> ErbsBlendAt:
    """The numbers of ``erbs``'s blend at the parameter ``t`` (an open curve refuses ``t`` outside its domain,
    a closed one reduces it modulo the period): see :class:`ErbsBlendAt`.

    >>> from bspline_editor.core import Curve, ErbsCurve
    >>> erbs = ErbsCurve.from_curve(Curve([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3), 3)
    >>> at = erbs_blend_at(erbs, 0.5)
    >>> at.knot_index, at.local_indices, round(at.omega, 3), round(at.basis, 3)
    (1, (0, 1), 0.5, 0.5)
    """
    if not isinstance(erbs, ErbsCurve):
        raise ValueError(f"expected an ErbsCurve, got {type(erbs).__name__}")
    tt = erbs._parameters(np.atleast_1d(np.asarray(t, dtype=float)))
    if tt.size != 1:
        raise ValueError(f"t must be one number, got {tt.size}")
    s = erbs.spans(tt)
    k = erbs.knots
    j = int(s[0])
    left, right = float(k[j + 1]), float(k[j + 2])
    omega = float(np.clip((tt[0] - left) / (right - left), 0.0, 1.0))
    params = erbs.parameters
    basis = float(erbs_basis([omega], 0, *params.values())[0, 0])
    total = erbs_integral(*params.values())
    right_index = (j + 1) % len(erbs.local_curves) if erbs.closed else j + 1
    L = erbs._local.derivatives(s, tt, k[s], k[s + 2], 0)[0][:, 0]
    R = erbs._local.derivatives(np.array([right_index]), tt, k[s + 1], k[s + 3], 0)[0][:, 0]
    point = erbs.evaluate(tt)[0]
    for array in (L, R, point):
        array.setflags(write=False)
    linear = (1.0 - omega) * L + omega * R
    linear.setflags(write=False)
    return ErbsBlendAt(
        t=float(tt[0]), knot_index=j + 1, span=(left, right), omega=omega, integral=basis * total, total=total,
        basis=basis, local_indices=(j, right_index), left_point=L, right_point=R, point=point,
        linear_point=linear, parameters=params, closed=erbs.closed,
    )  # fmt: skip
