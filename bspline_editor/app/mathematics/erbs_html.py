"""A blending spline's blend at one parameter as Qt rich text (the numbers: :mod:`bspline_editor.core.erbs.blend_at`).

For ``t`` in ``[t_k, t_{k+1})`` the panel shows the page's degree-1 factor
``T_1 = [1 - w, w]`` with ``w = (t - t_k)/(t_{k+1} - t_k)`` beside the blending row
``[1 - B(w), B(w)]``, ``B(w) = int_0^w phi / int_0^1 phi`` with both integrals, the two
local curves' points ``c_{k-1}(t)``, ``c_k(t)`` (each in its colour of the curve plot) and
the blend ``(1 - B) c_{k-1}(t) + B c_k(t) = c(t)``, and for comparison the straight
``T_1`` blend of the same two points. Flat tables only, as in :mod:`.matrix_html`.
"""

from __future__ import annotations

from PySide6.QtGui import QColor

from ...colours import BASIS_COLOURS
from ...core.erbs.blend_at import ErbsBlendAt
from .matrix_html import POINT_SECTION
from .rich_text import EDGE, MINUS, MUTED, RULE, knot, num, sub

__all__ = ["erbs_blend_html", "local_curve_hex"]


def local_curve_hex(j: int) -> str:
    """The colour the curve plot draws local curve ``j`` in (the basis palette, round)."""
    return QColor(*BASIS_COLOURS[j % len(BASIS_COLOURS)]).name()


def _c(index: str, colour: str) -> str:
    return f'<span style="color:{colour}">{sub("c", index)}</span>(<i>t</i>)'


def _row(name: str, values, decimals: int, bold: bool = False) -> str:
    """``name = [ a  b ]`` as cells of one flat table row, the bracket drawn by the cell borders."""
    weight = "font-weight:bold;" if bold else ""
    cells = "".join(f'<td align="right" style="padding:1px 6px;{weight}">{num(v, decimals)}</td>' for v in values)
    bracket = f"border-top:{EDGE};border-bottom:{EDGE};"
    return (
        f'<td align="right" style="padding-right:4px">{name} =</td>'
        f'<td width="3" style="border-left:{EDGE};{bracket}"></td>{cells}'
        f'<td width="3" style="border-right:{EDGE};{bracket}"></td>'
    )


def _xy(p, decimals: int, bold: bool = False) -> str:
    b, e = ("<b>", "</b>") if bold else ("", "")
    return f'<td align="right">{b}({num(p[0], decimals)},{e}</td><td align="right">{b}{num(p[1], decimals)}){e}</td>'


def erbs_blend_html(at: ErbsBlendAt, decimals: int = 4) -> str:
    """The panel's rich text for the blend ``at`` (one pass, no widgets); :data:`.matrix_html.POINT_SECTION`
    cuts it into the factor and the point, as for a B-spline."""
    k = at.knot_index
    a, b = at.span
    left, right = at.local_indices
    cl, cr = local_curve_hex(left), local_curve_hex(right)
    name_l, name_r = _c(f"k{MINUS}1", cl), _c("k", cr)
    p = at.parameters
    out: list[str] = []
    add = out.append
    add(
        f'<p style="margin:0 0 4px 0"><span style="font-size:large"><i>t</i> = <b>{num(at.t, decimals)}</b></span>'
        f"&nbsp;&nbsp; in span <i>k</i> = <b>{k}</b>: &nbsp;{sub('t', k)} = {knot(a)} &le; <i>t</i> "
        f"{'&le;' if at.t >= b else '&lt;'} {sub('t', k + 1)} = {knot(b)}"
        f"&nbsp;&nbsp; (blending spline{', closed' if at.closed else ''}; local curves "
        f'<span style="color:{cl}">{left}</span> and <span style="color:{cr}">{right}</span>)</p>'
    )
    add(
        f'<p style="margin:2px 0 2px 0"><i>c</i>(<i>t</i>) = (1 {MINUS} <i>B</i>(<i>&omega;</i>)) {name_l} + '
        f"<i>B</i>(<i>&omega;</i>) {name_r}"
        f'<span style="color:{MUTED}"> &nbsp;&nbsp; the page\'s {sub("T", 1)} = [1 {MINUS} <i>w</i>, <i>w</i>] '
        f"with <i>w</i> replaced by <i>B</i>(<i>w</i>) and its two points by two local curves</span></p>"
    )
    # -- w and B(w) --------------------------------------------------------
    add(
        f'<p style="margin:10px 0 2px 0"><i>&omega;</i> = (<i>t</i> {MINUS} {sub("t", "k")}) / '
        f"({sub('t', 'k+1')} {MINUS} {sub('t', 'k')}) = ({knot(at.t)} {MINUS} {knot(a)}) / ({knot(b)} {MINUS} {knot(a)}) "
        f"= <b>{num(at.omega, decimals)}</b></p>"
    )
    digits = max(decimals, 6)
    add(
        f'<p style="margin:2px 0 2px 0"><i>B</i>(<i>&omega;</i>) = &int;<sub>0</sub><sup><i>&omega;</i></sup> '
        f"<i>&phi;</i> / &int;<sub>0</sub><sup>1</sup> <i>&phi;</i> = {num(at.integral, digits)} / "
        f"{num(at.total, digits)} = <b>{num(at.basis, decimals)}</b></p>"
        f'<p style="margin:0 0 2px 0; color:{MUTED}"><i>&phi;</i>(<i>s</i>) = exp({MINUS}<i>&beta;</i> '
        f"|<i>s</i> {MINUS} <i>&lambda;</i>|<sup><i>&alpha;</i>(1+<i>&gamma;</i>)</sup> / "
        f"(<i>s</i> (1 {MINUS} <i>s</i>)<sup><i>&gamma;</i></sup>)<sup><i>&alpha;</i></sup>), &nbsp; "
        f"<i>&alpha;</i> = {knot(p['alpha'])}, <i>&beta;</i> = {knot(p['beta'])}, "
        f"<i>&gamma;</i> = {knot(p['gamma'])}, <i>&lambda;</i> = {knot(p['lam'])}</p>"
    )
    # -- T1 beside the blending row ----------------------------------------
    add('<table cellspacing="0" cellpadding="1" style="margin:6px 0 3px 8px"><tr>')
    add(_row(f"{sub('T', 1)}(<i>&omega;</i>)", at.linear_weights, decimals))
    add('<td style="padding:0 10px"></td>')
    add(_row("[1 &minus; <i>B</i>, <i>B</i>]", at.blend_weights, decimals, bold=True))
    add(f'<td style="padding-left:6px; color:{MUTED}">&times; [&thinsp;{name_l}, {name_r}&thinsp;]<sup>T</sup></td>')
    add("</tr></table>")
    # -- the two local points and the blend ----------------------------------
    add(POINT_SECTION)
    add('<p style="margin:10px 0 2px 0"><b>Point</b> &nbsp; the two local curves at <i>t</i> and their blend</p>')
    rule = f"border-top:1px solid {RULE};"
    wl, wr = at.blend_weights
    add('<table cellspacing="0" cellpadding="2" style="margin-left:8px">')
    for weight, name, colour, point in ((wl, name_l, cl, at.left_point), (wr, name_r, cr, at.right_point)):
        add(
            f'<tr><td><span style="color:{colour}">&#9632;</span></td>'
            f'<td align="right" style="color:{colour}"><b>{num(weight, decimals)}</b></td>'
            f'<td align="right" style="padding-left:8px">&times;&nbsp;{name}&nbsp;=</td>{_xy(point, decimals)}</tr>'
        )
    add(
        f'<tr><td></td><td align="right" style="{rule}">{num(wl + wr, decimals)}</td>'
        f'<td align="right" style="padding-left:8px; {rule}"><b><i>c</i>(<i>t</i>) =</b></td>'
        f'{_xy(at.point, decimals, bold=True).replace("<td ", f"<td style={chr(34)}{rule}{chr(34)} ")}</tr>'
    )
    add(
        f'<tr style="color:{MUTED}"><td></td><td></td><td align="right" style="padding-left:8px">'
        f"with {sub('T', 1)}: (1 {MINUS} <i>&omega;</i>) {sub('c', f'k{MINUS}1')} + <i>&omega;</i> {sub('c', 'k')} =</td>"
        f"{_xy(at.linear_point, decimals)}</tr>"
    )
    add("</table>")
    return "".join(out)
