"""The geometric constructions behind the page's matrix form, in one place: an overview and the names.

Each construction has its own module: :mod:`.de_boor` (de Boor's algorithm and
its construction data), :mod:`.blossom` (blossoms and their labels),
:mod:`.bezier` (the Bézier pieces of all spans), :mod:`.corner_cutting` (knot
insertion as corner cutting), sharing the checks and homogeneous coordinates
of :mod:`.homogeneous`. This module gathers their names; ``bspline_editor.core``
exports them too.

The page writes a degree-``d`` curve on the span ``t_i <= t < t_{i+1}`` as

    c(t) = T_1(t) T_2(t) ... T_d(t) [c_{i-d} .. c_i]^T,

``T_k`` the ``k x (k+1)`` matrix with rows ``[1 - w_{k,j}(t), w_{k,j}(t)]``,
``j = i-k+1 .. i``, ``w_{k,j}(t) = (t - t_j) / (t_{j+k} - t_j)``. Multiplied from the
left the product gives the basis values (Algorithm 3, :mod:`.basis`). Multiplied
from the right it is **de Boor's algorithm** (de Boor 1972, *On calculating with
B-splines*, J. Approx. Theory 6; Piegl & Tiller, *The NURBS Book*, A5.2
CurvePntByCornerCut): ``T_d [c]`` is ``d`` points on the legs of the control
polygon, ``T_{d-1} T_d [c]`` ``d - 1`` points on the legs between those, down to
the one point ``C(t)``. Level ``k`` point ``j`` (``j = i-d+k .. i``) is

    P_j^[k] = (1 - a) P_{j-1}^[k-1] + a P_j^[k-1],   a = w_{d-k+1,j}(t) = (t - t_j) / (t_{j+d+1-k} - t_j).

**Blossoms** (Ramshaw 1987/1989, *Blossoming: a connect-the-dots approach to
splines*; *Blossoms are polar forms*, CAGD 6): the polynomial piece of span ``i``
has a unique symmetric, multi-affine polar form ``f_i(u_1, .., u_d)`` with
``f_i(t, .., t) = C(t)``. It is de Boor's recursion with a different argument at
every level, and it labels the whole construction: ``c_j = f_i(t_{j+1}, .., t_{j+d})``
for ``j = i-d .. i``, and ``P_j^[k] = f_i(t_{j+1}, .., t_{j+d-k}, t, .., t)`` with
``t`` repeated ``k`` times.

From blossoms follow the **Bézier form** of every span, ``b_r = f_i(a^{d-r}, b^r)``
on ``[a, b] = [t_i, t_{i+1}]`` (the result of Piegl & Tiller A5.6 DecomposeCurve,
§5.3, computed here for all spans at once), and **knot insertion** as corner
cutting (Boehm 1980, *Inserting new knots into B-spline curves*, CAD 12; Piegl &
Tiller A5.1): inserting ``t`` into span ``k`` puts ``d`` new points
``q_j = (1 - a_j) c_{j-1} + a_j c_j`` on the legs of the old polygon,
``a_j = (t - t_j) / (t_{j+d} - t_j)``, ``j = k-d+1 .. k``.

**Rational curves.** Every recursion runs on homogeneous points ``(w x, w y, w)``
and each returned point is projected. Weights come from ``curve.weights`` when
the curve has them (``None`` or all ones: the plain B-spline path), or from the
``weights=`` keyword, ``(n,)`` positive numbers, wrapped like the points on a
closed curve.

Conventions are the core's: the span of ``t`` is the ``i`` with
``t_i <= t < t_{i+1}`` (the right end of the domain in the last non-empty span);
a closed curve reduces ``t`` modulo its period. Pure numpy; bad input raises
``ValueError`` naming the problem and the value.
"""

from __future__ import annotations

from .bezier import BezierPieces, bezier_pieces, bezier_segments
from .blossom import BlossomLabels, blossom, blossom_arguments, format_blossom
from .corner_cutting import CornerCutting, corner_cutting
from .de_boor import DeBoorConstruction, de_boor, de_boor_construction

__all__ = [
    "de_boor",
    "de_boor_construction",
    "DeBoorConstruction",
    "blossom",
    "blossom_arguments",
    "BlossomLabels",
    "format_blossom",
    "bezier_pieces",
    "BezierPieces",
    "bezier_segments",
    "corner_cutting",
    "CornerCutting",
]
