"""Where the one sampler's samples lie, and the matrix products that evaluate Bezier pieces there.

Block ``b`` (span ``b + d``) gets ``counts[b] >= 2`` samples at ``v = 0, 1/(P-1), .., 1``
of its window ``[u0, u1]`` of the span, ``u = u0 + (u1 - u0) v``; the blocks lie one
after another in flat arrays (``offsets[b] .. offsets[b+1]``). A piece's Bezier
coefficients, restricted to the window by a blossom matrix
(:func:`.bernstein.window_matrices`), are evaluated for all blocks with the same
count by one product with the fixed Bernstein matrix ``E_P[j, p] = B_{m,j}(v_p)``:
so a sample stands for the exact local parameter, not for ``t`` rounded to a
double. An empty span's block is its constant, exactly.
"""

from __future__ import annotations

import functools

import numpy as np

from ..basis_functions.bernstein import bernstein_matrix, window_matrices
from ..checks import check_sample_counts

__all__ = ["SampleLayout", "expand"]


@functools.lru_cache(maxsize=1024)
def _bernstein(m: int, P: int) -> np.ndarray:
    """``E_P`` ``(m+1, P)``: ``E[j, p] = B_{m,j}(p/(P-1))``, read-only and shared by every layout (a view laid out
    anew, e.g. each of a drawing's curves after a zoom, asks for the same few counts again)."""
    E = np.ascontiguousarray(bernstein_matrix(m, np.linspace(0.0, 1.0, P)).T)
    E.setflags(write=False)
    return E


def expand(starts: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """``concatenate([arange(s, s + l) for s, l in zip(starts, lengths)])``, vectorised."""
    begin = np.cumsum(lengths) - lengths
    return np.repeat(starts - begin, lengths) + np.arange(int(lengths.sum()))


def _check_windows(windows, size: int) -> np.ndarray:
    w = np.array(windows, dtype=float)
    if w.shape != (size, 2):
        raise ValueError(f"expected {size} sample windows (u0, u1), got shape {w.shape}")
    good = np.isfinite(w).all(axis=1) & (w[:, 0] >= 0.0) & (w[:, 0] < w[:, 1]) & (w[:, 1] <= 1.0)
    if not good.all():
        b = int(np.argmin(good))
        raise ValueError(f"sample windows need 0 <= u0 < u1 <= 1, window {b} is {tuple(w[b])}")
    return w


class SampleLayout:
    """``counts``, ``windows`` and ``drawn`` per block, and what follows from them.

    ``offsets`` ``(S+1,)``, ``u`` ``(M,)`` each sample's parameter in its span,
    ``block`` and ``connect`` ``(M,)`` (computed when first asked for).
    """

    def __init__(self, size: int, counts, windows=None, drawn=None):
        counts = check_sample_counts(counts, size)
        w = np.tile([0.0, 1.0], (size, 1)) if windows is None else _check_windows(windows, size)
        self.counts, self.windows = counts, w
        self.drawn = np.ones(size, dtype=bool) if drawn is None else np.asarray(drawn, dtype=bool).reshape(size)
        self.offsets = np.concatenate([[0], np.cumsum(counts)])
        self.sample_count = M = int(self.offsets[-1])
        self.last = self.offsets[1:] - 1
        # blocks grouped by count: each group's samples are one product with E_P
        sizes, inverse = np.unique(counts, return_inverse=True)
        self.groups = [(int(P), np.flatnonzero(inverse == g)) for g, P in enumerate(sizes)]
        self.uniform = int(sizes[0]) if len(sizes) == 1 else None
        if self.uniform:
            v = np.tile(np.linspace(0.0, 1.0, self.uniform), size)
        else:
            v = (np.arange(M) - np.repeat(self.offsets[:-1], counts)) / np.repeat(counts - 1, counts)
        self.windowed = np.flatnonzero((w[:, 0] != 0.0) | (w[:, 1] != 1.0))
        if self.windowed.size:
            wb = self.windowed
            at = expand(self.offsets[wb], counts[wb])
            v[at] = np.repeat(w[wb, 0], counts[wb]) + np.repeat(w[wb, 1] - w[wb, 0], counts[wb]) * v[at]
            v[self.last[wb]] = w[wb, 1]  # exactly the window's end
        self.u = v
        self.ends = np.flatnonzero(w[:, 1] == 1.0)  # blocks whose last sample is exactly t_{s+1}
        self._window_matrices: dict[int, np.ndarray] = {}
        self._block = self._connect = None

    @property
    def block(self) -> np.ndarray:
        """``(M,)``: the block of each sample."""
        if self._block is None:
            self._block = np.repeat(np.arange(len(self.counts)), self.counts)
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
            joined[self.last] = False
            joined[self.last[:-1]] = drawn[:-1] & drawn[1:] & (w[:-1, 1] == 1.0) & (w[1:, 0] == 0.0)
            self._connect = joined
        return self._connect

    def block_samples(self, lo: int, hi: int) -> slice:
        """The sample slice of blocks ``lo .. hi-1``."""
        return slice(int(self.offsets[lo]), int(self.offsets[hi]))

    def parameters(self, left: np.ndarray, width: np.ndarray, right: np.ndarray, lo: int, hi: int, t: np.ndarray) -> None:
        """``t`` of blocks ``lo .. hi-1`` from their spans' ``left`` ends and ``width`` (``right`` the exact ends)."""
        a, b = int(self.offsets[lo]), int(self.offsets[hi])
        out = t[a:b]
        if self.uniform:  # every block alike: broadcast, no repeat
            P = self.uniform
            out = out.reshape(hi - lo, P)
            np.multiply(width[lo:hi, None], self.u[a:b].reshape(hi - lo, P), out=out)
            out += left[lo:hi, None]
            if not self.windowed.size:  # every block ends at its span's end
                out[:, -1] = right[lo:hi]
                return
        else:
            counts = self.counts[lo:hi]
            np.multiply(np.repeat(width[lo:hi], counts), self.u[a:b], out=out)
            out += np.repeat(left[lo:hi], counts)
        i, j = self.ends.searchsorted(lo), self.ends.searchsorted(hi)
        if i < j:
            ends = self.ends[i:j]
            t[self.last[ends]] = right[ends]

    def _bernstein_of(self, m: int, P: int) -> np.ndarray:
        return _bernstein(m, P)

    def _windowed_pieces(self, pieces: np.ndarray, m: int, lo: int) -> np.ndarray:
        """``pieces`` (blocks ``lo ..``, Bezier coefficients of degree ``m``) restricted to the blocks' windows."""
        if not self.windowed.size:
            return pieces
        a, b = self.windowed.searchsorted(lo), self.windowed.searchsorted(lo + len(pieces))
        if a == b:
            return pieces
        W = self._window_matrices.get(m)
        if W is None:
            w = self.windows[self.windowed]
            W = self._window_matrices[m] = window_matrices(m, w[:, 0], w[:, 1])
        pieces = pieces.copy()
        at = self.windowed[a:b] - lo
        pieces[at] = np.matmul(W[a:b], pieces[at])
        return pieces

    def evaluate(self, pieces: np.ndarray, lo: int, hi: int, out: np.ndarray, axis_last: bool, empty: np.ndarray) -> None:
        """Samples of the Bezier ``pieces`` ``(hi-lo, m+1, K)`` of blocks ``lo .. hi-1`` into ``out``.

        ``out`` is ``(M, K)`` (``axis_last``) or ``(K, M)``; ``empty`` marks the
        blocks (of ``lo .. hi-1``) of empty spans, which get their constant
        (``None``: there are none).
        """
        m = pieces.shape[1] - 1
        pieces = self._windowed_pieces(pieces, m, lo)
        single = len(self.groups) == 1
        for P, blocks in self.groups:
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
        if empty is not None and empty.any():
            empty = np.flatnonzero(empty)
            counts = self.counts[lo + empty]
            idx = expand(self.offsets[lo + empty], counts)
            constant = np.repeat(pieces[empty, 0], counts, axis=0)  # (samples, K)
            if axis_last:
                out[idx] = constant
            else:
                out[:, idx] = constant.T
