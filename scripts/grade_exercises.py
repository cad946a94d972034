"""Grade a folder of handed-in exercise notebooks and write a CSV (`make grade SUBMISSIONS=dir`).

Layout: one folder per student, holding the notebooks they hand in, with their original names:

    SUBMISSIONS/ada/02_exercises.ipynb
    SUBMISSIONS/ada/03_exercises.ipynb
    SUBMISSIONS/grace/02_exercises.ipynb

Each notebook runs in its own sandbox (`lessons.sandbox`: bubblewrap, no network, read-only
files, limits on time, memory and processes). The grader sends the inputs in; the student's code
computes its answers there; only plain data come back. The checks of `lessons.checks` then judge
those data here, in this process, with the public seed and the hidden ones, and the rules
("without calling X") are judged from the notebook's syntax tree. A question scores its points
when every test passes, otherwise 0. One bad notebook (an endless loop, a dead process, too much
memory, no code at all) costs only that notebook's answers, with the reason in `note`.

The result, SUBMISSIONS/grades.csv (or --output), has one row per student, exercise notebook and
question, plus a row "total" per notebook: student, exercise, question, score, possible, note.
"""

import argparse
import csv
import importlib
import re
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from lessons import plain, sandbox  # noqa: E402
from lessons.feedback import HIDDEN_SEEDS, Hint  # noqa: E402
from lessons.rules import uses_in_notebook  # noqa: E402

SOURCES = ROOT / "exercises" / "instructor"
SEEDS = (0, *HIDDEN_SEEDS)
RETRIES = 2                     # re-runs without a cell that killed the process or hung


def questions_of(exercise):
    """[(question, points, check)] of an exercise notebook name such as '02_exercises'."""
    import nbformat

    source = SOURCES / f"{exercise}.ipynb"
    if not source.exists():
        return None
    module = importlib.import_module(f"lessons.checks.lesson{exercise[:2]}")
    found = []
    for cell in nbformat.read(source, as_version=4).cells:
        text = cell.source.strip()
        if cell.cell_type == "raw" and text.upper().startswith("# BEGIN QUESTION"):
            name = re.search(r"name:\s*(\w+)", text).group(1)
            points = float(re.search(r"points:\s*([\d.]+)", text).group(1))
            found.append((name, points, getattr(module, name)))
    return found


def request_for(questions):
    """The questions as the sandbox gets them: names, kinds, and the inputs of every seed."""
    return [{"name": name, "answer": check.answer, "kind": check.kind,
             "inputs": ({str(seed): [plain.to_plain(tuple(args)) for args in check.inputs(seed)]
                         for seed in SEEDS} if check.kind == "function" else {"0": None})}
            for name, _, check in questions]


def code_cells(path):
    """The code cells' sources of a handed-in notebook, or (None, reason)."""
    import nbformat

    try:
        notebook = nbformat.read(path, as_version=4)
    except Exception as error:                  # not JSON, not a notebook, unreadable
        return None, f"not a readable notebook ({type(error).__name__})"
    return [c.source for c in notebook.cells if c.cell_type == "code"], None


def run_in_sandbox(cells, questions, limits, hide):
    """Run the cells; re-run without a cell that killed the process or ran over the time."""
    skip, notes = set(), []
    for _ in range(RETRIES + 1):
        report = sandbox.run(cells, request_for(questions), limits, skip=skip, hide=hide)
        for cell in report.timed_out_cells():
            notes.append(f"code cell {cell + 1} ran over {limits.cell_seconds:g} s and was stopped")
        if report.status == "done":
            break
        reason = {"timeout": f"ran over the notebook's time limit ({limits.wall_seconds:g} s)",
                  "died": f"the process ended (exit code {report.exit_code})",
                  "too much output": "wrote too much output"}[report.status]
        if report.last_cell is None or report.last_cell in skip:
            notes.append(reason)
            break
        notes.append(f"{reason} in code cell {report.last_cell + 1}; graded without that cell")
        skip.add(report.last_cell)
    return report, notes


def judge(questions, cells, report):
    """[(question, score, possible, note)] from the sandbox's records, judged here."""
    records = report.records()
    rows = []
    for name, points, check in questions:
        note = ""
        try:
            uses = None
            if check.forbid:
                uses = uses_in_notebook(cells, check.answer, check.forbid)
                if uses is None and (name, "0") in records and \
                        records[(name, "0")].get("answer", {}).get("t") == "function":
                    raise Hint(f"`{check.answer}` is not defined with `def` in the notebook, so "
                               f"the rule of the question cannot be checked")
            for seed in SEEDS if check.kind == "function" else (0,):
                record = records.get((name, str(seed)))
                if record is None:
                    raise Hint("no answer came back (the notebook did not finish)")
                check.verdict(record, seed, uses)
            score = points
        except Hint as hint:
            score, note = 0.0, str(hint)
        except (plain.PlainDataError, KeyError, TypeError, ValueError) as error:
            score, note = 0.0, f"malformed answer data ({type(error).__name__})"
        rows.append((name, score, points, note[:300]))
    return rows


def grade(submissions, output, limits=None):
    limits = limits or sandbox.Limits()
    sandbox.check_available()
    notebooks = sorted(submissions.glob("*/*_exercises.ipynb"))
    if not notebooks:
        raise SystemExit(f"no submissions found: expected {submissions}/<student>/NN_exercises.ipynb")
    rows, totals, started = [], [], time.monotonic()
    for number, path in enumerate(notebooks, start=1):
        student, exercise = path.parent.name, path.stem
        begin = time.monotonic()
        questions = questions_of(exercise)
        if questions is None:
            print(f"[{number}/{len(notebooks)}] {student}/{path.name}: no such exercise, skipped",
                  flush=True)
            continue
        cells, problem = code_cells(path)
        notes = []
        if cells is None:
            results = [(name, 0.0, points, problem) for name, points, _ in questions]
        else:
            report, notes = run_in_sandbox(cells, questions, limits, hide=[submissions.resolve()])
            results = judge(questions, cells, report)
        for name, score, possible, note in results:
            rows.append([student, exercise, name, score, possible, note])
        score = sum(r[1] for r in results)
        possible = sum(r[2] for r in results)
        rows.append([student, exercise, "total", score, possible, "; ".join(notes)])
        totals.append(score / possible if possible else 0)
        print(f"[{number}/{len(notebooks)}] {student}/{path.name}: {score:g}/{possible:g} "
              f"({time.monotonic() - begin:.1f} s){'; ' + '; '.join(notes) if notes else ''}",
              flush=True)
    with open(output, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["student", "exercise", "question", "score", "possible", "note"])
        writer.writerows(rows)
    students = len({r[0] for r in rows})
    print(f"wrote {output}: {len(totals)} notebooks of {students} students in "
          f"{time.monotonic() - started:.0f} s; mean score {100 * sum(totals) / max(len(totals), 1):.0f}%")
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("submissions", type=Path)
    parser.add_argument("--output", type=Path)
    defaults = sandbox.Limits()
    parser.add_argument("--wall-seconds", type=float, default=defaults.wall_seconds,
                        help="time limit of one notebook (default %(default)s)")
    parser.add_argument("--cell-seconds", type=float, default=defaults.cell_seconds,
                        help="time limit of one cell (default %(default)s)")
    parser.add_argument("--memory-gb", type=float, default=defaults.memory_bytes / 2**30,
                        help="memory limit of the notebook's process (default %(default)s)")
    args = parser.parse_args(argv)
    limits = sandbox.Limits(wall_seconds=args.wall_seconds, cell_seconds=args.cell_seconds,
                            memory_bytes=int(args.memory_gb * 2**30))
    try:
        grade(args.submissions, args.output or args.submissions / "grades.csv", limits)
    except sandbox.SandboxUnavailable as error:
        raise SystemExit(f"make grade: {error}")


if __name__ == "__main__":
    sys.exit(main())
