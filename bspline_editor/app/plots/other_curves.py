"""The drawing's other curves in the curve plot: every visible curve but the active one.

The active curve is drawn by :class:`.curve_view.CurveView` (polygon,
pentagons, knot markers; the math layer adds the construction and the comb).
Each other visible curve is drawn here as its line only, in its colour of
:data:`bspline_editor.colours.CURVE_PALETTE`, under the active curve; with
:attr:`OtherCurves.polygons_action` (View ▸ Show all control polygons) its
control polygon too, lighter. Each line has its own :class:`LodSampler` laid
out by the core's plan for the view (:func:`~bspline_editor.core.level_of_detail.curve_plan`),
as the active curve's: smooth at any zoom, as many points as the screen needs.

All the lines are one item and all the polygons another (a pen a curve): a
repaint then asks one bounding box and makes one paint call, not a hundred.
These curves are still while the active one is edited: a change of the
document that only changes the active curve (every move of a drag) does not
touch them, and they are blitted from the item's device cache meanwhile.
They are drawn again when the drawing's list of curves changes (one of them
edited, added, removed, shown, hidden, made active...). When the view
changes, :class:`~bspline_editor.core.sampling.many_layouts.ManyLayouts`
decides for all the curves at once (one array of all their spans) which
layouts no longer draw the view within tolerance, and only those are planned
anew: a pan within the area laid out (the view and half a view around it) or
a small zoom costs no new samples at all. The lines a zoom leaves with more or
fewer samples than they need, though still within tolerance, are laid out anew
a few at a time while the view is idle (:meth:`OtherCurves.refining`).

A click within :data:`PICK_PX` pixels of another curve's line (nearer to it
than to the active curve, and not on a control point) makes that curve active.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets

from ...colours import curve_colour, lighter
from ...core import LodSampler
from ...core.sampling.many_layouts import ManyLayouts
from ...document import Change
from .palette import ANTIALIAS_LIMIT, cosmetic_pen
from .polylines import Polylines

__all__ = ["OtherCurves", "PICK_PX", "distance_px", "nearest_leg"]

#: A click this many pixels from a curve's line is on it.
PICK_PX = 6.0
#: Milliseconds of laying out lines anew at a turn of the event loop while the view is idle after a zoom.
REFINE_MS = 4.0
#: Under the active curve's polygon (z 0) and line.
LINE_Z, POLYGON_Z = -2.0, -3.0
LEFT = QtCore.Qt.MouseButton.LeftButton


def nearest_leg(xy: np.ndarray, connect: np.ndarray, q, scale) -> tuple[float, int, float]:
    """The distance in pixels from ``q`` to the nearest leg of the polyline ``xy`` (``connect[i]`` joins ``i``
    to ``i + 1``; ``scale`` the data units per pixel in x and y), the leg's index ``i`` and the fraction of it
    where the foot lies; ``(inf, -1, nan)`` when there is no leg."""
    p = (np.asarray(xy, dtype=float) - np.asarray(q, dtype=float)) / np.asarray(scale, dtype=float)
    if len(p) < 2:
        return np.inf, -1, np.nan
    with np.errstate(invalid="ignore", over="ignore"):
        a, b = p[:-1], p[1:]
        legs = np.flatnonzero(np.asarray(connect[:-1], dtype=bool) & np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1))
        if not len(legs):
            return np.inf, -1, np.nan
        a, ab = a[legs], (b - a)[legs]
        length2 = np.einsum("ij,ij->i", ab, ab)
        f = np.clip(-np.einsum("ij,ij->i", a, ab) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
        foot = a + f[:, None] * ab
        d = np.hypot(foot[:, 0], foot[:, 1])
    k = int(np.argmin(d))
    return float(d[k]), int(legs[k]), float(f[k])


def _nearest_point(xy: np.ndarray, q, scale) -> tuple[float, int]:
    """The distance in pixels from ``q`` to the nearest of the points ``xy`` and its index (``(inf, -1)``: none)."""
    p = (np.asarray(xy, dtype=float) - np.asarray(q, dtype=float)) / np.asarray(scale, dtype=float)
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.hypot(p[:, 0], p[:, 1])
    d = np.where(np.isnan(d), np.inf, d)
    if not len(d):
        return np.inf, -1
    k = int(np.argmin(d))
    return float(d[k]), k


def distance_px(xy: np.ndarray, connect: np.ndarray, q, scale) -> float:
    """The distance in pixels from ``q`` to the polyline ``xy`` (``connect[i]`` joins ``i`` to ``i + 1``),
    with ``scale`` the data units per pixel in x and y (its points alone count too)."""
    if len(xy) == 0:
        return np.inf
    p = (np.asarray(xy, dtype=float) - np.asarray(q, dtype=float)) / np.asarray(scale, dtype=float)
    with np.errstate(invalid="ignore", over="ignore"):
        best = np.nanmin(np.hypot(p[:, 0], p[:, 1])) if np.isfinite(p).any() else np.inf
    return float(min(best, nearest_leg(xy, connect, q, scale)[0]))


@dataclass
class _Drawn:
    """One other curve as drawn: its entry, its sampler, its colour's index, and its line in the shared items."""

    entry: object
    sampler: LodSampler
    index: int
    slot: int = -1  # its line's number in the shared items (-1: not yet set)


class OtherCurves(QtCore.QObject):
    """The other visible curves of ``document``'s drawing in ``curve_view``'s plot.

    All their lines are one item, :attr:`lines` (a :class:`Polylines` with a pen a
    curve: one bounding box and one paint call a repaint however many curves
    there are), their polygons another, :attr:`polygons`. :meth:`keys` are the
    entries' keys of the curves drawn, :meth:`line` the drawn points of one.
    """

    def __init__(self, document, curve_view, parent=None):
        super().__init__(parent)
        self.document = document
        self.view = curve_view
        self._drawn: dict[int, _Drawn] = {}
        self._stale = False
        self.layouts = ManyLayouts()
        self._refining = False  # some layouts are due to be made finer (or coarser) while the view is idle
        self._refine_timer = QtCore.QTimer(self)
        self._refine_timer.setSingleShot(True)
        self._refine_timer.setInterval(0)
        self._refine_timer.timeout.connect(self._refine)
        self.lines = Polylines([])
        self.polygons = Polylines([])
        self.lines.setZValue(LINE_Z)
        self.polygons.setZValue(POLYGON_Z)
        self.polygons_action = QtGui.QAction("Show all control polygons", self)
        self.polygons_action.setObjectName("showAllPolygonsAction")
        self.polygons_action.setCheckable(True)
        self.polygons_action.toggled.connect(self.polygons.setVisible)
        self.polygons.setVisible(False)
        for item in (self.polygons, self.lines):
            curve_view.add_item(item)
        self._sync(document.drawing)
        curve_view.view_box.sigRangeChanged.connect(self._view_changed)
        curve_view.view_box.sigResized.connect(self._view_changed)
        curve_view.plot_widget.scene().sigMouseClicked.connect(self._clicked)
        document.subscribe(self._on_change)

    def keys(self) -> list[int]:
        """The keys of the entries of the curves drawn here, in the order of their lines."""
        return list(self._drawn)

    def line(self, key) -> tuple[np.ndarray, np.ndarray]:
        """``(x, y)`` of the drawn line of the curve whose entry has ``key``."""
        return self.lines.line(self._drawn[key].slot)

    def sampler_of(self, key) -> LodSampler:
        """The samples drawn of the curve whose entry has ``key``."""
        return self._drawn[key].sampler

    # -- the document -> the lines ------------------------------------------------
    def refining(self) -> bool:
        """Whether some lines are still to be laid out anew for the view, a few at a time while it is idle."""
        return self._refining

    def _on_change(self, change: Change) -> None:
        if self._refining and not self._refine_timer.isActive():
            self._refine_timer.start()  # a gesture held it back
        curves = change.curves
        if change.kind == "saved" or curves.empty:
            return
        if not (curves.added or curves.removed or curves.order or curves.active or curves.index) and set(curves.changed) <= {
            change.drawing.active
        }:
            self._cache(True)  # only the active curve changed (a drag): the others are still, blitted
            return
        self._cache(False)
        self._sync(change.drawing)

    def _sync(self, drawing) -> None:
        """Draw the other visible curves of ``drawing``: new ones added, changed ones drawn anew, the rest kept."""
        pixel = self.view.pixel_size()
        if pixel is None:
            self._stale = True
            return
        view = self.view.view_rect()
        wanted = {entry.key: (i, entry) for i, entry in enumerate(drawing.curves) if i != drawing.active and entry.visible}
        old = self._drawn
        self._drawn = {}
        fresh = []
        for key, (i, entry) in wanted.items():
            drawn = old.get(key)
            if drawn is None:
                drawn = _Drawn(entry, self.layouts.new_sampler(entry.curve, view, pixel), i)
                fresh.append(False)
            elif drawn.entry.curve is not entry.curve:
                drawn.sampler.update(entry.curve)
                drawn.slot = -1  # drawn anew
                fresh.append(True)
            else:
                fresh.append(False)
            drawn.entry = entry
            self._drawn[key] = drawn
        slots_kept = [d.slot for d in self._drawn.values()] == list(range(len(self._drawn)))
        if not slots_kept or [d.index for d in self._drawn.values()] != [wanted[k][0] for k in self._drawn]:
            for drawn in self._drawn.values():
                drawn.index = wanted[drawn.entry.key][0]
            colours = [curve_colour(d.index) for d in self._drawn.values()]
            self.lines.set_pens([cosmetic_pen(c) for c in colours])
            self.polygons.set_pens([cosmetic_pen(lighter(c, 0.45)) for c in colours])
        drawn_list = list(self._drawn.values())
        self.layouts.set_samplers([d.sampler for d in drawn_list], fresh)
        changed = set(self.layouts.follow(view, pixel, [k for k, new in enumerate(fresh) if new]))
        for slot, drawn in enumerate(drawn_list):
            if drawn.slot != slot:
                drawn.slot = slot
                self._set_polygon(drawn)
                changed.add(slot)
        for slot in sorted(changed):
            self._set_line(drawn_list[slot])
        self._finish()
        self._plan_refinement(view, pixel)

    def _set_line(self, drawn: _Drawn) -> None:
        xy = drawn.sampler.xy
        self.lines.set_line(drawn.slot, xy[:, 0], xy[:, 1], drawn.sampler.connect)

    def _set_polygon(self, drawn: _Drawn) -> None:
        curve = drawn.sampler.curve
        p = np.vstack([curve.points, curve.points[:1]]) if curve.closed else curve.points
        self.polygons.set_line(drawn.slot, p[:, 0], p[:, 1])

    def _finish(self) -> None:
        self.lines.antialias = self.lines.point_count <= ANTIALIAS_LIMIT
        self.polygons.antialias = self.polygons.point_count <= ANTIALIAS_LIMIT // 4
        self.lines.finish()
        self.polygons.finish()

    def _cache(self, still: bool) -> None:
        """The lines drawn from their device cache while they are still (a drag of the active curve), else directly."""
        modes = QtWidgets.QGraphicsItem.CacheMode
        mode = modes.DeviceCoordinateCache if still else modes.NoCache
        for item in (self.lines, self.polygons):
            if item.cacheMode() != mode:
                item.setCacheMode(mode)

    def _view_changed(self, *args) -> None:
        self._cache(False)  # a cache would be rendered anew at every step of a pan or zoom
        pixel = self.view.pixel_size()
        if pixel is None:
            return
        if self._stale:
            self._stale = False
            self._sync(self.document.drawing)
            return
        view = self.view.view_rect()
        self._show(self.layouts.follow(view, pixel))
        self._plan_refinement(view, pixel)

    def _show(self, slots) -> None:
        if slots:
            drawn_list = list(self._drawn.values())
            for slot in slots:
                self._set_line(drawn_list[slot])
            self._finish()

    def _plan_refinement(self, view, pixel) -> None:
        self._refining = bool(len(self.layouts.due(view, pixel)))
        if self._refining:
            self._refine_timer.start()

    def _refine(self) -> None:
        """Lay out anew, for :data:`REFINE_MS` at most, the lines the view zoomed into or out of (the finest
        needed first); again at the next turn of the event loop while some are left. Not during a gesture."""
        pixel = self.view.pixel_size()
        if pixel is None or self._stale:
            self._refining = False
            return
        if self.document.in_gesture:
            return  # the next change of the document starts it again
        changed, left = self.layouts.refine(self.view.view_rect(), pixel, time.perf_counter() + REFINE_MS / 1000.0)
        self._show(changed)
        self._refining = left
        if left:
            self._refine_timer.start()

    # -- a click on another curve makes it active ---------------------------------------
    def curve_at(self, scene_pos) -> int | None:
        """The index of the other curve whose line is within :data:`PICK_PX` of ``scene_pos`` and nearer than the active
        curve's, or ``None``."""
        view_box = self.view.view_box
        if self.view.pixel_size() is None or not view_box.sceneBoundingRect().contains(scene_pos):
            return None
        if self.view.point_markers.marker_near(scene_pos) is not None:
            return None  # on a control point of the active curve
        p = view_box.mapSceneToView(scene_pos)
        q, scale = (float(p.x()), float(p.y())), view_box.viewPixelSize()
        sampler = self.view.sampler
        best, nearest = distance_px(sampler.xy, sampler.connect, q, scale), None
        drawn = list(self._drawn.values())
        if drawn:
            # all the other lines as one: a line's last sample joins nothing, so no leg runs from one line to the next
            xy = np.concatenate([d.sampler.xy for d in drawn])
            connect = np.concatenate([d.sampler.connect for d in drawn])
            owner = np.repeat(np.arange(len(drawn)), [d.sampler.sample_count for d in drawn])
            d, k = _nearest_point(xy, q, scale)
            leg_d, leg, _ = nearest_leg(xy, connect, q, scale)
            if leg_d < d:
                d, k = leg_d, leg
            if d < best:
                best, nearest = d, drawn[int(owner[k])].index
        return nearest if best <= PICK_PX else None

    def _clicked(self, ev) -> None:
        if ev.button() != LEFT or ev.double() or ev.modifiers() != QtCore.Qt.KeyboardModifier.NoModifier:
            return
        if self.document.in_gesture:
            return
        index = self.curve_at(ev.scenePos())
        if index is not None:
            try:
                self.document.activate_curve(index)
            except ValueError:
                pass  # the drawing changed under the click; nothing to make active
