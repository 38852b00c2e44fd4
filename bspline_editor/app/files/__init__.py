"""Files: the File menu, image export, autosave and recovery, and the offscreen render."""
