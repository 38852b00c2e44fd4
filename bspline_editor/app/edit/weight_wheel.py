"""Alt + mouse wheel over a control point scales its weight: ``STEP_FACTOR`` (x1.1) a notch away from the user,
/1.1 a notch towards; the plain wheel (or Alt + wheel off the points) still zooms.

The wheel events of the curve plot's viewport pass through :class:`WeightWheel`
first (an event filter): with Alt held over a control point they become steps of
its weight (:class:`.weight_steps.WeightSteps`: the notches of one turn are one
undo step, live; moving the mouse off the point or out of the plot ends the
turn). A fine-grained wheel (a touchpad, 1/8 notch an event) scales by the
matching fraction of a step. Control points that cannot be dragged (the
through-points mode: the curve interpolates its data) take no weight either.
Some platforms turn Alt + wheel into a horizontal wheel; that delta counts the
same.
"""

from __future__ import annotations

from PySide6 import QtCore

from .weight_steps import WeightSteps

__all__ = ["WeightWheel", "NOTCH"]

#: The angle delta of one wheel notch (Qt's unit: eighths of a degree, 15 degrees a notch).
NOTCH = 120.0
_ALT = QtCore.Qt.KeyboardModifier.AltModifier
_E = QtCore.QEvent.Type


class WeightWheel(QtCore.QObject):
    """Alt + wheel over a control point of ``curve_view`` (a :class:`CurveView`) steps its weight through ``steps``.

    ``turned(index)`` is emitted when the wheel turned over point ``index`` (the window selects it).
    """

    turned = QtCore.Signal(int)

    def __init__(self, curve_view, steps: WeightSteps, parent=None):
        super().__init__(parent)
        self.curve_view = curve_view
        self.steps = steps
        self.viewport = curve_view.plot_widget.viewport()
        self.viewport.installEventFilter(self)

    def _point_under(self, position) -> int | None:
        plot = self.curve_view.plot_widget
        scene = plot.mapToScene(QtCore.QPoint(round(position.x()), round(position.y())))
        if not self.curve_view.view_box.sceneBoundingRect().contains(scene):
            return None
        return self.curve_view.point_markers.marker_near(scene)

    def _own_run(self) -> bool:
        return self.steps.running and self.steps.source is self

    def eventFilter(self, watched, event) -> bool:
        kind = event.type()
        if kind == _E.Wheel and event.modifiers() & _ALT:
            index = self._point_under(event.position())
            if index is None or not self.curve_view.point_markers.draggable:
                # off the points, or they are fixed (the through-points mode):
                # the view zooms as usual
                return False
            delta = event.angleDelta()
            amount = delta.y() or delta.x()  # Alt turns the wheel horizontal on some platforms
            if amount:
                self.turned.emit(index)
                self.steps.scale(index, amount / NOTCH, self)  # any key or button press ends the turn
            event.accept()
            return True
        if kind == _E.MouseMove and self._own_run():
            if self._point_under(event.position()) != self.steps.change.index:
                self.steps.finish()  # the mouse left the point: the turn is over
        elif kind == _E.Leave and self._own_run():
            self.steps.finish()
        return False
