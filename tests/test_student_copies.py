"""make lab works on copies: the committed lessons are never written, a student's edits survive."""

import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
import student_copies  # noqa: E402

REAL_TRUST = student_copies.trust


@pytest.fixture
def lessons(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    for name in ("00_start.ipynb", "01_next.ipynb"):
        (source / name).write_text(f'{{"lesson": "{name}"}}')
    return source


@pytest.fixture(autouse=True)
def trusted(monkeypatch):
    """The copies sync trusts (the fake notebooks here are not real ones: recorded, not signed)."""
    names = []
    monkeypatch.setattr(student_copies, "trust", lambda path: names.append(Path(path).name))
    return names


def test_trust_signs_a_copy_without_changing_it(tmp_path, monkeypatch):
    import nbformat
    from nbformat.sign import NotebookNotary

    monkeypatch.setenv("JUPYTER_DATA_DIR", str(tmp_path / "data"))
    (tmp_path / "data").mkdir()
    path = tmp_path / "lesson.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 + 1")]), path)
    before = path.read_bytes()
    notary = NotebookNotary(data_dir=str(tmp_path / "data"))
    assert not notary.check_signature(nbformat.read(path, as_version=4))
    REAL_TRUST(path)
    assert notary.check_signature(nbformat.read(path, as_version=4))
    assert path.read_bytes() == before


def test_sync_trusts_new_and_untouched_copies_only(lessons, tmp_path, trusted):
    target = tmp_path / "my-lessons"
    student_copies.sync(target, lessons)
    assert sorted(trusted) == ["00_start.ipynb", "01_exercises.ipynb", "01_next.ipynb"]
    (target / "00_start.ipynb").write_text('{"lesson": "mine"}')
    trusted.clear()
    student_copies.sync(target, lessons)
    assert sorted(trusted) == ["01_exercises.ipynb", "01_next.ipynb"]   # not the edited one


@pytest.fixture(autouse=True)
def exercises(tmp_path, monkeypatch):
    """A fake exercises/ folder: a student version, and an instructor source never copied."""
    folder = tmp_path / "exercises"
    (folder / "01_next").mkdir(parents=True)
    (folder / "01_next" / "01_exercises.ipynb").write_text('{"exercise": 1}')
    (folder / "instructor").mkdir()
    (folder / "instructor" / "01_exercises.ipynb").write_text('{"solutions": true}')
    monkeypatch.setattr(student_copies, "EXERCISES", folder)
    return folder


def test_sync_copies_every_lesson_once(lessons, tmp_path):
    target = tmp_path / "my-lessons"
    copied, changed = student_copies.sync(target, lessons)
    assert copied == ["00_start.ipynb", "01_next.ipynb", "exercises/01_next/01_exercises.ipynb"]
    assert changed == []
    assert (target / "01_next.ipynb").read_text() == (lessons / "01_next.ipynb").read_text()
    assert student_copies.sync(target, lessons) == ([], [])


def test_sync_keeps_a_students_edits_and_adds_new_lessons(lessons, tmp_path):
    target = tmp_path / "my-lessons"
    student_copies.sync(target, lessons)
    (target / "00_start.ipynb").write_text("my answers")
    (lessons / "02_new.ipynb").write_text("{}")                 # a git pull brings a lesson
    copied, _ = student_copies.sync(target, lessons)
    assert copied == ["02_new.ipynb"]
    assert (target / "00_start.ipynb").read_text() == "my answers"


def test_sync_reports_a_lesson_changed_upstream(lessons, tmp_path):
    target = tmp_path / "my-lessons"
    student_copies.sync(target, lessons)
    (lessons / "01_next.ipynb").write_text('{"lesson": "improved"}')
    assert student_copies.sync(target, lessons) == ([], ["01_next.ipynb"])


def test_fresh_keeps_the_old_copy(lessons, tmp_path):
    target = tmp_path / "my-lessons"
    student_copies.sync(target, lessons)
    (target / "01_next.ipynb").write_text("my answers")
    (lessons / "01_next.ipynb").write_text('{"lesson": "improved"}')
    assert student_copies.fresh("01", target, lessons) == "01_next.ipynb"
    assert (target / "01_next.ipynb").read_text() == '{"lesson": "improved"}'
    (kept,) = (target / "old").glob("01_next-*.ipynb")
    assert kept.read_text() == "my answers"
    assert student_copies.sync(target, lessons) == ([], [])     # up to date again


def test_fresh_refuses_an_ambiguous_or_unknown_lesson(lessons, tmp_path):
    for prefix in ("0", "7"):
        with pytest.raises(SystemExit, match="must match exactly one notebook"):
            student_copies.fresh(prefix, tmp_path / "my-lessons", lessons)


def test_exercises_are_copied_but_never_the_instructor_sources(lessons, tmp_path):
    target = tmp_path / "my-lessons"
    student_copies.sync(target, lessons)
    assert (target / "exercises" / "01_next" / "01_exercises.ipynb").read_text() == '{"exercise": 1}'
    assert not any("solutions" in p.read_text() for p in target.rglob("*.ipynb"))
    (target / "exercises" / "01_next" / "01_exercises.ipynb").write_text("my answers")
    assert student_copies.fresh("01_exercises", target, lessons) == "exercises/01_next/01_exercises.ipynb"
    assert (target / "exercises" / "01_next" / "01_exercises.ipynb").read_text() == '{"exercise": 1}'
    assert student_copies.fresh("01", target, lessons) == "01_next.ipynb"       # the lesson


def test_make_lab_serves_the_copies_not_the_lessons():
    makefile = (Path(__file__).resolve().parents[1] / "Makefile").read_text()
    lab = makefile.split("\nlab:")[1].split("\n\n")[0]
    assert "student_copies.py sync" in lab and "--notebook-dir=$(LAB_DIR)" in lab
    assert "notebook-dir=notebooks" not in makefile
    ignored = subprocess.run(["git", "check-ignore", "-q", "my-lessons/x.ipynb"],
                             cwd=Path(__file__).resolve().parents[1])
    assert ignored.returncode == 0, "my-lessons/ must be ignored by git"
