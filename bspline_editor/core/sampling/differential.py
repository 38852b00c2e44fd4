"""Differential geometry of a planar B-spline curve: derivatives at t, curvature, a curvature comb.

The signed curvature of ``C(t) = (x(t), y(t))`` is

    kappa(t) = (x' y'' - y' x'') / |C'|^3,

positive where the curve turns left (counter-clockwise). ``N = (-y', x') / |C'|``
is the left unit normal, so the centre of curvature is ``C + N / kappa``.

The *curvature comb* draws at each sample a tooth from ``C(t)`` to

    tip(t) = C(t) - scale * kappa(t) * N(t),

i.e. away from the centre of curvature, on the convex side of the curve (the
usual convention of CAD systems): tooth length ``scale * |kappa|``. It is built
span by span from the one sampler (one block of samples per knot span: a
:class:`SpanSampler`'s ``(spans, P)`` blocks, or a :class:`LodSampler`'s blocks of
any count), so a curvature jump at a multiple knot shows as a break between the
last tooth of one span and the first tooth of the next.

Where ``|C'| = 0`` (a zero-length tangent, e.g. coinciding control points at a
clamped end) the curvature is undefined: it is reported as ``0`` with the
sample flagged in ``singular``, and no NaN or infinity leaves this module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..checks import check_number, one_parameter
from ..curve.curve import Curve
from .sampling import LodSampler
from .span_sampler import SpanSampler

__all__ = [
    "CurvatureComb",
    "comb_from_samples",
    "comb_line_data",
    "curvature",
    "curvature_at",
    "curvature_comb",
    "left_normals",
    "second_derivative_at",
    "singular_speed",
    "suggested_comb_scale",
    "tangent_at",
]

#: ``|C'|`` below this fraction of the curve's typical speed counts as zero.
SINGULAR_RELATIVE_SPEED = 1e-9


def singular_speed(curve: Curve) -> float:
    """The speed ``|C'|`` under which a tangent counts as zero: a tiny fraction of ``size / parameter length``.

    The typical speed is the control polygon's bounding-box diagonal over the
    domain length, so the threshold scales with the curve and its parameter.
    """
    p = curve.points
    x, y = p[:, 0], p[:, 1]  # (a column at a time: a reduction along the short axis is several times slower)
    size = float(np.hypot(x.max() - x.min(), y.max() - y.min()))
    lo, hi = curve.domain
    typical = size / (hi - lo) if size > 0 else 1.0
    return SINGULAR_RELATIVE_SPEED * typical


def curvature(first: np.ndarray, second: np.ndarray, zero_speed: float = 0.0):
    """Signed curvature ``(x'y'' - y'x'') / |C'|^3`` of derivative samples ``(..., 2)``.

    Returns ``(kappa, singular)``: ``singular`` marks samples with
    ``|C'| <= zero_speed`` (or not finite), where ``kappa`` is set to ``0``.
    """
    first = np.asarray(first, dtype=float)
    second = np.asarray(second, dtype=float)
    cross = first[..., 0] * second[..., 1] - first[..., 1] * second[..., 0]
    speed = np.hypot(first[..., 0], first[..., 1])
    singular = ~(speed > zero_speed) | ~np.isfinite(cross)
    safe = np.where(singular, 1.0, speed)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        kappa = np.where(singular, 0.0, cross / safe**3)
    # an almost-zero speed just above the threshold can still overflow
    overflow = ~np.isfinite(kappa)
    if overflow.any():
        singular = singular | overflow
        kappa = np.where(overflow, 0.0, kappa)
    return kappa, singular


def left_normals(first: np.ndarray, zero_speed: float = 0.0) -> np.ndarray:
    """Left unit normals ``(-y', x') / |C'|`` of derivative samples ``(..., 2)``; ``(0, 0)`` where ``|C'| <= zero_speed``."""
    first = np.asarray(first, dtype=float)
    speed = np.hypot(first[..., 0], first[..., 1])
    ok = speed > zero_speed
    inv = np.where(ok, 1.0 / np.where(ok, speed, 1.0), 0.0)
    return np.stack([-first[..., 1] * inv, first[..., 0] * inv], axis=-1)


def _at(curve: Curve, t: float, derivative: int) -> np.ndarray:
    one_parameter(t)
    return curve.evaluate([t], derivative)[0]


def tangent_at(curve: Curve, t: float) -> np.ndarray:
    """The first derivative ``C'(t)`` (a ``(2,)`` vector, not normalised)."""
    return _at(curve, t, 1)


def second_derivative_at(curve: Curve, t: float) -> np.ndarray:
    """The second derivative ``C''(t)`` (a ``(2,)`` vector; zero for degree 1)."""
    return _at(curve, t, 2)


def curvature_at(curve: Curve, t) -> tuple[np.ndarray, np.ndarray]:
    """Signed curvature at each parameter: ``(kappa, singular)``, shapes ``(len(t),)``."""
    first = curve.evaluate(t, 1)
    second = curve.evaluate(t, 2)
    return curvature(first, second, singular_speed(curve))


@dataclass(frozen=True)
class CurvatureComb:
    """A curvature comb in blocks, one per non-empty knot span.

    ``t`` parameters, ``base`` the points ``C(t)``, ``tips`` the tooth ends
    ``C - scale * kappa * N``, ``kappa`` signed curvature, ``singular`` where
    ``|C'| = 0`` (there ``kappa = 0`` and the tooth has length 0), ``spans`` the
    knot span ``i`` of each block, ``scale`` the factor used. Arrays are shaped
    ``(B, P, ...)``, or, from a :class:`LodSampler`, flat ``(M, ...)`` with
    ``block`` the index (into ``spans``) of each sample's block.
    """

    t: np.ndarray
    base: np.ndarray
    tips: np.ndarray
    kappa: np.ndarray
    singular: np.ndarray
    spans: np.ndarray
    scale: float
    block: np.ndarray | None = None

    @property
    def lengths(self) -> np.ndarray:
        """Tooth lengths ``|tip - base|`` = ``scale * |kappa|`` (unless clipped), shape ``(B, P)``."""
        return np.hypot(*np.moveaxis(self.tips - self.base, -1, 0))


def _check_scale(scale) -> float:
    return check_number("comb scale", scale)


def comb_from_samples(
    t: np.ndarray,
    xy: np.ndarray,
    spans: np.ndarray,
    scale: float,
    zero_speed: float = 0.0,
    max_length: float | None = None,
    block: np.ndarray | None = None,
) -> CurvatureComb:
    """The comb from sampled ``xy[r, b, p]`` = ``C^(r)(t[b, p])``, ``r = 0, 1, 2`` (a :class:`SpanSampler`'s ``xy``).

    Flat samples ``t`` ``(M,)``, ``xy`` ``(3, M, 2)`` take ``block`` ``(M,)``, the
    index into ``spans`` of each sample's block (a :class:`LodSampler`'s). Blocks
    whose parameters are all equal (empty spans) are dropped. With
    ``max_length`` teeth are shortened to at most that length (their direction
    kept) so that a near-cusp does not throw the drawing to infinity.
    """
    scale = _check_scale(scale)
    if xy.shape[0] < 3:
        raise ValueError(f"the comb needs C, C' and C'' samples, got {xy.shape[0]} derivative levels")
    if block is None:
        keep = t[:, -1] > t[:, 0]
        t, xy, spans = t[keep], xy[:, keep], spans[keep]
    else:
        first = np.searchsorted(block, np.arange(len(spans)))
        last = np.searchsorted(block, np.arange(len(spans)), side="right") - 1
        empty = t[last] <= t[first]
        keep = ~empty[block]
        renumber = np.cumsum(~empty) - 1
        t, xy, block, spans = t[keep], xy[:, keep], renumber[block[keep]], spans[~empty]
    base = xy[0]
    kappa, singular = curvature(xy[1], xy[2], zero_speed)
    normals = left_normals(xy[1], zero_speed)
    offset = (-scale * kappa)[..., None] * normals
    if max_length is not None:
        length = np.hypot(offset[..., 0], offset[..., 1])
        factor = np.where(length > max_length, max_length / np.where(length > 0, length, 1.0), 1.0)
        offset = offset * factor[..., None]
    return CurvatureComb(t, base.copy(), base + offset, kappa, singular, spans.copy(), scale, block)


def curvature_comb(
    curve: Curve,
    samples_per_span: int = 16,
    scale: float = 1.0,
    max_length: float | None = None,
    sampler: SpanSampler | LodSampler | None = None,
) -> CurvatureComb:
    """The curvature comb of ``curve``, ``samples_per_span`` teeth per knot span, tooth = ``scale * kappa``.

    Pass a ``sampler`` (``derivatives >= 2``, already following ``curve``) to
    reuse its samples (it is updated to ``curve`` if it follows another one): a
    :class:`SpanSampler` gives a comb in ``(spans, P)`` blocks, a
    :class:`LodSampler` (a view's, at its level of detail) a flat one. Otherwise
    a :class:`SpanSampler` is made.
    """
    scale = _check_scale(scale)
    if sampler is None:
        sampler = SpanSampler(curve, samples_per_span, derivatives=2)
    elif sampler.derivatives < 2:
        raise ValueError(f"the comb needs a sampler with derivatives >= 2, got {sampler.derivatives}")
    elif sampler.curve is not curve:
        sampler.update(curve)
    zero = singular_speed(sampler.curve)
    if isinstance(sampler, LodSampler):
        xy = sampler.planes[:3].transpose(0, 2, 1)
        return comb_from_samples(sampler.t, xy, sampler.spans, scale, zero, max_length, sampler.block)
    return comb_from_samples(sampler.t, sampler.xy, sampler.spans, scale, zero, max_length)


def suggested_comb_scale(comb: CurvatureComb, size: float, fraction: float = 0.08) -> float:
    """A comb scale that makes most teeth at most ``fraction * size`` long.

    Uses the 95th percentile of ``|kappa|`` (one sharp bend does not shrink the
    whole comb); a straight curve gets the scale ``size``.
    """
    k = np.abs(comb.kappa[~comb.singular])
    big = float(np.percentile(k, 95)) if k.size else 0.0
    if not np.isfinite(big) or big <= 0.0 or not size > 0.0:
        return float(size) if size > 0 else 1.0
    return fraction * float(size) / big


def comb_line_data(base: np.ndarray, tips: np.ndarray, block: np.ndarray | None = None):
    """``(x, y, connect)`` for one ``PlotCurveItem``: per block the teeth then the tips' envelope.

    Block ``b`` contributes ``2P`` points ``base_0, tip_0, base_1, tip_1, ..`` (each
    pair a tooth) and the ``P`` tips joined as a polyline; nothing joins one
    block to the next, so a curvature jump at a knot shows as a break. Flat
    ``(M, 2)`` arrays take the ``block`` of each sample (a flat comb's).
    """
    if block is not None:
        teeth = np.stack([base, tips], axis=1).reshape(-1, 2)
        points = np.concatenate([teeth, tips])
        M = len(base)
        connect = np.zeros(3 * M, dtype=bool)
        connect[0 : 2 * M : 2] = True
        connect[2 * M : 3 * M - 1] = block[1:] == block[:-1]  # the envelope within a block
        return points[:, 0].copy(), points[:, 1].copy(), connect
    B, P = base.shape[:2]
    teeth = np.stack([base, tips], axis=2).reshape(B, 2 * P, 2)
    points = np.concatenate([teeth, tips], axis=1)  # (B, 3P, 2)
    connect = np.zeros((B, 3 * P), dtype=bool)
    connect[:, 0 : 2 * P : 2] = True  # base_p -> tip_p
    connect[:, 2 * P : 3 * P - 1] = True  # tip_p -> tip_{p+1} along the envelope
    flat = points.reshape(-1, 2)
    return flat[:, 0].copy(), flat[:, 1].copy(), connect.reshape(-1)
