"""`grader.check("q1")` for the exercise notebooks: otter's check, shown hint first.

Otter runs the question's tests and reports a failure as "Test case failed / Error at line 3 in
test q1: ... / AssertionError: <message>", which reads like a crash and hides the message that
matters at the bottom. `Notebook` is otter's `Notebook` with one change: `check` returns a
`Feedback` whose display starts with the sentence that names the mistake, in plain text (no
emoji, which some machines cannot draw). Everything else (finding the tests in the notebook's
metadata, otter's logging) is otter's.
"""

import sys

import otter


def hint_of(message):
    """The student's message inside otter's failure text (everything after the error's type)."""
    lines = (message or "").splitlines()
    for index, line in enumerate(lines):
        if index >= 2 and line and not line.startswith(" "):
            head, _, rest = line.partition(": ")
            if head.isidentifier():
                return "\n".join([rest, *lines[index + 1:]]).strip()
            return "\n".join(lines[index:]).strip()
    return (message or "").strip()


class Feedback:
    """The result of one check: passed or not, and the hint of the first failing test."""

    def __init__(self, question, result):
        self.question, self.result = question, result
        failed = [r for r in result.test_case_results if not r.passed]
        self.passed = not failed
        self.hint = hint_of(failed[0].message) if failed else ""
        self.tests = len(result.test_case_results)

    def text(self):
        if self.passed:
            return f"{self.question}: right. (passed {self.tests} of {self.tests} public tests)"
        return f"{self.question}: not yet. {self.hint}"

    def __repr__(self):
        return self.text()

    def _repr_html_(self):
        import html

        colour = "#1a6b2f" if self.passed else "#8a1c1c"
        return (f'<p style="color:{colour};white-space:pre-wrap"><strong>{html.escape(self.question)}'
                f'</strong>: {html.escape(self.text().split(": ", 1)[1])}</p>')

    # otter's TestFile API, for code that inspects the result
    @property
    def test_case_results(self):
        return self.result.test_case_results

    def passed_all(self):
        return self.passed


class Notebook(otter.Notebook):
    """otter.Notebook whose `check` shows the student's hint first."""

    def check(self, question, global_env=None):
        if global_env is None:
            global_env = sys._getframe(1).f_globals
        result = super().check(question, global_env)
        return Feedback(question, result)
