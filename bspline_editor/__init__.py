"""bspline-editor: an interactive B-spline editor built from the book's Algorithm 3."""

__version__ = "0.1.0"
