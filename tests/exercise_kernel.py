"""Run exercise answers the way a student's JupyterLab does: cells in a live kernel (nbclient),
in a copy of the student's folder, with `grader.check` from the notebook's first cell.

Each answer is its own cell, so `inspect` can read its source as in a real kernel, and the
check is the notebook's own `grader.check("qN")`, followed by the hidden seeds' checks.
"""

import json
import shutil
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import build_exercises  # noqa: E402

VERDICT = """\
import json as _json
from lessons.feedback import HIDDEN_SEEDS as _seeds
from lessons.checks import lesson{lesson} as _module
_feedback = grader.check("{question}")
_hidden = []
for _seed in _seeds:
    try:
        getattr(_module, "{question}")(globals().get(_module.{question}.answer), seed=_seed)
        _hidden.append(None)
    except AssertionError as _error:
        _hidden.append(str(_error))
print("VERDICT " + _json.dumps({{"text": repr(_feedback), "passed": _feedback.passed,
                                "hint": _feedback.hint, "hidden": _hidden}}))
"""


def student_notebook(lesson):
    (path,) = (ROOT / "exercises").glob(f"{lesson}_*/{lesson}_exercises.ipynb")
    return path


def instructor_source(lesson):
    return ROOT / "exercises" / "instructor" / f"{lesson}_exercises.ipynb"


def run_answers(lesson, answers, workdir):
    """Run (question, answer source) pairs in one kernel; a verdict dict for each, in order.

    The verdict: "text" (what the student sees under the check cell), "passed", "hint" and
    "hidden" (the hidden seeds' messages, None where they pass).
    """
    student = student_notebook(lesson)
    folder = Path(workdir) / student.parent.name
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(student.parent, folder)
    notebook = nbformat.read(student, as_version=4)
    first = next(c for c in notebook.cells if c.cell_type == "code")
    cells = [nbformat.v4.new_code_cell(first.source)]
    for question, source in answers:
        cells.append(nbformat.v4.new_code_cell(source))
        cells.append(nbformat.v4.new_code_cell(VERDICT.format(lesson=lesson, question=question)))
    notebook.cells = cells
    path = folder / student.name
    nbformat.write(notebook, path)
    runner = nbformat.read(path, as_version=4)
    NotebookClient(runner, timeout=120, kernel_name="python3", allow_errors=True,
                   resources={"metadata": {"path": str(folder)}}).execute()
    verdicts = []
    for index in range(len(answers)):
        cell = runner.cells[2 + 2 * index]
        text = "".join(o.get("text", "") for o in cell.outputs if o.get("name") == "stdout")
        errors = [o for o in cell.outputs if o.output_type == "error"]
        line = [l for l in text.splitlines() if l.startswith("VERDICT ")]
        if errors or not line:
            answer_errors = [o for o in runner.cells[1 + 2 * index].outputs if o.output_type == "error"]
            verdicts.append({"text": "", "passed": False, "hint": "", "hidden": [],
                             "error": (errors or answer_errors or [{"ename": "no verdict"}])[0].get("ename")})
            continue
        verdicts.append(json.loads(line[0][len("VERDICT "):]))
    return verdicts


def reference_answers(lesson):
    """[(question, reference answer source)] of a lesson's exercises."""
    sources = build_exercises.reference_answers(instructor_source(lesson))
    return [(f"q{i + 1}", source) for i, source in enumerate(sources)]
