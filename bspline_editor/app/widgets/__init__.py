"""Widgets and helpers that every part of the window shares: the number and spin boxes
(``boxes.py``, ``number_box.py``), menu actions (``menus.py``) and the user's settings
(``settings.py``). This package is below everything else in ``app/``: it imports
nothing of it."""
