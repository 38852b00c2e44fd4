"""The mathematics shown on the plots: the parameter cursor, C(t) and its derivatives, the
curvature comb, the linked highlight, the basis derivatives, and the matrix panel with its toggles."""
