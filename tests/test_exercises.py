"""The exercises' files: every lesson has its exercises, the student versions are blank, hold no
solution, are up to date, the hidden tests use other inputs than the public ones, and the
points that `make grade` uses are those of the notebooks. (The answers themselves are tried in
a live kernel in test_exercise_catalogue.py, and graded in the sandbox in test_grading.py.)"""

import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import build_exercises  # noqa: E402
import grade_exercises  # noqa: E402

SOURCES = sorted((ROOT / "exercises" / "instructor").glob("*_exercises.ipynb"))
STUDENT = sorted((ROOT / "exercises").glob("[0-9][0-9]_*/*_exercises.ipynb"))


def questions(notebook):
    return [c.source for c in nbformat.read(notebook, as_version=4).cells
            if c.cell_type == "raw" and c.source.strip().upper().startswith("# BEGIN QUESTION")]


def test_every_lesson_has_its_exercises():
    lessons = sorted(p.name[:2] for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    assert [p.name[:2] for p in SOURCES] == lessons
    assert [p.name[:2] for p in STUDENT] == lessons
    for source in SOURCES:
        assert len(questions(source)) >= 3, source.name


def student_namespace(notebook):
    """Run a student notebook's own cells (not the first cell, which makes the grader, and not
    the check cells)."""
    namespace = {}
    exec("import numpy as np\nimport quatlib", namespace)
    for cell in nbformat.read(notebook, as_version=4).cells:
        if cell.cell_type == "code" and "grader" not in cell.source:
            exec(compile(cell.source, "<exercise cell>", "exec"), namespace)
    return namespace


@pytest.mark.parametrize("notebook", STUDENT, ids=[p.stem for p in STUDENT])
def test_blank_student_versions_fail_every_check_cleanly(notebook):
    from otter.test_files import ExceptionTestFile

    namespace = student_namespace(notebook)
    tests = nbformat.read(notebook, as_version=4).metadata["otter"]["tests"]
    assert len(tests) >= 3
    for name, source in tests.items():
        test_file = ExceptionTestFile.from_string(source, path=name)
        test_file.run(namespace)
        for result in test_file.test_case_results:
            assert not result.passed, f"{notebook.name} {name} passes while blank"
            assert "not answered yet" in result.message, result.message


@pytest.mark.parametrize("source", SOURCES, ids=[p.stem for p in SOURCES])
def test_student_versions_hold_no_solution_and_no_hidden_test(source):
    (student,) = [p for p in STUDENT if p.name == source.name]
    text = student.read_text()
    assert not re.search(r"BEGIN SOLUTION|END SOLUTION|# SOLUTION|BEGIN TESTS|hidden: true", text)
    assert "_other_inputs" not in text                           # the hidden tests' names
    notebook = nbformat.read(source, as_version=4)
    for cell in notebook.cells:
        block = re.findall(r"# BEGIN SOLUTION\n(.*?)# END SOLUTION", cell.source, re.S)
        lines = [line.strip() for chunk in block for line in chunk.splitlines()]
        lines += [line.split("# SOLUTION")[0].strip() for line in cell.source.splitlines()
                  if line.rstrip().endswith("# SOLUTION")]
        for line in lines:
            if len(line) > 12:                                  # not "return q" and the like
                assert json.dumps(line)[1:-1] not in text, f"{student.name} shows: {line}"


def test_committed_student_versions_are_up_to_date():
    result = subprocess.run([sys.executable, str(ROOT / "scripts" / "build_exercises.py"), "--check"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("source", SOURCES, ids=[p.stem for p in SOURCES])
def test_hidden_tests_use_other_inputs_than_the_public_ones(source):
    from lessons.feedback import HIDDEN_SEEDS
    from lessons.plain import to_plain

    for name, points, check in grade_exercises.questions_of(source.stem):
        assert points > 0
        if check.kind != "function":
            continue
        seen = [json.dumps(to_plain([list(args) for args in check.inputs(seed)]))
                for seed in (0, *HIDDEN_SEEDS)]
        assert len(set(seen)) == len(seen), f"{source.stem} {name}: a seed repeats the inputs"
        notebook = nbformat.read(source, as_version=4)
        hidden = [c.source for c in notebook.cells if c.cell_type == "code"
                  and "hidden: true" in c.source and f".{name}(" in c.source]
        assert [f"seed={seed}" in h for h, seed in zip(hidden, HIDDEN_SEEDS)] == [True] * len(HIDDEN_SEEDS)


def test_graded_output_is_ignored_by_git():
    for path in ("submissions/ada/02_exercises.ipynb", "submissions/grades.csv", "grades.csv"):
        assert subprocess.run(["git", "check-ignore", "-q", path], cwd=ROOT).returncode == 0, path
