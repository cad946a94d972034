"""The machinery behind the exercise checks: collect what the student's code gives, then judge it.

Each question of `lessons.checks.lessonNN` is a `Check`, made by `function_check` (the student
writes a function) or `value_check` (the student sets a variable). Checking happens in two steps
that never share objects:

1. **collect**: the student's function is called on the question's inputs (made from a seed),
   or the variable is read, and every result is turned into plain data (`lessons.plain`);
2. **judge**: the plain data are turned back into numbers, arrays and strings and compared with
   the right answer, computed here from quatlib or an identity. A wrong result that matches a
   typical mistake raises `Hint` with a sentence that names the mistake; anything else raises
   `Hint` with what was expected.

In a student's kernel, `grader.check("q1")` runs both steps in the kernel (otter's test calls the
check). Under `make grade` the first step runs in a sandbox and the second in the grader's own
process (`scripts/grade_exercises.py`), with the rules ("without calling X", `lessons.rules`)
judged from the notebook's code. Hints never print the right answer of a predict or choose
question, and every exception of the student's code becomes a sentence, never a traceback.
"""

import ast
import contextlib
import inspect
import io
import textwrap
import warnings

import numpy as np

from . import plain
from .plain import ChangedInput, Function, Missing, Raised, Unsupported
from .rules import uses_in_function

HIDDEN_SEEDS = (1, 2)       # the seeds of the hidden tests; the public tests use seed 0
CATCH_ALL = "no typical mistake recognised"     # how the message starts when no hint applies


class Hint(AssertionError):
    """A message for the student: what is wrong and, where it is a known mistake, why."""

    def __init__(self, message):
        if message.endswith(("'", '"')):        # otter strips quotes from the ends of a message
            message += "."
        super().__init__(message)


# ---------------------------------------------------------------------------------------------
# Checks


class Check:
    """One question: how to collect the student's answer, and how to judge it."""

    def __init__(self, kind, answer, judge, inputs=None, forbid=()):
        self.kind, self.answer, self.judge = kind, answer, judge
        self.inputs, self.forbid = inputs, tuple(forbid)

    def __call__(self, value, seed=0):
        """Check the student's object (in the kernel): raise Hint unless it is right."""
        record = self.collect(value, seed)
        uses = None
        if self.forbid and callable(value):
            uses = sorted(set(uses_in_function(value, self.forbid)))
        self.verdict(record, seed, uses)

    # step 1: the student's side -----------------------------------------------------------
    def collect(self, value, seed, call=None):
        """Plain data of the answer: the variable, or the function's results on the inputs."""
        if self.kind == "value":
            return {"answer": plain.to_plain(value)}
        if value is None or not callable(value):
            answer = plain.to_plain(value) if value is not None else {"t": "none"}
            return {"answer": answer, "results": []}
        call = call or call_plain
        with quiet():                               # the student's prints and warnings
            results = [call(value, args) for args in inputs_for_student(self.inputs(seed))]
        return {"answer": {"t": "function", "blank": is_blank(value)}, "results": results}

    # step 2: the grader's side -----------------------------------------------------------
    def verdict(self, record, seed, uses):
        """Judge collected plain data; `uses` lists forbidden names the answer uses (or None)."""
        answer = plain.from_plain(record["answer"])
        if self.kind == "value":
            if isinstance(answer, Missing):
                raise Hint(f"`{self.answer}` is not defined: run the cell where you set it (keep "
                           f"its name, and check that the cell runs without an error)")
            if answer is None or answer is Ellipsis:
                raise Hint(f"not answered yet: set `{self.answer}` where the `...` is, run "
                           f"that cell (check that it runs without an error), then run this "
                           f"check again")
            self.judge(answer)
            return
        if isinstance(answer, Missing):
            raise Hint(f"`{self.answer}` is not defined: run the cell with `def {self.answer}(...)` "
                       f"first (keep the function's name)")
        if answer is Ellipsis or answer is None:
            raise Hint(f"not answered yet: write `def {self.answer}(...)` where the `...` is, "
                       f"run that cell, then run this check again")
        if not isinstance(answer, Function):
            raise Hint(f"`{self.answer}` must be a function (`def {self.answer}(...):`), "
                       f"not {describe(answer)}")
        if answer.blank:
            raise Hint(f"not answered yet: the body of `{self.answer}` is still `...`; write "
                       f"your code there, run the cell, then run this check again")
        if uses:
            names = ", ".join(f"`{name}`" for name in uses)
            raise Hint(f"write `{self.answer}` without {names}: the exercise practises the "
                       f"formula itself (your function, or a function it calls, uses it)")
        results = [plain.from_plain(r) for r in record["results"]]
        self.judge(Answers(self.answer, self.inputs(seed), results))


def function_check(answer, inputs, judge, forbid=()):
    """A question whose answer is a function `answer`, called on each of `inputs(seed)`."""
    return Check("function", answer, judge, inputs=inputs, forbid=forbid)


def value_check(answer, judge):
    """A question whose answer is the value of the variable `answer`."""
    return Check("value", answer, judge)


class Answers:
    """The inputs of a function question with the student's decoded results, in order."""

    def __init__(self, name, inputs, results):
        self.name, self.inputs, self.results = name, inputs, results

    def __iter__(self):
        return iter(zip(self.inputs, self.results))


def inputs_for_student(inputs):
    """Fresh copies of the inputs, as they would arrive in the sandbox (plain data round trip),
    so the student's code can neither see nor change the arrays the judge uses."""
    return [plain.from_plain(plain.to_plain(tuple(args))) for args in inputs]


@contextlib.contextmanager
def quiet():
    """While the student's function runs for a check: its prints and warnings go nowhere, so
    the check's output starts with the hint."""
    with contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings(), \
            np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        yield


def call_plain(function, args):
    """Call the student's function on `args`; its result or its exception as plain data, or
    a note that it changed one of its inputs in place."""
    before = [plain.to_plain(a) for a in args]
    try:
        result = function(*args)
    except Exception as error:                      # the student's code, any error
        return plain.raised(error)
    try:
        changed = [i for i, (a, b) in enumerate(zip(args, before)) if plain.to_plain(a) != b]
        if changed:
            return {"t": "changed_input", "index": changed[0]}
        return plain.to_plain(result)
    except Exception as error:                      # a value whose conversion raises
        return plain.raised(error)


def is_blank(function):
    """True if the function's body is still the `...` (or `pass`) of the student version."""
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(function)))
        node = next(n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.Lambda)))
    except (OSError, TypeError, SyntaxError, StopIteration):
        code = getattr(function, "__code__", None)
        return code is not None and not code.co_names and len(code.co_code) <= 8
    body = node.body if isinstance(node.body, list) else [node.body]
    for statement in body:
        if isinstance(statement, ast.Pass):
            continue
        if isinstance(statement, ast.Expr) and isinstance(statement.value, ast.Constant) and (
                statement.value.value is Ellipsis or isinstance(statement.value.value, str)):
            continue
        return False
    return True


# ---------------------------------------------------------------------------------------------
# Helpers for judges


def describe(value):
    """A few words for a value a student gave, for messages."""
    if value is None:
        return "None"
    if isinstance(value, Unsupported):
        return f"an object of type {value.type_name}"
    if isinstance(value, Function):
        return "a function"
    if isinstance(value, str):
        return f"the string {value!r}"
    if isinstance(value, bool):
        return f"the bool {value}"
    if isinstance(value, float):
        return f"the number {value:g}"
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    if isinstance(value, (list, tuple)):
        return f"a {type(value).__name__} of {len(value)} item{'s' if len(value) != 1 else ''}"
    return type(value).__name__


def shown(value, precision=4):
    """An input or result printed for a message."""
    if isinstance(value, (float, int, np.floating)):
        return f"{float(value):.{precision}g}"
    array = np.asarray(value, dtype=float)
    small = array.size > 0 and 0 < np.max(np.abs(array)) < 1e-2
    return np.array2string(array, precision=precision, suppress_small=not small)


def _numeric(value):
    """An array of floats from numbers, arrays and (nested) lists or tuples of numbers, or None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (float, int, np.ndarray)):
        return np.asarray(value, dtype=float)
    if isinstance(value, (list, tuple)):
        parts = [_numeric(v) for v in value]
        if any(p is None for p in parts):
            return None
        try:
            return np.array(parts, dtype=float)
        except ValueError:                      # ragged
            return None
    return None


def shape_of(value):
    """The shape of a student's value if it is numbers (ragged lists included: None), else None."""
    array = _numeric(value)
    return None if array is None else array.shape


SHAPE_WORDS = {(): "one number", (3,): "3 numbers", (4,): "4 numbers [w, x, y, z]",
               (3, 3): "a 3x3 matrix"}


def numbers(value, shape, what, raised_hint=None, nan_hint=None):
    """The student's value as a float array of `shape`, or a Hint that says what is wrong.

    `what` names the value in messages ("`hamilton_product(p, q)` for p = ..., q = ...").
    `raised_hint(raised)` may return a sentence for an exception of the student's code.
    """
    if isinstance(value, Raised):
        extra = raised_hint(value) if raised_hint else None
        message = value.message.rstrip(".")
        raise Hint(f"{what} raised {value.type_name}" + (f": {message}" if message else "")
                   + (f". {extra}" if extra else ". Run it yourself on that input to see where"))
    if isinstance(value, ChangedInput):
        raise Hint(f"{what} changed its input (argument {value.index + 1}) in place, for example "
                   f"with `q[1:] *= -1` or `b *= -1`: the caller's array changes too. Work on a "
                   f"copy (q = np.array(q, dtype=float)) or build a new array")
    if (tuple(shape) == (4,) and isinstance(value, (list, tuple)) and len(value) == 2
            and _numeric(value[1]) is not None and np.shape(_numeric(value[1])) == (3,)):
        raise Hint(f"{what} gave two things, a scalar and a vector: put them into one array of "
                   f"4 numbers, for example np.concatenate([[w], v])")
    if value is None:
        raise Hint(f"{what} gave None: a function without `return` gives None (did you forget "
                   f"`return ...` at the end?)")
    if value is Ellipsis:
        raise Hint(f"{what} gave `...`: replace the `...` with your answer")
    words = SHAPE_WORDS.get(tuple(shape), f"an array of shape {tuple(shape)}")
    array = _numeric(value)
    if array is None:
        raise Hint(f"{what} must give {words}; got {describe(value)}")
    if array.shape != tuple(shape):
        if array.size == int(np.prod(shape)) and array.size > 1:
            raise Hint(f"{what} must give {words} (shape {tuple(shape)}); got shape {array.shape}: "
                       f"the right numbers of values, arranged in the wrong shape (a nested list "
                       f"or a column?)")
        raise Hint(f"{what} must give {words} (shape {tuple(shape)}); got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        if not np.any(np.isnan(array)):
            raise Hint(f"{what} gave infinity: {shown(array)}; a division by zero?")
        raise Hint(f"{what} gave NaN: {shown(array)}; "
                   + (nan_hint or "a division of 0 by 0, or np.arccos of a number outside [-1, 1]?"))
    return array


def number(value, what, raised_hint=None, nan_hint=None):
    """The student's value as one float (a number, a numpy scalar or a 0-d array)."""
    if isinstance(value, (list, tuple)) and len(value) == 1:
        raise Hint(f"{what} must be one number, not a {type(value).__name__} holding it: drop "
                   f"the brackets")
    if isinstance(value, np.ndarray) and value.shape == (1,):
        raise Hint(f"{what} must be one number, not an array of shape (1,): take its element, "
                   f"for example with float(...) or x[0]")
    return float(numbers(value, (), what, raised_hint, nan_hint))


def close(a, b, atol):
    return np.shape(a) == np.shape(b) and np.allclose(a, b, atol=atol, rtol=0)


def close_rotation(a, b, atol):
    """a and b are the same rotation: a = b or a = -b (unit quaternions)."""
    return close(a, b, atol) or close(a, -np.asarray(b), atol)


def diagnose(given, expected, mistakes, context, atol=1e-9, same=None, reveal=True):
    """Raise Hint unless `given` matches `expected`.

    `mistakes`: (typical wrong result, message) pairs; the first that matches `given` names the
    mistake. `same(a, b)` decides matching (default: equal within `atol`). With reveal=False the
    catch-all message does not print the expected value (predict and choose questions).
    """
    same = same or (lambda a, b: close(a, b, atol))
    if same(given, expected):
        return
    for wrong, message in mistakes:
        if wrong is not None and np.shape(wrong) == np.shape(given) and same(given, wrong):
            raise Hint(f"{message} ({context})")
    if np.shape(given) == np.shape(expected) and np.allclose(given, expected, atol=3e-6, rtol=0):
        difference = float(np.max(np.abs(np.asarray(given, float) - np.asarray(expected, float))))
        raise Hint(f"almost, but only to about {difference:.0e} for {context}: computing in "
                   f"float32 (7 digits), a rounded constant, or an approximation?")
    if reveal:
        raise Hint(f"{CATCH_ALL} for {context}: expected {shown(expected)}, got {shown(given)}")
    raise Hint(f"{CATCH_ALL} ({context}): {shown(given)} is not it; reread the section the "
               f"question names")


def name_the_mistake(given, mistakes, atol):
    """Raise Hint with the message of the first typical wrong value that `given` matches."""
    for wrong, message in mistakes:
        if np.shape(wrong) == np.shape(given) and np.allclose(given, wrong, atol=atol, rtol=0):
            raise Hint(message)


def check_choice(choice, name, correct, why_not):
    """A multiple-choice answer: `correct` is the right letter, `why_not` explains the others."""
    if not isinstance(choice, str):
        raise Hint(f"`{name}` must be a letter in quotes, such as \"a\"; got {describe(choice)}")
    letter = choice.strip().lower().rstrip(".").strip("()").strip()
    if letter == correct:
        return
    if letter in why_not:
        raise Hint(f"({letter}) is not right: {why_not[letter]}")
    raise Hint(f"`{name}` must be one of the letters {', '.join(sorted([correct, *why_not]))}, "
               f"in quotes; got {choice!r}")


def random_unit_quaternions(seed, n):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)
