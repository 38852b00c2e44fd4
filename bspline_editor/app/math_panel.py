"""The page's matrix form at one parameter, as readable mathematics.

For ``t`` in the span ``t_i <= t < t_{i+1}`` the page writes the curve as

    c(t) = T_1(t) T_2(t) ... T_d(t) [c_{i-d} .. c_i]^T,

``T_k`` the ``k x (k+1)`` matrix with rows ``[1 - w_{k,j}(t), w_{k,j}(t)]``,
``j = i-k+1 .. i`` and ``w_{k,j}(t) = (t - t_j) / (t_{j+k} - t_j)``. The panel
shows every number of that formula: the span, the weights with the knots
substituted, each matrix next to the running product ``T_1 ... T_k`` (the row
Algorithm 3 holds after step ``k``: the degree-``k`` basis values), the final
row ``b_{d,i-d}(t) .. b_{d,i}(t)`` with its sum 1, the control points it
multiplies and the point ``C(t)``.

:func:`matrix_form_at` computes the numbers (no Qt); :func:`matrix_form_html`
renders them in one pass as Qt rich text; :class:`MathPanel` shows that text
and keeps the numbers for tests and callers.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QHBoxLayout, QTextBrowser, QWidget

from ..core.curve import Curve
from ..core.matrix_form import MatrixForm, matrix_form_at
from .palette import BASIS_COLOURS

__all__ = ["DEFAULT_PALETTE", "MathPanel", "MatrixForm", "default_colour", "matrix_form_at", "matrix_form_html"]

#: The colours of basis functions ``b_{d,0}, b_{d,1}, ...``, repeated cyclically: the editor's palette.
DEFAULT_PALETTE = tuple(QColor(*rgb).name() for rgb in BASIS_COLOURS)


def default_colour(index: int) -> str:
    """The colour of basis function ``index`` in :data:`DEFAULT_PALETTE`."""
    return DEFAULT_PALETTE[index % len(DEFAULT_PALETTE)]


ColourOf = Callable[[int], "QColor | str"]


# -- rich text ---------------------------------------------------------------

_MINUS = "\u2212"
_INK = "#222222"
_MUTED = "#8a8a8a"
_RULE = "#444444"


def _num(value: float, decimals: int) -> str:
    """A fixed-width number with a typographic minus (so columns do not jump as t moves)."""
    text = f"{value:.{decimals}f}"
    if text.startswith("-"):
        text = _MINUS + text[1:] if float(text) != 0.0 else text[1:]
    return text


def _knot(value: float) -> str:
    """A knot value, short: ``2`` rather than ``2.0000``."""
    text = f"{value:.4f}".rstrip("0").rstrip(".")
    if text in ("-0", ""):
        text = "0"
    return text.replace("-", _MINUS)


def _sub(name: str, index) -> str:
    return f"<i>{name}</i><sub>{index}</sub>"


def _index(offset: int, name: str = "i") -> str:
    """``i``, ``i-1``, ``i+2`` with the typographic minus."""
    if offset == 0:
        return name
    return f"{name}{_MINUS if offset < 0 else '+'}{abs(offset)}"


def _colour_hex(colour) -> str:
    if isinstance(colour, QColor):
        return colour.name()
    return QColor(colour).name()


_EDGE = f"1px solid {_RULE}"


def _caps(r: int, rows: int) -> str:
    """The short top/bottom strokes that turn a cell border into a bracket."""
    return (f"border-top:{_EDGE};" if r == 0 else "") + (f"border-bottom:{_EDGE};" if r == rows - 1 else "")


def _matrix_row_table(form: MatrixForm, k: int, colours: list[str], decimals: int) -> str:
    """``T_k(t) = [..]   T_1 ... T_k = [..]  [b_{k,i-k} .. b_{k,i}]`` as one flat table.

    One top-level table per ``k`` (no nesting): Qt lays out nested tables
    several times slower, and the panel must follow the mouse.
    """
    d, i = form.degree, form.span_index
    T, prod = form.factors[k - 1], form.products[k - 1]
    last = k == d
    zero = f'<span style="color:{_MUTED}">0</span>'
    label = f"{_sub('T', 1)}" if k == 1 else f"{_sub('T', 1)}&#8943;{_sub('T', k)}"
    value_style = "font-weight:bold;" if last else ""
    names = " ".join(
        f'<span style="color:{colours[m + d - k]}">{_sub("b", f"{k},{i - k + m}")}</span>'
        if last
        else _sub("b", f"{k},{i - k + m}")
        for m in range(k + 1)
    )
    mid = (k - 1) // 2  # the product row sits level with the middle row of T_k
    out = ['<table cellspacing="0" cellpadding="1" style="margin:3px 0 3px 8px">']
    for r in range(k):
        caps = _caps(r, k)
        out.append("<tr>")
        if r == 0:
            out.append(
                f'<td rowspan="{k}" width="64" valign="middle" align="right" style="padding-right:4px">'
                f"{_sub('T', k)}(<i>t</i>) =</td>"
            )
        out.append(f'<td width="3" style="border-left:{_EDGE};{caps}"></td>')
        for c in range(k + 1):
            entry = _num(T[r, c], decimals) if c in (r, r + 1) else zero
            out.append(f'<td align="right" style="padding:1px 5px">{entry}</td>')
        out.append(f'<td width="3" style="border-right:{_EDGE};{caps}"></td>')
        if r == mid:
            out.append(
                f'<td align="right" style="padding:0 4px 0 16px; color:{_INK if last else _MUTED}">{label} =</td>'
                f'<td width="3" style="border-left:{_EDGE};{_caps(0, 1)}"></td>'
            )
            for m, v in enumerate(prod):
                colour = f"color:{colours[m + d - k]};" if last else ""
                out.append(f'<td align="right" style="padding:1px 5px;{value_style}{colour}">{_num(v, decimals)}</td>')
            out.append(
                f'<td width="3" style="border-right:{_EDGE};{_caps(0, 1)}"></td>'
                f'<td style="padding-left:6px; color:{_MUTED}">= [&thinsp;{names}&thinsp;]</td>'
            )
        out.append("</tr>")
    out.append("</table>")
    return "".join(out)


#: Up to this degree every weight is shown with its knots substituted; above it only ``T_1, T_2``'s.
FULL_SUBSTITUTION_DEGREE = 3


#: Where the panel's text may be cut into two columns: the matrices | the point.
POINT_SECTION = "<!-- point -->"


def matrix_form_html(form: MatrixForm, colour_of: ColourOf = default_colour, decimals: int = 4) -> str:
    """The panel's rich text for ``form``, built in one pass (no widgets)."""
    d, i = form.degree, form.span_index
    colours = [_colour_hex(colour_of(int(j))) for j in form.basis_indices]
    out: list[str] = []
    add = out.append
    tt = _num(form.t, decimals)

    # -- where t is -------------------------------------------------------
    add(
        f'<p style="margin:0 0 4px 0"><span style="font-size:large"><i>t</i> = <b>{tt}</b></span>'
        f"&nbsp;&nbsp; in span <i>i</i> = <b>{i}</b>: &nbsp;{_sub('t', i)} = {_knot(form.span[0])} &le; <i>t</i> "
        f"{'&le;' if form.t >= form.span[1] else '&lt;'} {_sub('t', i + 1)} = {_knot(form.span[1])}"
        f"&nbsp;&nbsp; (degree <i>d</i> = {d}{', closed' if form.closed else ''})</p>"
    )

    # -- the page's formula with this span's indices ------------------------
    mats = " ".join(f"{_sub('T', k)}(<i>t</i>)" for k in range(1, d + 1))
    cs = " ".join(_sub("c", int(j)) for j in form.basis_indices)
    add(
        f'<p style="margin:2px 0 2px 0"><i>c</i>(<i>t</i>) = {mats} [&thinsp;{cs}&thinsp;]<sup>T</sup>'
        f'<span style="color:{_MUTED}"> &nbsp;&nbsp; the page: <i>c</i>(<i>t</i>) = {_sub("T", 1)}(<i>t</i>) &#8943; '
        f"{_sub('T', 'd')}(<i>t</i>) [&thinsp;{_sub('c', _index(-d))} &hellip; {_sub('c', 'i')}&thinsp;]<sup>T</sup>"
        f" for <i>t</i> in [{_sub('t', 'i')}, {_sub('t', 'i+1')})</span></p>"
    )

    # -- the weights, knots substituted --------------------------------------
    add(
        f'<p style="margin:10px 0 2px 0"><b>Weights</b> &nbsp; {_sub("w", "k,j")}(<i>t</i>) = '
        f"(<i>t</i> {_MINUS} {_sub('t', 'j')}) / ({_sub('t', 'j+k')} {_MINUS} {_sub('t', 'j')})"
        f'<span style="color:{_MUTED}"> &nbsp; (0/0 = 0)</span></p>'
    )
    # one row per k, one column per j: the triangle of the page's matrices
    full = d <= FULL_SUBSTITUTION_DEGREE
    ts = _knot(form.t)
    add('<table cellspacing="0" cellpadding="2" style="margin-left:8px">')
    for k in range(1, d + 1):
        add(f'<tr><td style="color:{_MUTED}; padding-right:6px">{_sub("T", k)}:</td>')
        add("<td></td>" * (d - k))
        for r, w in enumerate(form.weights[k - 1]):
            j = i - k + 1 + r
            a, b = form.weight_knots[k - 1][r]
            expr = f"({ts} {_MINUS} {_knot(a)}) / ({_knot(b)} {_MINUS} {_knot(a)}) = " if full or k <= 2 else ""
            add(
                f'<td align="right" style="padding-right:12px">{_sub("w", f"{k},{j}")} = {expr}'
                f"<b>{_num(w, decimals)}</b></td>"
            )
        add("</tr>")
    add("</table>")

    # -- the matrices, each with the running product (Algorithm 3 after step k) --
    add(
        f'<p style="margin:10px 0 0 0"><b>Matrices</b> &nbsp; row <i>r</i> of {_sub("T", "k")}: '
        f"1 {_MINUS} {_sub('w', 'k,j')} and {_sub('w', 'k,j')} in columns <i>r</i>, <i>r</i>+1, "
        f"<i>j</i> = <i>i</i>{_MINUS}<i>k</i>+1+<i>r</i></p>"
        f'<p style="margin:0 0 2px 0; color:{_MUTED}">right: the product so far, '
        f"{_sub('T', 1)}&#8943;{_sub('T', 'k')} (Algorithm 3 after step <i>k</i>) = the degree-<i>k</i> basis values</p>"
    )
    for k in range(1, d + 1):
        add(_matrix_row_table(form, k, colours, decimals))

    # -- the basis values times the control points --------------------------
    total = float(np.sum(form.basis_values))
    if form.closed:
        wrap = f"{_sub('c', 'j')} = {_sub('p', '<i>j</i> mod <i>n</i>')}, <i>n</i> = {form.n}"
    else:
        wrap = f"{_sub('c', 'j')} = {_sub('p', 'j')}"
    add(POINT_SECTION)
    add(
        f'<p style="margin:10px 0 2px 0"><b>Point</b> &nbsp; <i>c</i>(<i>t</i>) = '
        f"&sum;<sub><i>j</i> = {_index(-d)} .. <i>i</i></sub> {_sub('b', 'd,j')}(<i>t</i>) {_sub('c', 'j')}"
        f'<span style="color:{_MUTED}"> &nbsp; ({wrap})</span></p>'
    )
    rule = f"border-top:1px solid {_RULE};"
    add('<table cellspacing="0" cellpadding="2" style="margin-left:8px">')
    add(
        f'<tr style="color:{_MUTED}"><td></td><td align="right"><i>j</i></td>'
        f'<td align="right" style="padding-left:8px">{_sub("b", f"{d},j")}(<i>t</i>)</td>'
        f'<td></td><td align="center" colspan="2">{_sub("c", "j")}</td></tr>'
    )
    for m, j in enumerate(form.basis_indices):
        x, y = form.control_points[m]
        name = _sub("p", int(form.point_indices[m]))
        add(
            f'<tr><td><span style="color:{colours[m]}">&#9632;</span></td>'
            f'<td align="right">{j}</td>'
            f'<td align="right" style="padding-left:8px; color:{colours[m]}"><b>{_num(form.basis_values[m], decimals)}</b></td>'
            f'<td align="right" style="padding-left:10px">&times;&nbsp;{name}&nbsp;=</td>'
            f'<td align="right">({_num(x, decimals)},</td><td align="right">{_num(y, decimals)})</td></tr>'
        )
    add(
        f'<tr><td></td><td align="right" style="{rule}">&sum;</td>'
        f'<td align="right" style="{rule}">{_num(total, decimals)}</td>'
        f'<td align="right" style="padding-left:10px; {rule}"><b><i>C</i>(<i>t</i>) =</b></td>'
        f'<td align="right" style="{rule}"><b>({_num(form.point[0], decimals)},</b></td>'
        f'<td align="right" style="{rule}"><b>{_num(form.point[1], decimals)})</b></td></tr>'
    )
    add("</table>")
    return "".join(out)


class MathPanel(QWidget):
    """Shows the page's matrix form of the current curve at the cursor's ``t``.

    Call :meth:`set_state` whenever the curve or ``t`` changes; it computes the
    numbers and builds one HTML string at once (well under a millisecond), and
    hands it to a single :class:`QTextBrowser` (no widgets are created per
    update). With ``deferred=True`` (the default) the browser's layout, the
    costly part (5 ms at degree 2, 40 ms at degree 7), runs from a zero-delay
    timer, so a burst of mouse moves is laid out once; :meth:`flush` does it now.
    After :meth:`set_state`, :attr:`form` holds every number shown and
    :attr:`span_index`, :attr:`basis_values`, :attr:`point` ... give quick access.

    ``colour_of(j)`` is the colour of basis function ``b_{d,j}`` (a ``QColor`` or
    anything ``QColor`` accepts), so the panel matches the basis plot.
    """

    PLACEHOLDER = (
        '<p style="color:#8a8a8a">Move the parameter cursor in the basis plot to see '
        "<i>c</i>(<i>t</i>) = <i>T</i><sub>1</sub>(<i>t</i>) &hellip; <i>T</i><sub><i>d</i></sub>(<i>t</i>) "
        "[<i>c</i><sub><i>i</i>&minus;<i>d</i></sub> &hellip; <i>c</i><sub><i>i</i></sub>]<sup>T</sup> "
        "with all its numbers.</p>"
    )

    def __init__(
        self,
        parent: QWidget | None = None,
        colour_of: ColourOf | None = None,
        decimals: int = 4,
        deferred: bool = True,
        columns: int = 1,
    ):
        super().__init__(parent)
        if columns not in (1, 2):
            raise ValueError(f"columns must be 1 or 2, got {columns!r}")
        if int(decimals) < 0:
            raise ValueError(f"decimals must be >= 0, got {decimals}")
        self._deferred = bool(deferred)
        self._shown = ""
        self._pending_state = None  # (curve, t) waiting for the mouse to rest, see set_state
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(0)
        self._timer.timeout.connect(self.flush)
        self._colour_of = colour_of or default_colour
        self._decimals = int(decimals)
        self._form: MatrixForm | None = None
        self._curve: Curve | None = None
        self._html = self.PLACEHOLDER
        self.browser = self._make_browser()
        # with two columns the point section (c(t) as a sum) stands right of the matrices
        self.point_browser = self._make_browser() if columns == 2 else None
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(0)
        layout.addWidget(self.browser, 3)
        if self.point_browser is not None:
            layout.addWidget(self.point_browser, 2)
        self.flush()

    def _make_browser(self) -> QTextBrowser:
        browser = QTextBrowser(self)
        browser.setOpenLinks(False)
        browser.setLineWrapMode(QTextBrowser.LineWrapMode.NoWrap)
        browser.setFrameShape(QTextBrowser.Shape.NoFrame)
        browser.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        browser.document().setDocumentMargin(8)
        browser.setStyleSheet("QTextBrowser { background: #fcfcfa; color: #222222; }")
        return browser

    # -- state ----------------------------------------------------------------
    def set_state(self, curve: Curve | None, t: float | None = None, settle_ms: int = 0) -> None:
        """Show the matrix form of ``curve`` at ``t`` (``None`` for either clears the panel).

        The numbers are computed at once; with ``settle_ms > 0`` the costly
        layout waits until no new state has come for that long (during a drag:
        the panel catches up whenever the mouse rests, and never slows a move).
        """
        if curve is None or t is None:
            self.clear()
            return
        if settle_ms > 0:  # numbers and text too wait for the rest (they are made on demand)
            self._curve, self._pending_state = curve, (curve, t)
            self._timer.start(int(settle_ms))  # restarted by every new state: a debounce
            return
        self._pending_state = None
        form = matrix_form_at(curve, t)
        self._curve, self._form = curve, form
        self._show(matrix_form_html(form, self._colour_of, self._decimals))

    def _resolve(self) -> None:
        """Compute the numbers and text of a state that is waiting for the mouse to rest."""
        if self._pending_state is None:
            return
        curve, t = self._pending_state
        self._pending_state = None
        self._form = matrix_form_at(curve, t)
        self._html = matrix_form_html(self._form, self._colour_of, self._decimals)

    def clear(self) -> None:
        """Show the placeholder text and forget the numbers."""
        self._curve, self._form, self._pending_state = None, None, None
        self._show(self.PLACEHOLDER)

    def set_colour_function(self, colour_of: ColourOf | None) -> None:
        """Use ``colour_of(j)`` for basis function ``b_{d,j}`` (``None``: the default palette) and redraw."""
        self._colour_of = colour_of or default_colour
        self._resolve()
        if self._form is not None:
            self._show(matrix_form_html(self._form, self._colour_of, self._decimals))

    def _show(self, html: str) -> None:
        self._html = html
        if self._deferred:
            if not (self._timer.isActive() and self._timer.interval() == 0):
                self._timer.start(0)
        else:
            self.flush()

    def flush(self) -> None:
        """Lay out the latest text now (a pending deferred update is done here)."""
        self._timer.stop()
        self._resolve()
        if self._shown == self._html:
            return
        if self.point_browser is None or POINT_SECTION not in self._html:
            parts = [(self.browser, self._html)]
            if self.point_browser is not None:
                parts.append((self.point_browser, ""))
        else:
            left, right = self._html.split(POINT_SECTION, 1)
            parts = [(self.browser, left), (self.point_browser, right)]
        for browser, html in parts:
            bars = browser.horizontalScrollBar(), browser.verticalScrollBar()
            kept = [bar.value() for bar in bars]
            browser.setHtml(html)
            for bar, value in zip(bars, kept):
                bar.setValue(value)
        self._shown = self._html

    @property
    def pending(self) -> bool:
        """Whether a deferred update has not been laid out yet."""
        return self._pending_state is not None or self._shown != self._html

    # -- what is shown ------------------------------------------------------
    def html(self) -> str:
        """The rich text of the last :meth:`set_state` (shown now, or after the deferred layout)."""
        self._resolve()
        return self._html

    def plain_text(self) -> str:
        """The text a reader sees, without markup (pending updates are laid out first)."""
        self.flush()
        text = self.browser.toPlainText()
        if self.point_browser is not None and self.point_browser.toPlainText():
            text += "\n" + self.point_browser.toPlainText()
        return text

    @property
    def form(self) -> MatrixForm | None:
        """All numbers of the last :meth:`set_state` (``None`` when cleared)."""
        self._resolve()
        return self._form

    @property
    def curve(self) -> Curve | None:
        return self._curve

    @property
    def t(self) -> float | None:
        return None if self.form is None else self.form.t

    @property
    def span_index(self) -> int | None:
        return None if self.form is None else self.form.span_index

    @property
    def factors(self) -> tuple[np.ndarray, ...] | None:
        return None if self.form is None else self.form.factors

    @property
    def basis_values(self) -> np.ndarray | None:
        return None if self.form is None else self.form.basis_values

    @property
    def basis_indices(self) -> np.ndarray | None:
        return None if self.form is None else self.form.basis_indices

    @property
    def point_indices(self) -> np.ndarray | None:
        return None if self.form is None else self.form.point_indices

    @property
    def control_points(self) -> np.ndarray | None:
        return None if self.form is None else self.form.control_points

    @property
    def point(self) -> np.ndarray | None:
        return None if self.form is None else self.form.point
