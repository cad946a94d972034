"""Build the students' exercise notebooks from the instructor sources (`make exercises`).

Each `exercises/instructor/NN_exercises.ipynb` holds questions, solutions and tests in otter's
assignment format. `otter assign` turns it into a student version (solutions replaced by `...`,
hidden tests removed) and an autograder. This script writes

    exercises/NN_<lesson>/NN_exercises.ipynb     the student notebook (committed)
    exercises/NN_<lesson>/tests/qK.py            its public tests (committed)
    build/exercises/NN_exercises/autograder/     solutions, all tests and the autograder zip
                                                 for `make grade` (not committed)

with deterministic cell ids, so that rebuilding an unchanged source changes nothing.
`python scripts/build_exercises.py --check` builds into a temporary folder and exits with an
error if the committed student versions differ (a test runs it).
"""

import argparse
import contextlib
import filecmp
import hashlib
import io
import shutil
import sys
import tempfile
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ROOT / "exercises" / "instructor"
STUDENT = ROOT / "exercises"
BUILD = ROOT / "build" / "exercises"


def lesson_folder(source):
    """exercises/instructor/02_exercises.ipynb -> '02_quaternion_algebra' (the lesson's name)."""
    number = source.name[:2]
    (lesson,) = (ROOT / "notebooks").glob(f"{number}_*.ipynb")
    return lesson.stem


def assign(source, destination):
    """Run otter assign on one source into `destination` (quietly)."""
    from otter.assign import main

    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        main(str(source), str(destination), no_pdfs=True)


def normalise(path):
    """Deterministic cell ids and no run-time metadata, for stable diffs."""
    notebook = nbformat.read(path, as_version=4)
    for index, cell in enumerate(notebook.cells):
        cell.id = hashlib.sha1(f"{path.stem}:{index}".encode()).hexdigest()[:8]
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    nbformat.write(notebook, path)


def build(sources, student_root, build_root):
    for source in sources:
        out = build_root / source.stem
        if out.exists():
            shutil.rmtree(out)
        assign(source, out)
        target = student_root / lesson_folder(source)
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(out / "student", target)
        normalise(target / source.name)
        print(f"{source.relative_to(ROOT)} -> {target.relative_to(student_root.parent)}")


def reference_answers(source):
    """The solution cells of an instructor notebook, as a student would type them, in order."""
    notebook = nbformat.read(source, as_version=4)
    answers, inside = [], False
    for cell in notebook.cells:
        marker = cell.source.strip().upper()
        if cell.cell_type == "raw" and marker.startswith("# BEGIN SOLUTION"):
            inside = True
        elif cell.cell_type == "raw" and marker.startswith("# END SOLUTION"):
            inside = False
        elif inside and cell.cell_type == "code":
            lines = [line for line in cell.source.splitlines()
                     if line.strip() not in ("# BEGIN SOLUTION", "# END SOLUTION")]
            answers.append("\n".join(line.split("  # SOLUTION")[0] for line in lines))
    return answers


def solved(student, source):
    """The student notebook with every answer cell replaced by the reference answer."""
    notebook = nbformat.read(student, as_version=4)
    cells = [c for c in notebook.cells if "otter_answer_cell" in c.metadata.get("tags", [])]
    answers = reference_answers(source)
    assert len(cells) == len(answers), (student, len(cells), len(answers))
    for cell, answer in zip(cells, answers):
        cell.source = answer
    return notebook


def differences(committed, fresh):
    """Relative paths that differ between two folders (missing on either side included)."""
    comparison = filecmp.dircmp(committed, fresh)
    found = [*comparison.left_only, *comparison.right_only, *comparison.diff_files]
    for name, sub in comparison.subdirs.items():
        found += [f"{name}/{p}" for p in differences(committed / name, fresh / name)]
    return found


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="rebuild into a temporary folder and compare with the committed files")
    args = parser.parse_args(argv)
    sources = sorted(SOURCES.glob("*_exercises.ipynb"))
    if not args.check:
        build(sources, STUDENT, BUILD)
        return 0
    with tempfile.TemporaryDirectory() as temporary:
        temporary = Path(temporary)
        with contextlib.redirect_stdout(io.StringIO()):
            build(sources, temporary / "exercises", temporary / "build")
        stale = []
        for source in sources:
            folder = lesson_folder(source)
            stale += [f"exercises/{folder}/{p}"
                      for p in differences(STUDENT / folder, temporary / "exercises" / folder)]
    if stale:
        print("out of date with exercises/instructor (run `make exercises`):\n  "
              + "\n  ".join(stale), file=sys.stderr)
        return 1
    print(f"{len(sources)} exercise notebooks up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
