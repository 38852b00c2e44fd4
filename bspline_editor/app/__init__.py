"""The Qt editor: the main window with its two linked plots and the side menu."""

from .main_window import MainWindow

__all__ = ["MainWindow"]
