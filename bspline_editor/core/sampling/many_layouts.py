"""The level of detail of many curves in one view: which of their samplers a pan or zoom lays out again (pure numpy).

A drawing's inactive curves each keep a :class:`~bspline_editor.core.LodSampler`
laid out by :func:`~bspline_editor.core.curve_plan` (level of detail). Planning
every curve again at every step of a pan or zoom costs a Python call per curve;
:class:`ManyLayouts` decides for all the curves at once, from one array of their
spans, which layouts no longer draw the view within tolerance, and plans only those:

* a curve is laid out for its *planned rect*, the view widened by :data:`PAN_MARGIN`
  of its size on each side (the spans there are sampled as if on screen), so a pan
  within that rect needs no new samples;
* a span laid out whole (drawn, window ``[0, 1]``) is drawn within tolerance
  anywhere at the zoom it was planned for; a span that is not (left out, or only a
  window of it sampled) needs a new layout only when its control box meets the view
  and the view has left the planned rect (a span lies in the convex hull of its
  Bezier control points: Piegl & Tiller, *The NURBS Book*, chapter 1);
* a chord's sag grows with the zoom (it is ``h^2/8 max |C''|`` in pixels), so a curve
  in view must be planned again when the view zooms in by more than :data:`ZOOM_IN_SLACK`
  since its layout (a sag designed at :data:`.level_of_detail.TOLERANCE` stays under
  ``TOLERANCE * ZOOM_IN_SLACK``) and any curve when it zooms out by more than
  :data:`ZOOM_OUT_SLACK` (more samples than needed); well before that (:data:`REFINE_IN`,
  :data:`REFINE_OUT`) :meth:`ManyLayouts.refine` lays them out again a few at a time,
  while the view is idle, so that a zoom does not plan all the curves in one step.
"""

from __future__ import annotations

import time

import numpy as np

from ..curve.curve import Curve
from .chords import over_points
from .level_of_detail import apply_plan, curve_plan
from .sampling import LodSampler
from .view_cuts import projected

__all__ = [
    "ManyLayouts",
    "PAN_MARGIN",
    "REFINE_IN",
    "REFINE_OUT",
    "ZOOM_IN_SLACK",
    "ZOOM_OUT_SLACK",
    "planned_rect",
    "span_boxes",
]

#: A layout plans for the view widened by this fraction of its width (height) on each side.
PAN_MARGIN = 0.5
#: A layout is kept while the view zooms in by at most this factor (the sag, designed at 0.25 px, stays under 0.5 px).
ZOOM_IN_SLACK = 2.0
#: ... and while it zooms out by at most this factor (more samples than needed, none too few).
ZOOM_OUT_SLACK = 4.0
#: Layouts a view has zoomed into by more than this factor, or out of by more than :data:`REFINE_OUT`, are laid
#: out again while the view is idle (:meth:`ManyLayouts.refine`), a few at a time, before they must be.
REFINE_IN = 1.1
REFINE_OUT = 2.0


def span_boxes(curve: Curve) -> np.ndarray:
    """``(S, 4)``: ``(x0, x1, y0, y1)`` of the box of each span's (projected) Bezier control points."""
    P, _ = projected(curve.pieces.bezier(0))
    lo, hi = over_points(np.minimum, P), over_points(np.maximum, P)
    return np.column_stack([lo[:, 0], hi[:, 0], lo[:, 1], hi[:, 1]])


def planned_rect(view, margin: float = PAN_MARGIN) -> tuple[float, float, float, float]:
    """``view = (x0, x1, y0, y1)`` widened by ``margin`` of its width and height on each side."""
    x0, x1, y0, y1 = (float(v) for v in view)
    dx, dy = margin * (x1 - x0), margin * (y1 - y0)
    return x0 - dx, x1 + dx, y0 - dy, y1 + dy


def _covered(sampler, plan) -> np.ndarray:
    """Which blocks the sampler, laid out for ``plan`` (or found good for it), draws whole with the counts the
    plan asks for: within tolerance wherever they are, at the zoom planned for."""
    w = sampler.windows
    return sampler.drawn & plan.drawn & (w[:, 0] == 0.0) & (w[:, 1] == 1.0)


class ManyLayouts:
    """The samplers of many curves (a list, by slot) and where each was laid out.

    :meth:`set_samplers` hands it the samplers (those whose curve changed marked
    fresh; :meth:`new_sampler` makes new ones laid out for the view),
    :meth:`follow` lays out for a view those that must be and returns their
    slots, :meth:`refine` those a zoom left finer or coarser than needed; a
    slot's samples are ``samplers[slot].xy`` joined by ``.connect``.
    """

    def __init__(self):
        self.samplers: list = []
        self._boxes: list[np.ndarray] = []
        self._curves: list = []
        self._covered: list[np.ndarray] = []
        self._rects = np.zeros((0, 4))
        self._pixels = np.zeros((0, 2))
        self._laid = np.zeros(0, dtype=bool)
        self._joined = None  # (boxes, owner, covered) of all spans, made when first needed after a change
        self._made: dict[int, tuple] = {}  # id(sampler) -> (curve, covered, rect, pixel) of new_sampler's samplers

    def new_sampler(self, curve: Curve, view, pixel) -> LodSampler:
        """A sampler of ``curve`` laid out for ``view`` at ``pixel`` at once (one layout, not a default one and then
        the view's); :meth:`set_samplers` takes it as laid out (hand it in as not fresh)."""
        rect = planned_rect(view)
        plan = curve_plan(curve, rect, pixel)
        if not plan.drawable:
            return LodSampler(curve)
        counts, windows, drawn = plan.layout()
        sampler = LodSampler(curve, counts, windows=windows, drawn=drawn)
        self._made[id(sampler)] = (sampler, _covered(sampler, plan), rect, pixel)
        return sampler

    def set_samplers(self, samplers, fresh) -> None:
        """Use ``samplers`` (by slot); ``fresh[k]``: slot ``k``'s sampler is new or follows a new curve (its old
        layout, if any, is not known to be laid out for a view)."""
        old = {id(s): k for k, s in enumerate(self.samplers)}
        boxes, curves, covered, rects, pixels, laid = [], [], [], [], [], []
        for sampler, new in zip(samplers, fresh):
            k = None if new else old.get(id(sampler))
            made = None if new else self._made.get(id(sampler))
            if made is not None and made[0] is sampler:
                boxes.append(span_boxes(sampler.curve))
                covered.append(made[1])
                rects.append(made[2])
                pixels.append(made[3])
                laid.append(True)
            elif k is not None and self._curves[k] is sampler.curve:
                boxes.append(self._boxes[k])
                covered.append(self._covered[k])
                rects.append(self._rects[k])
                pixels.append(self._pixels[k])
                laid.append(self._laid[k])
            else:
                boxes.append(span_boxes(sampler.curve))
                covered.append(np.zeros(sampler.span_count, dtype=bool))
                rects.append(np.zeros(4))
                pixels.append(np.ones(2))
                laid.append(False)
            curves.append(sampler.curve)
        self.samplers = list(samplers)
        self._boxes, self._curves, self._covered = boxes, curves, covered
        self._rects = np.array(rects, dtype=float).reshape(-1, 4)
        self._pixels = np.array(pixels, dtype=float).reshape(-1, 2)
        self._laid = np.array(laid, dtype=bool)
        self._joined = None
        self._made = {}

    def _factors(self, view, pixel):
        """``(must, zoom_in, zoom_out, in_view)`` per slot for ``view`` at ``pixel``."""
        C = len(self.samplers)
        if self._joined is None:
            owner = np.repeat(np.arange(C), [len(b) for b in self._boxes])
            boxes = np.concatenate(self._boxes) if C else np.zeros((0, 4))
            self._joined = (boxes, owner, np.concatenate(self._covered) if C else np.zeros(0, dtype=bool))
        boxes, owner, covered = self._joined
        x0, x1, y0, y1 = (float(v) for v in view)
        p = np.asarray(pixel, dtype=float)
        R = self._rects
        meets = (boxes[:, 1] >= x0) & (boxes[:, 0] <= x1) & (boxes[:, 3] >= y0) & (boxes[:, 2] <= y1)
        in_view = np.bincount(owner[meets], minlength=C) > 0
        open_in_view = np.bincount(owner[meets & ~covered], minlength=C) > 0
        inside = (R[:, 0] <= x0) & (R[:, 1] >= x1) & (R[:, 2] <= y0) & (R[:, 3] >= y1)
        zoom_in = (self._pixels / p).max(axis=1)
        zoom_out = (p / self._pixels).max(axis=1)
        must = ~self._laid | (in_view & (zoom_in > ZOOM_IN_SLACK)) | (zoom_out > ZOOM_OUT_SLACK) | (open_in_view & ~inside)
        return must, zoom_in, zoom_out, in_view

    def stale(self, view, pixel) -> np.ndarray:
        """``(C,)``: which slots' layouts do not draw ``view`` at ``pixel`` (data units per pixel) within tolerance."""
        return self._factors(view, pixel)[0]

    def due(self, view, pixel) -> np.ndarray:
        """The slots that :meth:`refine` would lay out for ``view`` at ``pixel``, the first first: any :meth:`stale`
        one, the curves in view zoomed into by more than :data:`REFINE_IN` since their layout (the most first), then
        those zoomed out of by more than :data:`REFINE_OUT`."""
        return np.concatenate(self._due(view, pixel))

    def _due(self, view, pixel):
        must, zoom_in, zoom_out, in_view = self._factors(view, pixel)
        finer = ~must & in_view & (zoom_in > REFINE_IN)
        fewer = np.flatnonzero(~must & ~finer & (zoom_out > REFINE_OUT))
        finer = np.flatnonzero(finer)
        return np.flatnonzero(must), finer[np.argsort(-zoom_in[finer], kind="stable")], fewer

    def follow(self, view, pixel, force=()) -> list[int]:
        """Lay out for ``view`` at ``pixel`` every slot that :meth:`stale` says (and the slots ``force``, anew
        whatever their plan says); the slots whose samples changed, in order."""
        stale = self.stale(view, pixel)
        forced = np.zeros(len(stale), dtype=bool)
        forced[list(force)] = True
        return self._lay_out(np.flatnonzero(stale | forced).tolist(), view, pixel, forced)

    def refine(self, view, pixel, until: float | None = None, clock=time.perf_counter) -> tuple[list[int], bool]:
        """Lay out the slots :meth:`due` for ``view`` at ``pixel``, in that order, until ``clock()`` passes ``until``
        (``None``: all of them; at least one is laid out); the slots whose samples changed, in order, and
        whether some are still due. A layout zoomed out of is laid out anew with fewer samples (its plan
        alone would keep it: too many samples are not too few)."""
        must, finer, fewer = self._due(view, pixel)
        due = np.concatenate([must, finer, fewer]).tolist()
        forced = np.zeros(len(self.samplers), dtype=bool)
        forced[fewer] = True
        done, changed = 0, []
        for k in due:
            done += 1
            changed += self._lay_out([k], view, pixel, forced)
            if until is not None and clock() >= until:
                break
        return sorted(changed), done < len(due)

    def _lay_out(self, slots, view, pixel, forced=None) -> list[int]:
        rect = planned_rect(view)
        changed = []
        for k in slots:
            sampler = self.samplers[k]
            force = bool(forced is not None and forced[k])
            plan = curve_plan(sampler.curve, rect, pixel)
            if not plan.drawable:
                continue
            if apply_plan(sampler, plan, force) or force:
                changed.append(k)
            self._covered[k] = _covered(sampler, plan)
            self._rects[k] = rect
            self._pixels[k] = pixel
            self._laid[k] = True
            self._joined = None
        return changed
