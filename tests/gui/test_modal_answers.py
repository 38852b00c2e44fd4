"""The tests' way of answering a modal dialog (tests/gui/modal.py) fails a test instead of hanging it."""

import pytest
from PySide6 import QtWidgets

from modal import when_shown


def test_an_answer_that_fails_closes_the_dialog_so_the_call_returns(qtbot):
    box = QtWidgets.QMessageBox(QtWidgets.QMessageBox.Icon.Warning, "Title", "Text")
    qtbot.addWidget(box)
    answer = when_shown(QtWidgets.QMessageBox, lambda dialog: 1 / 0)
    with qtbot.capture_exceptions() as raised:
        box.exec()  # without the close, this waited for ever
    assert [kind for kind, _, _ in raised] == [ZeroDivisionError]
    assert not box.isVisible()
    with pytest.raises(AssertionError, match="answering the QMessageBox failed"):
        answer.check()


def test_an_answer_that_works_is_checked(qtbot):
    box = QtWidgets.QMessageBox(QtWidgets.QMessageBox.Icon.Warning, "Title", "Text")
    qtbot.addWidget(box)
    answer = when_shown(QtWidgets.QMessageBox, lambda dialog: dialog.accept())
    box.exec()
    answer.check()
