"""The exercises as a student meets them: answers typed into cells of a live kernel, checked by
the notebook's own `grader.check`, and by the hidden seeds.

For every lesson: the reference answers pass every public and hidden test; every answer of the
catalogue (tests/exercise_catalogue.py, written by a reviewer from the prompts alone) gets the
verdict it should, right answers in other valid forms included; no raw exception reaches the
student; and at most 10% of the wrong answers get only the catch-all message.
"""

import collections
import re
from pathlib import Path

import pytest

from exercise_catalogue import CATALOGUE
from exercise_kernel import reference_answers, run_answers

ROOT = Path(__file__).resolve().parents[1]
# Every lesson with exercises; a lesson whose questions have no catalogue entries yet still has
# its reference answers run in a live kernel.
LESSONS = sorted(p.name[:2] for p in (ROOT / "exercises" / "instructor").glob("[0-9][0-9]_exercises.ipynb"))
from lessons.feedback import CATCH_ALL  # noqa: E402
BY_LESSON = collections.defaultdict(list)
for entry in CATALOGUE:
    BY_LESSON[entry["lesson"]].append(entry)

# What a hint must say for the catalogue's mistakes that have a name of their own.
CATEGORY_HINTS = [
    (re.compile(r"forgot return|forgot `return`", re.I), "forget `return"),
    (re.compile(r"\bcalls quatlib\.|through an alias|via alias|via import|module-level alias"
                r"|which the prompt forbids|uses quatlib \(numpy only\)|uses quatlib via", re.I),
     "without `"),
    (re.compile(r"nested list|column instead|3x1 column|4x1 column", re.I), "shape"),
    (re.compile(r"exception inside", re.I), "raised"),
]


@pytest.fixture(scope="module")
def verdicts(tmp_path_factory):
    """Every lesson's reference answers and catalogue answers, run in one kernel per lesson."""
    results = {}
    workdir = tmp_path_factory.mktemp("kernels")
    for lesson in LESSONS:
        references = reference_answers(lesson)
        entries = BY_LESSON[lesson]
        answers = references + [(e["question"], e["source"]) for e in entries]
        found = run_answers(lesson, answers, workdir)
        results[lesson] = (references, found[:len(references)], list(zip(entries, found[len(references):])))
    return results


def passes(verdict):
    return verdict["passed"] and not any(verdict["hidden"])


@pytest.mark.parametrize("lesson", LESSONS)
def test_reference_answers_pass_every_test_in_a_live_kernel(verdicts, lesson):
    references, found, _ = verdicts[lesson]
    assert len(references) >= 3
    for (question, _), verdict in zip(references, found):
        assert "error" not in verdict, (question, verdict)
        assert verdict["text"].startswith(f"{question}: right."), (question, verdict["text"])
        assert passes(verdict), (question, verdict)


@pytest.mark.parametrize("lesson", LESSONS)
def test_catalogue_answers_get_their_verdict(verdicts, lesson):
    entries = verdicts[lesson][2]
    per_question = collections.Counter((e["question"], e["verdict"]) for e, _ in entries)
    for question in {e["question"] for e, _ in entries}:
        assert per_question[(question, "wrong")] >= 6, (lesson, question)
        assert per_question[(question, "right")] >= 3, (lesson, question)
    for entry, verdict in entries:
        label = f"{lesson} {entry['question']}: {entry['mistake']}"
        assert "error" not in verdict, (label, verdict)
        if entry["verdict"] == "right":
            assert passes(verdict), (label, verdict["hint"], verdict["hidden"])
            continue
        assert not passes(verdict), label
        message = verdict["hint"] or next(h for h in verdict["hidden"] if h)
        assert verdict["text"].startswith(f"{entry['question']}: not yet. "), verdict["text"]
        assert "Traceback" not in message and "Error at line" not in message, (label, message)
        for pattern, words in CATEGORY_HINTS:
            if pattern.search(entry["mistake"]):
                assert words in message, (label, message)


def test_at_most_a_tenth_of_the_wrong_answers_get_the_catch_all(verdicts):
    wrong = [(e, v) for lesson in LESSONS for e, v in verdicts[lesson][2] if e["verdict"] == "wrong"]
    catch_all = [e for e, v in wrong if CATCH_ALL in (v["hint"] or next(h for h in v["hidden"] if h))]
    assert len(wrong) >= 6 * 36
    assert len(catch_all) <= 0.10 * len(wrong), [(e["lesson"], e["question"], e["mistake"])
                                                 for e in catch_all]


def test_predict_and_choose_hints_do_not_print_the_answer(verdicts):
    """A wrong prediction is told why it is wrong, never what the right value is."""
    answers = {("00", "q2"): "[0, 1, 0]", ("02", "q3"): "[-2, 0, 0, 0]", ("05", "q2"): "73.7",
               ("06", "q3"): "0.9659", ("07", "q3"): "[0, 0, 2]", ("09", "q1"): "40",
               ("11", "q3"): "120", ("01", "q2"): "-30"}
    for lesson in LESSONS:
        for entry, verdict in verdicts[lesson][2]:
            key = (lesson, entry["question"])
            if entry["verdict"] == "wrong" and key in answers and answers[key] not in entry["source"]:
                answer = answers[key]
                if answer.startswith("["):
                    found = answer.replace(" ", "") in verdict["hint"].replace(" ", "")
                else:
                    found = re.search(rf"(?<![\d.]){re.escape(answer)}(?![\d])", verdict["hint"])
                assert not found, (key, entry["mistake"], verdict["hint"])
