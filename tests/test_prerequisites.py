"""The lessons teach in order: no quatlib function or idea used before it is taught, unless a
sentence says what it is and where it is taught (the rules are in lessons/prerequisites.py)."""

import json

import pytest

from lessons import prerequisites as pre


@pytest.fixture(scope="module")
def all_lessons():
    found = pre.lessons()
    numbers = sorted(int(p.name[:2]) for p in pre.NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    assert sorted(found) == numbers and len(numbers) >= 12
    return found


def test_every_lesson_calls_functions_in_order(all_lessons):
    assert pre.function_violations(all_lessons) == []


def test_every_idea_is_defined_before_it_is_used(all_lessons):
    assert pre.idea_violations(all_lessons) == []


def test_the_table_names_only_functions_that_exist():
    import quatlib

    for name in pre.FUNCTIONS:
        assert hasattr(quatlib, name), name
    numbers = {int(p.name[:2]) for p in pre.NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")}
    assert all(lesson in numbers for lesson, _ in pre.FUNCTIONS.values())
    assert all(lesson in numbers for lesson, _, _ in pre.IDEAS.values())


# The checks can fail: synthetic lessons that break the rules.

def synthetic(*cells):
    return [(kind, source) for kind, source in cells]


def test_a_call_before_its_lesson_fails():
    lessons = {1: synthetic(("markdown", "Some text."), ("code", "import quatlib\nquatlib.slerp(a, b, 0.5)"))}
    problems = pre.function_violations(lessons)
    assert len(problems) == 1 and "quatlib.slerp, taught in lesson 06" in problems[0]


@pytest.mark.parametrize("sentence", [
    "We use `quatlib.slerp` here.",                                        # no lesson, too short
    "It walks along the great arc at constant speed, see lesson 06.",     # does not name it
    "`slerp(a, b, t)` walks along the great arc at constant speed (lesson 07).",  # wrong lesson
    "`slerp` (lesson 06).",                                                # says nothing
])
def test_a_sentence_that_does_not_explain_fails(sentence):
    lessons = {1: synthetic(("markdown", sentence), ("code", "quatlib.slerp(a, b, 0.5)"))}
    assert len(pre.function_violations(lessons)) == 1


@pytest.mark.parametrize("cells", [
    [("markdown", "Below, `quatlib.slerp(a, b, t)` walks the great arc from a to b at constant\n"
                  "speed; lesson 06 derives it."), ("code", "quatlib.slerp(a, b, 0.5)")],
    [("markdown", "No word on it here."),
     ("code", "# quatlib.slerp walks the great arc from a to b at constant speed\n"
              "# (lesson 06 derives it)\nquatlib.slerp(a, b, 0.5)")],
])
def test_a_sentence_that_explains_passes(cells):
    lessons = {1: synthetic(*cells, ("code", "quatlib.slerp(b, a, 0.5)"))}   # later uses: free
    assert pre.function_violations(lessons) == []


def test_the_sentence_must_be_before_the_first_call():
    lessons = {1: synthetic(("code", "quatlib.slerp(a, b, 0.5)"),
                            ("markdown", "`quatlib.slerp` walks the great arc at constant speed "
                                         "(lesson 06)."),
                            ("code", "quatlib.slerp(a, b, 0.5)"))}
    assert len(pre.function_violations(lessons)) == 1


def test_a_function_missing_from_the_table_fails():
    lessons = {3: synthetic(("code", "from quatlib import brand_new\nbrand_new()"))}
    assert "not in lessons/prerequisites.py" in pre.function_violations(lessons)[0]


def test_names_found_in_code():
    code = "import quatlib\nfrom quatlib import Quaternion, splines\nx = quatlib.rotate(q, v)\n"
    assert pre.quatlib_names(code) == {"Quaternion", "splines", "rotate"}
    assert pre.quatlib_names("from quatlib.splines import bezier") == {"splines"}


def test_an_idea_used_before_it_is_taught_fails():
    table = {"p-value": (5, "**p-value**", ("p-value",))}
    header = ("markdown", "# 05 · A lesson\n\n**You should know:** nothing; p-values are explained.")
    lessons = {2: synthetic(("markdown", "The p-value is small.")),
               5: synthetic(header, ("markdown", "A **p-value** is the chance of ..."))}
    assert len(pre.idea_violations(lessons, table)) == 1
    lessons[2] = synthetic(("markdown", "Its p-value (lesson 05 explains p-values) is small."))
    assert pre.idea_violations(lessons, table) == []
    lessons[5] = synthetic(header, ("markdown", "The p-value again."),
                           ("markdown", "A **p-value** is ..."))
    assert len(pre.idea_violations(lessons, table)) == 1       # defined after its first mention
    lessons[5] = synthetic(header, ("markdown", "No definition here."))
    assert len(pre.idea_violations(lessons, table)) == 1       # never defined


def test_a_synthetic_notebook_file(tmp_path):
    notebook = {"cells": [
        {"cell_type": "markdown", "metadata": {}, "source": ["# 01 · A lesson\n"]},
        {"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
         "source": ["import quatlib\n", "quatlib.angular_velocity(path, t)\n"]}],
        "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "01_lesson.ipynb").write_text(json.dumps(notebook), encoding="utf-8")
    problems = pre.function_violations(pre.lessons(tmp_path))
    assert problems == ["lesson 01, cell 1: calls quatlib.angular_velocity, taught in lesson 07, "
                        "without a sentence naming `angular_velocity` and 'lesson 07' that says "
                        "what it does (in a comment or the markdown cell before)"]
