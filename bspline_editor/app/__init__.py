"""The Qt editor, by concern:

* :mod:`.window` -- the main window, the side menu, the window's size and layout;
* :mod:`.plots` -- the two plot views (Figures 6.6 and 6.7) and their items;
* :mod:`.mathematics` -- the parameter cursor, the overlays and the matrix panel;
* :mod:`.edit` -- the Edit menu and the click gestures (select, insert, add, delete);
* :mod:`.through_points` -- the through-points mode (a curve interpolating data points);
* :mod:`.files` -- the File menu, image export, autosave and the offscreen render;
* :mod:`.drive` -- real mouse events on the plots, for tests, the benchmark and scripts.
"""

from .window.main_window import MainWindow

__all__ = ["MainWindow"]
