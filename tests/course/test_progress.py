"""The progress reports of the long commands: plain lines in a log, one redrawn bar on a tty."""

import io

from slamcourse.course.progress import progress, progress_line


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_plain_lines_when_not_a_terminal():
    log = io.StringIO()
    seen = []
    for item in progress(["00_a.ipynb", "01_b.ipynb"], 2, "build", stream=log):
        seen.append((item, log.getvalue().splitlines()[-1]))
    assert seen == [("00_a.ipynb", "build 1/2 00_a.ipynb"), ("01_b.ipynb", "build 2/2 01_b.ipynb")]
    assert log.getvalue().endswith("\n")


def test_each_item_is_reported_before_it_is_handed_on():
    log = io.StringIO()
    for n, _ in enumerate(progress("abc", 3, "site", stream=log), 1):
        assert log.getvalue().count("\n") == n


def test_a_bar_redrawn_in_place_on_a_terminal():
    tty = Terminal()
    list(progress(["long_name.ipynb", "b"], 2, "site", stream=tty))
    text = tty.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")
    first, second = text.rstrip("\n").split("\r")[1:]
    assert first == "site [##########----------] 1/2 long_name.ipynb"
    assert second.startswith("site [####################] 2/2 b")
    assert len(second) == len(first)  # padded: the longer previous label is wiped


def test_progress_line_bar_fills_with_the_count():
    assert progress_line("grade", 0, 4, "x", bar=True) == "grade [--------------------] 0/4 x"
    assert progress_line("grade", 3, 4, "x", bar=True) == "grade [###############-----] 3/4 x"
    assert progress_line("grade", 3, 4, "x", bar=False) == "grade 3/4 x"
