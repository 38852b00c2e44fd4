"""The main window, the side menu and the window's size and dock layout."""
