"""The one span-by-span sampler the editor draws from: a count (and a window) per span, derivatives, local updates.

Block ``b`` is span ``s = b + d`` of the domain. It gets ``counts[b] >= 2``
samples at ``u = u0 + (u1 - u0) v``, ``v = 0, 1/(P-1), .., 1``, of the span's own
polynomial piece, where ``[u0, u1] = windows[b]`` is the part of the span to draw
(the whole span by default; a view zoomed far into a span draws only the part on
screen, see :mod:`.level_of_detail`). The blocks lie one after another in flat
arrays (``offsets[b] .. offsets[b+1]``).

Every piece comes from the curve's cached Bezier form (:mod:`.pieces`): the
curve's control points ``Q_r[b]`` of ``C^(r)`` on the span, restricted to the
window by a blossom matrix (:func:`.bezier.window_matrices`), then evaluated for
all blocks with the same count by one matrix product with the fixed Bernstein
matrix ``E_P[p, j] = B_{m,j}(v_p)``. A sample therefore stands for the exact local
parameter, not for ``t`` rounded to a double (``t`` holds that rounded value, which
on a tiny window would repeat). Moved control points redo only those products
for the blocks they reach (``d + 1`` per point); a moved knot redoes ``2d`` blocks
(more next to empty spans), and the curve's pieces themselves were updated just
as locally when the new curve was made. :meth:`LodSampler.update` takes the
:class:`~bspline_editor.core.changes.CurveChange` the document computed (or
computes it once).

:class:`~bspline_editor.core.span_sampler.SpanSampler` is the fixed-count
front of the same sampler, with ``(spans, P, ...)``-shaped views.
"""

from __future__ import annotations

import numpy as np

from .bezier import bernstein_matrix, window_matrices
from .changes import CurveChange
from .checks import check_integer, check_sample_counts
from .curve import Curve, check_curve
from .knots import merged_ranges, parameter_grid
from .pieces import LOCAL_LIMIT, knot_blocks, own_columns, point_blocks

__all__ = ["LodSampler", "sample_parameters"]


def sample_parameters(curve: Curve, samples_per_span: int) -> np.ndarray:
    """``samples_per_span`` even parameters in each non-empty span of the domain, plus its right end."""
    return parameter_grid(np.unique(check_curve(curve).knot_values_in_domain()), samples_per_span)


def _check_windows(windows, size: int) -> np.ndarray:
    w = np.array(windows, dtype=float)
    if w.shape != (size, 2):
        raise ValueError(f"expected {size} sample windows (u0, u1), got shape {w.shape}")
    good = np.isfinite(w).all(axis=1) & (w[:, 0] >= 0.0) & (w[:, 0] < w[:, 1]) & (w[:, 1] <= 1.0)
    if not good.all():
        b = int(np.argmin(good))
        raise ValueError(f"sample windows need 0 <= u0 < u1 <= 1, window {b} is {tuple(w[b])}")
    return w


class LodSampler:
    """Samples of a :class:`Curve` with a chosen count (and window) per span.

    Arrays, ``M`` samples in all: ``t`` ``(M,)`` the parameters, ``block`` ``(M,)``
    the block of each sample, ``xy`` ``(M, 2)`` the curve (``None`` when
    ``with_points`` is False), :meth:`derivative_xy` its derivatives up to
    ``derivatives``, ``values`` ``(M, d+1)`` the basis values with column ``k`` of
    block ``b`` the function ``b_{d,b+k}`` (also in an empty span, where the
    functions that are zero get 0), so that a view can draw function ``i`` from
    column ``i - b`` of blocks ``i-d .. i``. ``spans[b] = b + d``. ``connect``
    ``(M,)`` says which sample joins the next one in a drawn polyline (not across
    a window's cut nor within blocks laid out as not drawn).
    """

    def __init__(self, curve: Curve, counts=None, with_points: bool = True, default_count: int = 16,
                 derivatives: int = 0, windows=None, drawn=None):
        self.with_points = bool(with_points)
        self.default_count = check_integer("default_count", default_count, 2)
        self.derivatives = check_integer("derivatives", derivatives, 0)
        self._curve = check_curve(curve)
        self.set_counts(counts, windows, drawn)

    # -- public -------------------------------------------------------------
    @property
    def curve(self) -> Curve:
        return self._curve

    @property
    def span_count(self) -> int:
        """Number of blocks ``S``: spans ``t_d .. t_N`` of the domain."""
        return self._curve.span_count

    @property
    def sample_count(self) -> int:
        return len(self.t)

    @property
    def spans(self) -> np.ndarray:
        """``spans[b] = b + d``: the span of each block."""
        return np.arange(self.span_count) + self._curve.degree

    @property
    def xy(self) -> np.ndarray | None:
        """``(M, 2)``: ``xy[m] = C(t[m])`` (a view of :attr:`planes`; ``xy[:, 0]`` is contiguous)."""
        return self.planes[0].T if self.with_points else None

    def derivative_xy(self, r: int) -> np.ndarray:
        """``(M, 2)``: the ``r``-th derivative ``C^(r)`` at the samples, ``r <= derivatives``."""
        r = check_integer("derivative", r, 0)
        if r > self.derivatives or not self.with_points:
            raise ValueError(f"this sampler keeps derivatives up to {self.derivatives}, asked for {r}")
        return self.planes[r].T

    @property
    def values(self) -> np.ndarray:
        """``(M, d+1)`` basis values (computed when first asked for after a change)."""
        if self._values is None:
            self._values = np.empty((self.sample_count, self._curve.degree + 1))
            self._values_dirty = [(0, self.span_count)]
        for lo, hi in self._values_dirty:
            self._basis_blocks(0, lo, hi, self._values, own=True)
        self._values_dirty = []
        return self._values

    def set_counts(self, counts=None, windows=None, drawn=None) -> None:
        """Lay the samples out anew: ``counts[b]`` samples over ``windows[b]`` of block ``b`` (all recomputed).

        ``drawn[b] = False`` marks a block the view does not draw (its samples
        are not joined in :attr:`connect`).
        """
        S = self.span_count
        counts = np.full(S, self.default_count, dtype=np.int64) if counts is None else check_sample_counts(counts, S)
        whole = windows is None
        w = np.tile([0.0, 1.0], (S, 1)) if whole else _check_windows(windows, S)
        drawn = np.ones(S, dtype=bool) if drawn is None else np.asarray(drawn, dtype=bool).reshape(S)
        self.counts, self.windows, self.drawn = counts, w, drawn
        self.offsets = np.concatenate([[0], np.cumsum(counts)])
        M = int(self.offsets[-1])
        self._last = self.offsets[1:] - 1
        # blocks grouped by count: each group's samples are one product with E_P
        sizes, inverse = np.unique(counts, return_inverse=True)
        self._groups = [(int(P), np.flatnonzero(inverse == g)) for g, P in enumerate(sizes)]
        self._uniform = int(sizes[0]) if len(sizes) == 1 else None
        if self._uniform:
            v = np.tile(np.linspace(0.0, 1.0, self._uniform), S)
        else:
            v = (np.arange(M) - np.repeat(self.offsets[:-1], counts)) / np.repeat(counts - 1, counts)
        self._windowed = np.flatnonzero((w[:, 0] != 0.0) | (w[:, 1] != 1.0))
        if self._windowed.size:
            wb = self._windowed
            at = _expand(self.offsets[wb], counts[wb])
            v[at] = np.repeat(w[wb, 0], counts[wb]) + np.repeat(w[wb, 1] - w[wb, 0], counts[wb]) * v[at]
            v[self._last[wb]] = w[wb, 1]  # exactly the window's end
        self._u = v  # the sample's parameter in its span, u in [0, 1]
        self._ends = np.flatnonzero(w[:, 1] == 1.0)  # blocks whose last sample is exactly t_{s+1}
        self._window_matrices = {}
        self._bernstein = {}
        self._block = self._connect = None
        self.t = np.empty(M)
        R, d = self.derivatives, self._curve.degree
        self.planes = (np.empty if R <= d else np.zeros)((R + 1, 2, M if self.with_points else 0))
        self._values = None
        self._values_dirty = []
        self._parameters(0, S)
        if self.with_points:
            self._points(0, S)

    @property
    def block(self) -> np.ndarray:
        """``(M,)``: the block of each sample."""
        if self._block is None:
            self._block = np.repeat(np.arange(self.span_count), self.counts)
        return self._block

    @property
    def connect(self) -> np.ndarray:
        """``(M,)``: whether sample ``m`` joins sample ``m + 1`` in the drawn polyline.

        Not across the end of a block whose window stops short of the span's end
        (or the start of one that begins late), nor within or next to a block laid
        out as not drawn; never after the last sample.
        """
        if self._connect is None:
            w, drawn = self.windows, self.drawn
            joined = np.repeat(drawn, self.counts)
            joined[self._last] = False
            joined[self._last[:-1]] = drawn[:-1] & drawn[1:] & (w[:-1, 1] == 1.0) & (w[1:, 0] == 0.0)
            self._connect = joined
        return self._connect

    def update(self, curve: Curve, change: CurveChange | None = None, counts=None) -> tuple[int, int]:
        """Follow ``curve``; return the changed block range ``(lo, hi)`` (``(0, 0)``: nothing changed).

        ``change`` is the :class:`CurveChange` from the sampler's curve to
        ``curve`` (computed here when not given). Same layout: only blocks that
        changed knots or points reach are recomputed. A new layout (degree, kind,
        size) lays the samples out anew, with ``counts`` if given.
        """
        curve = check_curve(curve)
        old = self._curve
        if change is None:
            change = CurveChange.between(old, curve)
        self._curve = curve
        if change.layout:
            self.set_counts(counts)
            return 0, self.span_count
        d, S = curve.degree, self.span_count
        ranges = []
        if change.knots.size > LOCAL_LIMIT:
            ranges = [(0, S)]
        elif change.knots.size:
            ranges = curve.basis_pieces.changed_from(old.basis_pieces)  # known when the curve was made from old
            if ranges is None:
                ranges = knot_blocks(d, change.knots, old.basis_pieces.empty, curve.basis_pieces.empty)
        for lo, hi in ranges:
            self._parameters(lo, hi)
        if ranges and self._values is not None:
            self._values_dirty = _union(self._values_dirty, ranges, S)
        if self.with_points:
            moved = change.coefficients(curve)
            if moved.size > LOCAL_LIMIT:
                ranges = [(0, S)]
            elif moved.size:
                ranges = _union(ranges, point_blocks(curve.basis_pieces, moved), S)
            for lo, hi in ranges:
                self._points(lo, hi)
        if not ranges:
            return 0, 0
        return ranges[0][0], ranges[-1][1]

    def knot_points(self) -> np.ndarray:
        """``C(t_d), .., C(t_N)``: the ends of every span's piece (exact, whatever the windows)."""
        Q = self._curve.pieces.bezier(0)
        return np.concatenate([Q[:, 0], Q[-1:, -1]])

    def block_samples(self, lo: int, hi: int) -> slice:
        """The sample slice of blocks ``lo .. hi-1``."""
        return slice(int(self.offsets[lo]), int(self.offsets[hi]))

    def basis_values(self, lo: int = 0, hi: int | None = None, derivative: int = 0) -> np.ndarray:
        """The ``r``-th derivative of the non-zero basis functions at the samples of blocks ``lo .. hi-1``, ``(m, d+1)``.

        Column ``k`` is ``b_{d,w+k}`` with ``w`` the block, or for an empty block the
        block of the piece it repeats (``curve.basis_pieces.window_start``).
        """
        S = self.span_count
        hi = S if hi is None else hi
        if not (0 <= lo <= hi <= S):
            raise ValueError(f"block range {lo}..{hi} is outside 0..{S}")
        r = check_integer("derivative", derivative, 0)
        sl = self.block_samples(lo, hi)
        out = np.zeros((self.sample_count, self._curve.degree + 1))
        if r <= self._curve.degree:
            self._basis_blocks(r, lo, hi, out, own=False)
        return out[sl]

    # -- internals ----------------------------------------------------------
    def _parameters(self, lo: int, hi: int) -> None:
        """``t`` of blocks ``lo .. hi-1``: ``t_s + (t_{s+1} - t_s) u``, the span's end exactly."""
        basis = self._curve.basis_pieces
        a, b = int(self.offsets[lo]), int(self.offsets[hi])
        t = self.t[a:b]
        if self._uniform:  # every block alike: broadcast, no repeat
            P = self._uniform
            t = t.reshape(hi - lo, P)
            np.multiply(basis.width[lo:hi, None], self._u[a:b].reshape(hi - lo, P), out=t)
            t += basis.left[lo:hi, None]
        else:
            counts = self.counts[lo:hi]
            np.multiply(np.repeat(basis.width[lo:hi], counts), self._u[a:b], out=t)
            t += np.repeat(basis.left[lo:hi], counts)
        i, j = self._ends.searchsorted(lo), self._ends.searchsorted(hi)
        if i < j:
            ends = self._ends[i:j]
            self.t[self._last[ends]] = self._curve.knots[ends + self._curve.degree + 1]

    def _bernstein_of(self, m: int, P: int) -> np.ndarray:
        key = (m, P)
        E = self._bernstein.get(key)
        if E is None:
            E = self._bernstein[key] = np.ascontiguousarray(bernstein_matrix(m, np.linspace(0.0, 1.0, P)).T)
        return E

    def _windowed_pieces(self, pieces: np.ndarray, m: int, lo: int) -> np.ndarray:
        """``pieces`` (blocks ``lo ..``, Bezier coefficients of degree ``m``) restricted to the blocks' windows."""
        a, b = self._windowed.searchsorted(lo), self._windowed.searchsorted(lo + len(pieces))
        if a == b:
            return pieces
        W = self._window_matrices.get(m)
        if W is None:
            w = self.windows[self._windowed]
            W = self._window_matrices[m] = window_matrices(m, w[:, 0], w[:, 1])
        pieces = pieces.copy()
        at = self._windowed[a:b] - lo
        pieces[at] = np.matmul(W[a:b], pieces[at])
        return pieces

    def _evaluate_blocks(self, pieces: np.ndarray, lo: int, hi: int, out: np.ndarray, axis_last: bool) -> None:
        """Samples of the Bezier ``pieces`` ``(hi-lo, m+1, K)`` of blocks ``lo .. hi-1`` into ``out``.

        ``out`` is ``(M, K)`` (``axis_last``) or ``(K, M)``. One matrix product per
        group of equal counts; an empty span's block is its constant exactly.
        """
        m = pieces.shape[1] - 1
        pieces = self._windowed_pieces(pieces, m, lo)
        single = len(self._groups) == 1
        for P, blocks in self._groups:
            if single:
                k, part, contiguous = hi - lo, pieces, True
            else:
                a, b = blocks.searchsorted(lo), blocks.searchsorted(hi)
                if a == b:
                    continue
                k = b - a
                contiguous = k == hi - lo  # every block in the range has this count
                part = pieces if contiguous else pieces[blocks[a:b] - lo]  # (k, m+1, K)
            E = self._bernstein_of(m, P)  # (m+1, P)
            if contiguous:
                sl = self.block_samples(lo, hi)
                if axis_last:
                    np.matmul(E.T, part, out=out[sl].reshape(k, P, -1))
                else:
                    np.matmul(part.transpose(2, 0, 1), E, out=out[:, sl].reshape(out.shape[0], k, P))
                continue
            idx = (self.offsets[blocks[a:b]][:, None] + np.arange(P)).ravel()
            if axis_last:
                out[idx] = np.matmul(E.T, part).reshape(-1, part.shape[2])
            else:
                out[:, idx] = np.matmul(part.transpose(2, 0, 1), E).reshape(part.shape[2], -1)
        empty = self._curve.basis_pieces.empty[lo:hi]
        if empty.any():
            empty = np.flatnonzero(empty)
            counts = self.counts[lo + empty]
            idx = _expand(self.offsets[lo + empty], counts)
            constant = np.repeat(pieces[empty, 0], counts, axis=0)  # (samples, K)
            if axis_last:
                out[idx] = constant
            else:
                out[:, idx] = constant.T

    def _basis_blocks(self, r: int, lo: int, hi: int, out: np.ndarray, own: bool) -> None:
        """Basis values (``r``-th derivatives) of blocks ``lo .. hi-1``; with ``own`` an empty block's in its own columns."""
        if hi <= lo:
            return
        basis = self._curve.basis_pieces
        Z = basis.bezier(r)[lo:hi]
        empty = np.flatnonzero(basis.empty[lo:hi])
        if own and empty.size:
            Z = Z.copy()
            Z[empty] = own_columns(Z[empty], basis, lo + empty)
        self._evaluate_blocks(Z, lo, hi, out, axis_last=True)

    def _points(self, lo: int, hi: int) -> None:
        """The curve and its derivatives on blocks ``lo .. hi-1``."""
        if hi <= lo:
            return
        pieces = self._curve.pieces
        for r in range(min(self.derivatives, self._curve.degree) + 1):
            self._evaluate_blocks(pieces.bezier(r)[lo:hi], lo, hi, self.planes[r], axis_last=False)


def _union(a: list, b: list, limit: int) -> list:
    """The union of two lists of block ranges, merged."""
    both = a + b
    return merged_ranges([r[0] for r in both], [r[1] for r in both], limit)


def _expand(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """``concatenate([arange(s, s + l) for s, l in zip(starts, lengths)])``, vectorised."""
    begin = np.cumsum(lengths) - lengths
    return np.repeat(starts - begin, lengths) + np.arange(int(lengths.sum()))
