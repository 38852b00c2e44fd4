"""The editor's main window: the basis plot above the curve plot, the side menu
on the right, the matrix form at t in a dock below, and the menus. One
:class:`Document` feeds every view; each part subscribes to it and redraws from
the change it is handed. This module only puts the parts together, handing each
what it uses (the document, its views, the status bar, the selection, menus), never the window."""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets

from ... import examples
from ...core import Curve
from ...document import Document
from ..curves import CurveCycling, CurvesDock
from ..edit.click_gestures import EditGestures
from ..edit.deviation_view import DeviationView
from ..edit.edit_actions import EditActions
from ..edit.join_actions import JoinActions
from ..edit.erbs_actions import ErbsActions
from ..edit.erbs_parameters import ErbsParameters
from ..edit.offset_action import OffsetAction
from ..edit.weights import WeightTools
from ..files.examples_menu import ExamplesMenu
from ..files.figure_export import FigureExports
from ..files.machine_export import MachineExports
from ..files.file_actions import FileActions
from ..mathematics.controls import MathControls
from ..mathematics.layer import MathLayer
from ..mathematics.panel import MathPanel
from ..plots.basis_view import BasisView
from ..plots.curve_grab import CurveGrab
from ..plots.curvature_graph import CurvatureGraph
from ..plots.curve_view import CurveView
from ..plots.join_labels import JoinLabels
from ..plots.erbs_basis_view import ErbsBasisView
from ..plots.erbs_bspline_overlay import ErbsBsplineOverlay
from ..plots.erbs_view import ErbsView
from ..plots.other_curves import OtherCurves
from ..table import TableDock
from ..through_points import ThroughPointsMode
from .background_group import BackgroundGroup
from .escape import EscapeCancels
from .joins_group import JoinsGroup
from .length_readout import LengthReadout
from .side_menu import SideMenu
from .snap_group import SnapControls
from ..widgets.settings import default_settings
from .window_state import WindowState

__all__ = ["MainWindow"]


class MainWindow(QtWidgets.QMainWindow):
    """The B-spline editor window on ``curve`` (the page's Figure 6.7 curve by default).

    Attributes for tests, scripts and extensions: ``document``, ``curve``,
    ``basis_view`` / ``curve_view`` (the plot views, with ``plot_widget`` and
    ``add_item``), ``basis_plot`` / ``curve_plot`` (the two ``PlotWidget``),
    ``side_menu`` (dock with ``add_group``), ``through_points`` (the
    through-points mode, its group in the side menu), ``file_menu``, ``edit_menu``,
    ``view_menu``; ``math`` (parameter cursor, highlighting, derivatives,
    curvature comb: :class:`MathLayer`) and ``math_panel`` (the matrix form at
    t, in the ``math_dock``; its toggles are ``math_controls``);
    ``file_actions``, ``edit_actions`` and ``edit_gestures`` (File / Edit menus
    and click gestures, each with overridable dialog hooks); ``examples_menu``
    (File > Examples); ``figure_exports`` (File > Export > TikZ, Construction frames); ``machine_exports`` (File > Export > For the machine);
    ``weights`` (the points' weights: :class:`WeightTools`); ``length_readout`` (the status bar's
    length to the point under the mouse);
    ``table_dock`` (the points and knots tables, hidden at first);
    ``snap_controls`` (View > Snap to grid, the grid and the snapping group of
    the side menu); ``background_group`` (the tracing image and its group in
    the side menu); ``curves_dock`` (the drawing's curves, ``curvesList``), ``other_curves``
    (the lines of the curves but the active one, View > Show all control polygons), ``curve_grab``
    (dragging the active curve's line moves the whole curve) and
    ``curve_cycling`` (Tab / Shift+Tab on the plots); ``join_actions`` (Edit ▸ Join…, Blend…, Merge with…,
    Split at cursor, Split at…, with their dialog hooks and the picks on the curve plot); ``curvature_graph`` (the active curve's κ(t) in the
    basis plot's place) and ``join_labels`` (G0..G3 at the joins), their toggles in the side menu's Joins group;
    ``deviation_view`` (Edit > Deviation from...);
    ``erbs_actions`` (Edit ▸ Make blending spline
    and Make B-spline), ``erbs_parameters`` (α, β, γ, λ in the side menu), ``erbs_view`` and
    ``erbs_basis_view`` (a blending spline's blend, local curves and basis in the two plots), ``erbs_overlay``
    (the B-spline basis of its knots, dashed, for comparison); ``settings`` and
    ``window_state`` (the window's geometry and docks, restored at start).
    """

    def __init__(self, curve: Curve | None = None, parent=None, settings: QtCore.QSettings | None = None):
        super().__init__(parent)
        self.setWindowTitle("B-spline editor")
        self.settings = settings if settings is not None else default_settings()
        self.document = Document(curve if curve is not None else examples.figure_6_7())
        self.basis_view = BasisView(self.document, self)
        self.curve_view = CurveView(self.document, self)
        self.other_curves = OtherCurves(self.document, self.curve_view, self)  # the drawing's other curves' lines
        self.join_labels = JoinLabels(self.document, self.curve_view, self)  # G0..G3 at every join of two curves
        self.curve_grab = CurveGrab(self.document, self.curve_view, self)  # a drag of the active curve's line moves it
        self.erbs_view = ErbsView(self.document, self.curve_view, self, self.statusBar())  # a blending spline: the blend,
        self.erbs_basis_view = ErbsBasisView(self.document, self.basis_view, self, self.statusBar())  # local curves, B_k(t)

        splitter = QtWidgets.QSplitter(QtCore.Qt.Orientation.Vertical)
        splitter.setObjectName("plotSplitter")
        self.curvature_graph = CurvatureGraph(self.document, self.basis_plot, self)  # κ(t) in the basis plot's place
        splitter.addWidget(self.curvature_graph.stack)
        splitter.addWidget(self.curve_plot)
        splitter.setStretchFactor(0, 2)
        splitter.setStretchFactor(1, 3)
        self.splitter = splitter
        self.setCentralWidget(splitter)
        self.side_menu = SideMenu(self.document, self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.RightDockWidgetArea, self.side_menu)
        status = self.statusBar()  # where the parts say their messages
        self.through_points = ThroughPointsMode(self.document, self.curve_view, self.basis_view, status, self)
        self.side_menu.add_group(self.through_points.panel)
        # the page's matrix form at the parameter cursor, with the overlays that go with it
        self.math_panel = MathPanel(columns=2)
        self.math_dock = QtWidgets.QDockWidget("Matrix form at t", self)
        self.math_dock.setObjectName("mathDock")
        self.math_dock.setWidget(self.math_panel)
        self.setCorner(QtCore.Qt.Corner.BottomRightCorner, QtCore.Qt.DockWidgetArea.RightDockWidgetArea)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.BottomDockWidgetArea, self.math_dock)
        self.math = MathLayer(
            self.document, self.basis_plot, self.curve_plot, self.math_panel, points_item=self.curve_view.point_markers
        )
        self.math_controls = MathControls(self.math)
        self.side_menu.add_group(self.math_controls)
        self.side_menu.add_group(JoinsGroup(self.curvature_graph.toggle, self.join_labels.toggle))
        lo, hi = self.document.curve.domain
        self.math.set_t(lo + 0.2875 * (hi - lo))  # inside a span, where every weight is a real fraction
        # the status bar's length from the start to the point under the mouse or to the cursor's t
        self.length_readout = LengthReadout(self.document, self.curve_view, self.math.cursor, self.side_menu, status, self)

        bar = self.menuBar()
        self.file_menu = bar.addMenu("&File")
        self.edit_menu = bar.addMenu("&Edit")
        self.view_menu = bar.addMenu("&View")
        fit = self.view_menu.addAction("Fit curve", self.curve_view.fit)
        fit.setShortcut("Ctrl+0")
        self.view_menu.addAction("Fit basis functions", self.basis_view.show_domain)
        self.view_menu.addSeparator()
        self.view_menu.addAction(self.side_menu.toggleViewAction())
        self.view_menu.addAction(self.math_dock.toggleViewAction())
        cancel = QtGui.QShortcut(QtGui.QKeySequence(QtCore.Qt.Key.Key_Escape), self)
        cancel.activated.connect(self.cancel_drag)
        self.escape_cancels = EscapeCancels(self, self.cancel_drag)  # also where a focused editor claims Esc
        # click gestures on the plots and the selection (the curve plot's go to the data points in the mode)
        self.edit_gestures = EditGestures(self.document, self.basis_view, self.curve_view, status, self.through_points, self)
        self.edit_gestures.knotInserted.connect(self.math.show_corner_cutting)  # the old polygon, dashed
        # the tracing image under the curve plot and its placement; the File and Edit menus
        self.background_group = BackgroundGroup(self.document, self.curve_view, status)
        self.file_actions = FileActions(
            self.document, self, self.file_menu, status_bar=status, basis_view=self.basis_view, curve_view=self.curve_view,
            background=self.background_group, view_menu=self.view_menu, through_points=self.through_points, settings=self.settings,
        )  # fmt: skip
        self.background_group.choose_button.clicked.connect(lambda: self.file_actions.background_image())
        self.edit_actions = EditActions(self.document, self.edit_gestures, self.edit_menu, self)
        self.examples_menu = ExamplesMenu(self.file_actions, self.file_menu)  # File > Examples
        # File > Export > TikZ and Construction frames, at the parameter cursor's t
        self.figure_exports = FigureExports(self.file_actions, lambda: self.math.t)
        self.file_actions.export_menu.addSeparator()
        self.figure_exports.add_to(self.file_actions.export_menu, self)
        self.machine_exports = MachineExports(self.file_actions)  # File > Export > For the machine
        self.file_actions.export_menu.addSeparator()
        self.machine_exports.add_to(self.file_actions.export_menu, self)
        # the weights: the side menu's group, Alt + wheel, the labels, the basis kind (R or b)
        self.weights = WeightTools(self.document, self.curve_view, self.basis_view, self.math, self.edit_gestures, self)
        self.side_menu.add_group(self.weights.controls)
        # the points and knots tables (hidden at first; View shows them), sharing the selection
        self.table_dock = TableDock(self.document, self.edit_gestures, status, self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.LeftDockWidgetArea, self.table_dock)
        self.table_dock.hide()
        self.view_menu.addAction(self.table_dock.toggleViewAction())
        # snapping of the drags (View > Snap to grid) and its spacing and step in the side menu
        self.snap_controls = SnapControls(self.curve_view, self.basis_view, self.settings)
        self.side_menu.add_group(self.snap_controls)
        self.view_menu.addSeparator()
        self.view_menu.addAction(self.snap_controls.action)
        self.view_menu.addAction(self.other_curves.polygons_action)
        self.side_menu.add_group(self.background_group)  # (last in the side menu)
        # the drawing's curves: the Curves dock, Edit > New curve / Duplicate curve, Tab on the plots
        self.curves_dock = CurvesDock(self.document, status, self.curve_view.view_rect, self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.LeftDockWidgetArea, self.curves_dock)
        self.curves_dock.hide()  # (until the drawing has a second curve, or View shows it)
        self.view_menu.insertAction(self.table_dock.toggleViewAction(), self.curves_dock.toggleViewAction())
        self.edit_menu.addSeparator()
        self.edit_menu.addAction("New curve", self.curves_dock.new_curve).setObjectName("newCurveAction")
        self.edit_menu.addAction("Duplicate curve", self.curves_dock.duplicate_curve).setObjectName("duplicateCurveAction")
        # Edit > Join…, Blend…, Merge with…, Split at cursor (at the parameter cursor's t), Split at… (a click)
        self.join_actions = JoinActions(self.document, self.edit_menu, self, status, lambda: self.math.t, self.curve_view)
        self.deviation_view = DeviationView(self.document, self.curve_view, self.edit_menu, status, self)  # Edit > Deviation from...
        self.edit_menu.addSeparator()  # Edit > Make blending spline / Make B-spline; α β γ λ in the side menu
        self.erbs_actions = ErbsActions(self.document, self.edit_menu, status, self)
        self.erbs_parameters = ErbsParameters(self.document, status)
        self.erbs_overlay = ErbsBsplineOverlay(self.document, self.basis_view, self)  # the B-spline basis, dashed
        self.erbs_parameters.layout().addRow(self.erbs_overlay.controls)
        self.side_menu.add_group(self.erbs_parameters)
        self.offset_action = OffsetAction(self.document, self.edit_menu, status, self)  # Edit > Offset...
        self.curve_cycling = CurveCycling(self.document, (self.basis_plot, self.curve_plot), self)
        self.window_state = WindowState(self, self.settings)
        if not self.window_state.restore():
            self.resizeDocks([self.math_dock], [max(160, int(0.3 * self.height()))], QtCore.Qt.Orientation.Vertical)

    def cancel_drag(self) -> bool:
        """Esc: abandon the drag in progress (the curve goes back to where it started), or the pick on the plot
        of Join… / Blend… / Split at… (:meth:`JoinActions.cancel_pick`); True if there was one."""
        join_actions = getattr(self, "join_actions", None)
        if join_actions is not None and join_actions.cancel_pick():
            return True
        gesture = self.document.gesture
        if gesture is None:
            return False
        gesture.cancel()
        return True

    @property
    def curve(self) -> Curve:
        """The curve being edited (``document.curve``)."""
        return self.document.curve

    @property
    def basis_plot(self):
        return self.basis_view.plot_widget

    @property
    def curve_plot(self):
        return self.curve_view.plot_widget

    def closeEvent(self, event):
        """Closing asks about unsaved changes (see :meth:`FileActions.handle_close`), then keeps the layout."""
        self.file_actions.handle_close(event)
        if event.isAccepted():
            self.join_actions.cancel_pick()  # an open Join… dialog goes with the window
            self.window_state.save()
