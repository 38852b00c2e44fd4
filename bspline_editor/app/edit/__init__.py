"""Editing from menus and clicks: the Edit menu and the click gestures on the plots."""
