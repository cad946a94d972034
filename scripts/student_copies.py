"""Students work on their own copies of the lessons, never on the committed ones.

`make lab` calls ``python scripts/student_copies.py sync`` before it starts JupyterLab in
`my-lessons/` (ignored by git), with the exercises' student versions in `my-lessons/exercises/`.
Syncing copies every notebook that is not there yet and leaves
the copies a student already has alone, so their edits survive a `git pull` that brings new or
changed lessons. When a committed lesson has changed since it was copied, sync says so and
names the command that replaces the copy:

    python scripts/student_copies.py fresh 03      (or: make fresh LESSON=03)
    python scripts/student_copies.py fresh 03_exercises

`fresh` moves the student's copy to `my-lessons/old/` (with the time in its name) and copies the
committed lesson again. The committed notebooks are only ever read.
"""

import argparse
import hashlib
import json
import shutil
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LESSONS = ROOT / "notebooks"
EXERCISES = ROOT / "exercises"            # exercises/NN_<lesson>/NN_exercises.ipynb
DEFAULT_TARGET = ROOT / "my-lessons"
RECORD = ".copied-from.json"           # lesson name -> sha256 of the committed file it came from


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def committed_lessons(source=LESSONS, exercises=None):
    """The committed notebooks a student gets: the lessons, and the exercises' student versions
    (never the instructor sources)."""
    exercises = EXERCISES if exercises is None else exercises
    return sorted(source.glob("*.ipynb")) + sorted(exercises.glob("[0-9][0-9]_*/*_exercises.ipynb"))


def copy_name(path, exercises=None):
    """Where a committed notebook goes in the student's folder: NN_x.ipynb or exercises/.../..."""
    exercises = EXERCISES if exercises is None else exercises
    if exercises in path.parents:
        return Path("exercises") / path.relative_to(exercises)
    return Path(path.name)


def trust(path):
    """Mark the notebook at `path` as trusted in Jupyter's signature database, as *Trust
    Notebook* would: it came from the committed lessons, so its outputs (movies, HTML) may show
    before it is run, and JupyterLab does not warn that it is untrusted. The file is not changed."""
    try:
        import nbformat
        from nbformat.sign import NotebookNotary
    except ImportError:                   # run by a Python without Jupyter: nothing to trust in
        return
    from jupyter_core.paths import jupyter_data_dir

    Path(jupyter_data_dir()).mkdir(parents=True, exist_ok=True)     # where the database lives
    notebook = nbformat.read(path, as_version=4)
    NotebookNotary().sign(notebook)


def load_record(target):
    path = target / RECORD
    return json.loads(path.read_text()) if path.exists() else {}


def save_record(target, record):
    (target / RECORD).write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")


def sync(target=DEFAULT_TARGET, source=LESSONS, exercises=None):
    """Copy the notebooks missing from `target`; return (copied, changed upstream) name lists."""
    target.mkdir(parents=True, exist_ok=True)
    record = load_record(target)
    copied, changed = [], []
    for lesson in committed_lessons(source, exercises):
        name = copy_name(lesson, exercises)
        copy = target / name
        key = name.as_posix()
        if not copy.exists():
            copy.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(lesson, copy)
            record[key] = digest(lesson)
            copied.append(key)
            trust(copy)
        elif record.get(key) not in (None, digest(lesson)):
            changed.append(key)
        elif record.get(key) == digest(copy):         # a copy still as it was handed out
            trust(copy)
    save_record(target, record)
    return copied, changed


def fresh(prefix, target=DEFAULT_TARGET, source=LESSONS, exercises=None):
    """Replace the student's copy of the notebook named `prefix`: a lesson number such as '03',
    or '03_exercises' for its exercises. Returns the name of the copy."""
    everything = committed_lessons(source, exercises)
    matches = [p for p in everything if p.stem == prefix or (p.name.startswith(prefix)
                                                            and "exercises" not in p.name)]
    if len(matches) != 1:
        names = ", ".join(p.stem for p in everything)
        raise SystemExit(f"LESSON={prefix!r} must match exactly one notebook; they are: {names}")
    lesson = matches[0]
    name = copy_name(lesson, exercises)
    target.mkdir(parents=True, exist_ok=True)
    copy = target / name
    if copy.exists():
        old = target / "old"
        old.mkdir(exist_ok=True)
        kept = old / f"{lesson.stem}-{time.strftime('%Y%m%d-%H%M%S')}.ipynb"
        shutil.move(copy, kept)
        print(f"your copy is kept as {kept.relative_to(target.parent)}")
    copy.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(lesson, copy)
    trust(copy)
    record = load_record(target)
    record[name.as_posix()] = digest(lesson)
    save_record(target, record)
    return name.as_posix()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("command", choices=["sync", "fresh"])
    parser.add_argument("lesson", nargs="?", help="for fresh: the lesson's number, e.g. 03")
    parser.add_argument("--target", type=Path, default=DEFAULT_TARGET)
    args = parser.parse_args(argv)
    if args.command == "fresh":
        if not args.lesson:
            parser.error("fresh needs a lesson number, e.g. `make fresh LESSON=03`")
        name = fresh(args.lesson, args.target)
        print(f"{args.target.name}/{name} is a fresh copy of the committed lesson")
        return
    copied, changed = sync(args.target)
    if copied:
        print(f"copied {len(copied)} lesson(s) into {args.target.name}/: {', '.join(copied)}")
    for name in changed:
        print(f"{name} has changed since you copied it; `make fresh LESSON={name[:2]}` gets the "
              f"new version (your copy goes to {args.target.name}/old/)", file=sys.stderr)


if __name__ == "__main__":
    main()
