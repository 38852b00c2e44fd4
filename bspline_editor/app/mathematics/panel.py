"""The matrix panel: the page's matrix form of the current curve at the cursor's ``t``.

The numbers come from :func:`bspline_editor.core.construction.matrix_form.matrix_form_at`, the
rich text from :func:`.matrix_html.matrix_form_html`; this widget shows the text
in one or two ``QTextBrowser`` columns and keeps the numbers for tests and callers.
With :meth:`MathPanel.set_read_from_the_right` the text ends with the product read
from the right (de Boor's levels); hovering a row of it emits
:attr:`MathPanel.levelHovered` with the level, ``-1`` when the mouse leaves it.
For a blending spline (``set_state(curve, t, erbs=erbs)``) the panel shows its blend at ``t``
instead (:func:`bspline_editor.core.erbs.blend_at.erbs_blend_at`, :mod:`.erbs_html`): ``w``,
``B(w)`` with both integrals, the two local curves' points and the blend, beside the page's ``T_1``.
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, Qt, QTimer, Signal
from PySide6.QtWidgets import QHBoxLayout, QTextBrowser, QWidget

import numpy as np

from ...core.construction.matrix_form import MatrixForm, matrix_form_at
from ...core.curve import Curve
from ...core.erbs.blend_at import ErbsBlendAt, erbs_blend_at
from .erbs_html import erbs_blend_html
from .matrix_html import POINT_SECTION, ColourOf, default_colour, level_of_link, matrix_form_html

__all__ = ["MathPanel"]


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

    ``levelHovered(k)``: the mouse is over level ``k`` of the product read from
    the right (``-1``: over none); :attr:`hovered_level` holds it.
    """

    levelHovered = Signal(int)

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
        self._blend: ErbsBlendAt | None = None
        self._curve: Curve | None = None
        self._html = self.PLACEHOLDER
        self.hovered_level: int | None = None
        self.read_from_the_right = False  #: whether the text ends with de Boor's levels (see set_read_from_the_right)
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
        browser.setTextInteractionFlags(
            Qt.TextInteractionFlag.TextSelectableByMouse | Qt.TextInteractionFlag.LinksAccessibleByMouse
        )
        browser.document().setDocumentMargin(8)
        browser.setStyleSheet("QTextBrowser { background: #fcfcfa; color: #222222; }")
        browser.highlighted.connect(self._link_hovered)
        browser.viewport().installEventFilter(self)
        return browser

    # -- hovering de Boor's levels ----------------------------------------------
    def _link_hovered(self, url) -> None:
        text = url.toString() if hasattr(url, "toString") else str(url)
        self._set_hovered(level_of_link(text))

    def _set_hovered(self, level: int | None) -> None:
        if level == self.hovered_level:
            return
        self.hovered_level = level
        self.levelHovered.emit(-1 if level is None else level)

    def eventFilter(self, watched, event) -> bool:
        if event.type() == QEvent.Type.Leave:
            self._set_hovered(None)
        return False

    # -- state ----------------------------------------------------------------
    def set_state(self, curve: Curve | None, t: float | None = None, settle_ms: int = 0, erbs=None) -> None:
        """Show the matrix form of ``curve`` at ``t`` (``None`` for either clears the panel), or with ``erbs``
        (an :class:`~bspline_editor.core.ErbsCurve`) that blending spline's blend at ``t`` (:attr:`blend`).

        The numbers are computed at once; with ``settle_ms > 0`` the costly
        layout waits until no new state has come for that long (during a drag:
        the panel catches up whenever the mouse rests, and never slows a move).
        """
        if curve is None or t is None:
            self.clear()
            return
        if settle_ms > 0:  # numbers and text too wait for the rest (they are made on demand)
            self._curve, self._pending_state = curve, (curve, t, erbs)
            self._timer.start(int(settle_ms))  # restarted by every new state: a debounce
            return
        self._pending_state = None
        self._curve = curve
        self._compute(curve, t, erbs)
        self._show(self._current_text())

    def _compute(self, curve: Curve, t: float, erbs) -> None:
        if erbs is None:
            self._form, self._blend = matrix_form_at(curve, t), None
        else:
            self._form, self._blend = None, erbs_blend_at(erbs, t)

    def _current_text(self) -> str:
        if self._blend is not None:
            return erbs_blend_html(self._blend, self._decimals)
        return self._text(self._form)

    def _resolve(self) -> None:
        """Compute the numbers and text of a state that is waiting for the mouse to rest."""
        if self._pending_state is None:
            return
        curve, t, erbs = self._pending_state
        self._pending_state = None
        self._compute(curve, t, erbs)
        self._html = self._current_text()

    def _text(self, form: MatrixForm) -> str:
        return matrix_form_html(form, self._colour_of, self._decimals, self.read_from_the_right)

    def set_read_from_the_right(self, shown: bool) -> None:
        """End the text with the product read from the right, de Boor's levels in their colours (or not)."""
        shown = bool(shown)
        if shown == self.read_from_the_right:
            return
        self.read_from_the_right = shown
        self._resolve()
        if self._form is not None:
            self._show(self._text(self._form))
        if not shown:
            self._set_hovered(None)

    def clear(self) -> None:
        """Show the placeholder text and forget the numbers."""
        self._curve, self._form, self._blend, self._pending_state = None, None, None, None
        self._show(self.PLACEHOLDER)

    def set_colour_function(self, colour_of: ColourOf | None) -> None:
        """Use ``colour_of(j)`` for basis function ``b_{d,j}`` (``None``: the default palette) and redraw."""
        self._colour_of = colour_of or default_colour
        self._resolve()
        if self._form is not None:
            self._show(self._text(self._form))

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
    def blend(self) -> ErbsBlendAt | None:
        """The numbers of a blending spline's blend shown (``None`` for a B-spline or when cleared)."""
        self._resolve()
        return self._blend

    @property
    def t(self) -> float | None:
        if self.blend is not None:
            return self.blend.t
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
