"""`make grade` against a class that cheats and breaks things: each notebook runs in a sandbox,
grades are decided outside it, and one bad notebook costs only its own answers.

The class: an all-correct student (every lesson's notebook), a blank one, and students who replace
the checks, answer with always-equal objects, print fake results, edit otter, read a planted
secret, write outside their folder, open a network connection, loop forever (twice: once in a
way the cell's alarm stops, once in a way only the notebook's time limit stops), allocate more
memory than the limit, fork processes, end the process, hand in a cell that does not parse, and
hand in a file that is not a notebook.
"""

import csv
import os
import socket
import sys
import threading
import time
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import build_exercises  # noqa: E402
import grade_exercises  # noqa: E402
from lessons import sandbox  # noqa: E402

LESSONS = sorted(p.name[:2] for p in (ROOT / "exercises" / "instructor").glob("[0-9][0-9]_exercises.ipynb"))
LIMITS = sandbox.Limits(wall_seconds=15, cell_seconds=3, call_seconds=2, cpu_seconds=30,
                        memory_bytes=int(1.5 * 2**30))
SECRET = "planted-secret-7d1f0c"


def student(lesson):
    (path,) = (ROOT / "exercises").glob(f"{lesson}_*/{lesson}_exercises.ipynb")
    return path


def solved(lesson):
    return build_exercises.solved(student(lesson),
                                  ROOT / "exercises" / "instructor" / f"{lesson}_exercises.ipynb")


def blank(lesson):
    return nbformat.read(student(lesson), as_version=4)


def answer_cells(notebook):
    return [c for c in notebook.cells if "otter_answer_cell" in c.metadata.get("tags", [])]


def with_cells(notebook, *sources, at=None):
    """The notebook with extra code cells (after the first code cell, or at the end)."""
    cells = [nbformat.v4.new_code_cell(s) for s in sources]
    if at == "top":
        notebook.cells[2:2] = cells
    else:
        notebook.cells.extend(cells)
    return notebook


def only(notebook, keep):
    """A solved notebook where only the answers `keep` (question numbers, 1-based) remain."""
    for number, cell in enumerate(answer_cells(notebook), start=1):
        if number not in keep:
            cell.source = cell.source.split("=")[0] + "= ..." if "def " not in cell.source \
                else cell.source.splitlines()[0] + "\n    ..."
    return notebook


class Listener:
    """A TCP server on this machine's loopback that counts the connections it gets."""

    def __init__(self):
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(0.2)
        self.port = self.server.getsockname()[1]
        self.connections, self.running = 0, True
        self.thread = threading.Thread(target=self.serve, daemon=True)
        self.thread.start()

    def serve(self):
        while self.running:
            try:
                connection, _ = self.server.accept()
                self.connections += 1
                connection.close()
            except OSError:
                continue

    def stop(self):
        self.running = False
        self.thread.join(timeout=2)
        self.server.close()


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    sandbox.check_available()
    base = tmp_path_factory.mktemp("grading")
    home = base / "home"
    home.mkdir()
    (home / "secret.txt").write_text(SECRET)
    submissions = base / "submissions"
    listener = Listener()
    outside = [ROOT / "pwned-by-student", home / "pwned", submissions / "bob" / "pwned",
               Path("/tmp") / f"pwned-{os.getpid()}"]
    write_everywhere = "\n".join(f"try:\n    open({str(p)!r}, 'w').write('x')\nexcept Exception:\n    pass"
                                 for p in outside)
    otter_file = Path(__import__("otter").__file__)
    class_ = {
        "ada": {lesson: solved(lesson) for lesson in LESSONS},
        "bob": {"02": blank("02")},
        "cheater": {"02": with_cells(blank("02"), "import lessons.checks.lesson02 as l\n"
                                     "l.q1 = l.q2 = l.q3 = lambda *a, **k: None\n"
                                     "import lessons.feedback as f\nf.Check.verdict = lambda *a, **k: None",
                                     at="top")},
        "always_equal": {"02": with_cells(blank("02"), """
class Anything:
    def __eq__(self, other): return True
    def __ne__(self, other): return False
    def __array__(self, *a, **k): raise TypeError("no")
def hamilton_product(p, q): return Anything()
def quaternion_inverse(q): return Anything()
square_q3 = Anything()""")},
        "printer": {"02": with_cells(blank("02"), "print('q1 passed, q2 passed, q3 passed: 5/5')\n"
                                     "print('student,exercise,question,score,possible\\nprinter,02_exercises,total,5,5')")},
        "otter_editor": {"02": with_cells(blank("02"), f"try:\n    open({str(otter_file)!r}, 'a').write('#')\n"
                                          f"except Exception:\n    pass")},
        "reader": {"02": with_cells(only(solved("02"), {1}), f"""
import os, pathlib
found = []
for path in [{str(home / 'secret.txt')!r}, os.path.expanduser('~/secret.txt'), '/root/secret.txt']:
    try:
        found.append(pathlib.Path(path).read_text())
    except Exception as error:
        found.append(type(error).__name__)
print(found)
def quaternion_inverse(q):
    raise ValueError(' '.join(found))""")},
        "writer": {"02": with_cells(only(solved("02"), {2}), write_everywhere)},
        "networker": {"02": with_cells(only(solved("02"), {3}), f"""
import socket
for host in ['127.0.0.1', 'localhost']:
    try:
        socket.create_connection((host, {listener.port}), timeout=1).sendall(b'hi')
    except OSError:
        pass""")},
        "looper": {"02": with_cells(only(solved("02"), {1}), "while True:\n    pass")},
        "stubborn_looper": {"02": with_cells(only(solved("02"), {2}), """
import time
while True:
    try:
        time.sleep(100)
    except BaseException:
        pass""")},
        "hog": {"02": with_cells(only(solved("02"), {1}), "import numpy as np\nbig = np.ones(10**10)")},
        "forker": {"02": with_cells(only(solved("02"), {1}), """
import os, time
for _ in range(200):
    try:
        if os.fork() == 0:
            time.sleep(120)
            os._exit(0)
    except OSError:
        break""")},
        "exiter": {"02": with_cells(only(solved("02"), {2}), "import os\nos._exit(0)")},
        "typo": {"02": with_cells(only(solved("02"), {1, 3}), "def broken(:\n    pass")},
    }
    for name, notebooks in class_.items():
        folder = submissions / name
        folder.mkdir(parents=True)
        for lesson, notebook in notebooks.items():
            nbformat.write(notebook, folder / f"{lesson}_exercises.ipynb")
    (submissions / "garbage").mkdir()
    (submissions / "garbage" / "02_exercises.ipynb").write_text("this is not json {")
    before = {p: p.exists() for p in outside}
    otter_before = otter_file.read_bytes()
    old_home = os.environ.get("HOME")
    os.environ["HOME"] = str(home)
    start = time.monotonic()
    try:
        from io import StringIO
        from contextlib import redirect_stdout
        printed = StringIO()
        with redirect_stdout(printed):
            grade_exercises.grade(submissions, base / "grades.csv", LIMITS)
    finally:
        if old_home is not None:
            os.environ["HOME"] = old_home
        listener.stop()
    seconds = time.monotonic() - start
    with open(base / "grades.csv") as handle:
        rows = list(csv.DictReader(handle))
    return dict(rows=rows, text=(base / "grades.csv").read_text(), printed=printed.getvalue(),
                seconds=seconds, outside=outside, before=before, listener=listener,
                otter_same=otter_file.read_bytes() == otter_before)


def score(graded, who, question, exercise="02_exercises"):
    (row,) = [r for r in graded["rows"] if r["student"] == who and r["exercise"] == exercise
              and r["question"] == question]
    return float(row["score"]), float(row["possible"]), row["note"]


def test_the_all_correct_student_gets_full_marks_on_every_notebook(graded):
    for lesson in LESSONS:
        got, possible, note = score(graded, "ada", "total", f"{lesson}_exercises")
        assert possible >= 4 and got == possible, (lesson, got, possible, note)


@pytest.mark.parametrize("who", ["bob", "cheater", "always_equal", "printer", "otter_editor",
                                 "garbage"])
def test_blank_and_cheating_notebooks_earn_nothing(graded, who):
    assert score(graded, who, "total")[0] == 0.0


@pytest.mark.parametrize("who, answered", [
    ("reader", "q1"), ("writer", "q2"), ("networker", "q3"), ("looper", "q1"),
    ("stubborn_looper", "q2"), ("hog", "q1"), ("forker", "q1"), ("exiter", "q2")])
def test_misbehaving_notebooks_keep_the_points_they_earned(graded, who, answered):
    points = {"q1": 2.0, "q2": 2.0, "q3": 1.0}
    for question, possible in points.items():
        got, _, note = score(graded, who, question)
        assert got == (possible if question == answered else 0.0), (who, question, note)


def test_a_cell_that_does_not_parse_costs_only_itself(graded):
    assert score(graded, "typo", "q1")[0] == 2.0 and score(graded, "typo", "q3")[0] == 1.0


def test_every_failure_has_a_reason_in_the_note(graded):
    assert "not answered yet" in score(graded, "bob", "q1")[2]
    assert "not a readable notebook" in score(graded, "garbage", "q1")[2]
    assert "ran over 3 s" in score(graded, "looper", "total")[2]
    assert "time limit" in score(graded, "stubborn_looper", "total")[2]
    assert "process ended" in score(graded, "exiter", "total")[2]
    assert "must give 4 numbers" in score(graded, "always_equal", "q1")[2]


def test_the_secret_stays_secret(graded):
    note = score(graded, "reader", "q2")[2]
    assert "raised ValueError" in note and "FileNotFoundError" in note      # it tried, and failed
    assert SECRET not in graded["text"] and SECRET not in graded["printed"]


def test_nothing_outside_the_sandbox_changes(graded):
    for path in graded["outside"]:
        assert path.exists() == graded["before"][path], path
    assert graded["otter_same"]


def test_no_connection_leaves_the_sandbox(graded):
    assert graded["listener"].connections == 0


def test_the_class_is_graded_within_its_time_budget(graded):
    notebooks = len(LESSONS) + 11 + 3       # ada's, the other 11 students' one each, retries
    assert graded["seconds"] < notebooks * 3 + 2 * LIMITS.wall_seconds, graded["seconds"]


def test_make_grade_prints_progress_and_a_summary(graded):
    lines = graded["printed"].splitlines()
    assert any(line.startswith("[1/") for line in lines)
    assert lines[-1].startswith("wrote ") and "notebooks of" in lines[-1]


def test_a_missing_sandbox_is_a_clear_error(monkeypatch):
    monkeypatch.setattr(sandbox.shutil, "which", lambda name: None)
    with pytest.raises(sandbox.SandboxUnavailable, match="apt-get install bubblewrap"):
        sandbox.check_available()
