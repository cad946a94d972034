"""Where each quatlib function and each prerequisite idea is first taught, and a check of the order.

`FUNCTIONS` maps every quatlib name the lessons call to the lesson that explains it (how it
works, or at least what it computes and why). `IDEAS` does the same for ideas from outside
quaternions that a lesson needs (numerical analysis, statistics): the lesson that defines them,
the phrase of that definition, and the words by which a lesson mentions them.
`tests/test_prerequisites.py` holds the lessons to this order.

**The rule for functions.** A lesson may call a quatlib function that `FUNCTIONS` places in a
*later* lesson only if it says, where it first calls it, what the function does and that the later
lesson explains it. Precisely: in the first code cell of the lesson whose code mentions
`quatlib.<name>` (or a name imported from quatlib), either a comment of that cell, or the nearest
markdown cell before it, must contain one *sentence* that

1. names the function: ```<name>``` or ```quatlib.<name>``` in backticks (a call such as
   ```quatlib.slerp(a, b, t)``` counts) in markdown, or ``quatlib.<name>`` in a comment;
2. contains ``lesson NN``, with NN the two-digit number of the lesson `FUNCTIONS` gives;
3. has at least `MIN_WORDS` words, so that it can say what the function does.

Consecutive comment lines are read as one text. Sentences end at ``.``, ``!`` or ``?`` followed by
white space, or at a blank line. Later calls in the same lesson need no sentence.

**The rule for ideas.** The lesson that teaches an idea contains its definition phrase, in the
first markdown cell of that lesson that mentions the idea, not counting its header cell (the idea
is defined where it is first used); no earlier lesson's markdown mentions the idea, unless in a sentence that contains
``lesson NN`` pointing to where it is taught.
"""

import ast
import json
import re
from pathlib import Path

MIN_WORDS = 8

# name: (lesson that teaches it, what it does)
FUNCTIONS = {
    "Quaternion": (0, "a quaternion as an object, with * as the Hamilton product"),
    "from_axis_angle": (0, "the unit quaternion of a turn by an angle about an axis"),
    "rotate": (0, "turns vectors by q v q^-1"),
    "identity": (0, "the quaternion 1, no rotation"),
    "canonical": (0, "the representative of q and -q whose first nonzero component is positive"),
    "format_quaternion": (1, "prints q as w + xi + yj + zk"),
    "multiply": (2, "the Hamilton product"),
    "norm": (2, "the length of a quaternion"),
    "normalize": (2, "divides a quaternion by its length"),
    "conjugate": (2, "negates the vector part"),
    "inverse": (2, "conjugate divided by the squared length"),
    "to_axis_angle": (3, "the axis and the angle in [0, pi] of a rotation"),
    "to_matrix": (4, "the rotation matrix M(q) for column vectors"),
    "from_matrix": (4, "the quaternion of a rotation matrix, largest component first"),
    "from_matrix_naive": (4, "the trace formula, which fails near 180 degrees"),
    "from_euler": (4, "the product of three axis-angle quaternions"),
    "to_euler": (4, "Euler angles read off the rotation matrix"),
    "dot": (5, "the 4D dot product"),
    "angle_between": (5, "the 3D angle of the turn from one orientation to another"),
    "lerp": (6, "the straight blend (1 - t) a + t b"),
    "nlerp": (6, "lerp, normalised"),
    "slerp": (6, "the great arc from a to b at constant speed"),
    "stereographic": (6, "draws unit quaternions as points of 3D space"),
    "exp": (7, "the quaternion exponential"),
    "log": (7, "the quaternion logarithm"),
    "power": (7, "q^t = exp(t log q)"),
    "to_rotation_vector": (7, "axis times angle"),
    "from_rotation_vector": (7, "the rotation with a given rotation vector"),
    "angular_velocity": (7, "the angular velocity of sampled orientations, by centred differences"),
    "integrate_angular_velocity": (7, "orientations from angular velocities, by exponential steps"),
    "align_signs": (8, "flips signs so that each quaternion has a non-negative dot product with the one before"),
    "interpolate": (8, "piecewise slerp, nlerp or squad through keys"),
    "squad_controls": (8, "squad's control quaternions"),
    "squad": (8, "one squad segment: nested slerps"),
    "splines": (10, "Bezier, Catmull-Rom and Kochanek-Bartels rotation splines"),
    "dual": (13, "dual quaternions for rigid motions: composition, screw interpolation, blending"),
    "look_at": (11, "the orientation that looks along a direction with a level horizon"),
    "swing_twist": (11, "splits a rotation into a swing and a twist about an axis"),
    "random": (11, "uniform random rotations"),
    "mean": (11, "Markley's average of orientations"),
}

# idea: (lesson that teaches it, definition phrase in its markdown, words that mention it)
IDEAS = {
    "machine epsilon": (2, "**machine epsilon**", ("machine epsilon",)),
    "order of accuracy": (7, "**order of accuracy**",
                          ("order of accuracy", "first-order", "second-order", "first order",
                           "second order")),
    "Euler's method": (7, "**Euler's method**", ("Euler's method",)),
    "midpoint rule": (7, "**midpoint rule**", ("midpoint rule",)),
    "Magnus expansion": (7, "*Magnus expansion*", ("Magnus",)),
    "p-value": (11, "**p-value**", ("p-value",)),
    "Kolmogorov-Smirnov test": (11, "**Kolmogorov-Smirnov test**", ("Kolmogorov", "KS test")),
}

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def lessons(folder=NOTEBOOKS):
    """{lesson number: list of (cell_type, source)} for the notebooks NN_*.ipynb in `folder`."""
    out = {}
    for path in sorted(Path(folder).glob("[0-9][0-9]_*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        out[int(path.name[:2])] = [(c["cell_type"], "".join(c["source"])) for c in cells]
    return out


def quatlib_names(source):
    """The quatlib names a code cell uses: `quatlib.x` attributes and names imported from quatlib."""
    names = set()
    for node in ast.walk(ast.parse(source)):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id == "quatlib"):
            names.add(node.attr)
        elif isinstance(node, ast.ImportFrom) and node.module and (
                node.module == "quatlib" or node.module.startswith("quatlib.")):
            if node.module == "quatlib":
                names.update(alias.name for alias in node.names)
            else:
                names.add(node.module.split(".")[1])
    return names


def sentences(text):
    """Split prose into sentences (line breaks inside a paragraph do not end one)."""
    out = []
    for paragraph in re.split(r"\n\s*\n", text):
        flat = " ".join(paragraph.split())
        out.extend(s for s in re.split(r"(?<=[.!?])\s+", flat) if s)
    return out


def comments(source):
    """The comments of a code cell, consecutive comment lines joined into one text each."""
    texts, current = [], []
    for line in source.split("\n"):
        found = re.search(r"#(.*)$", line) if "#" in line else None
        if found and line.strip().startswith("#"):
            current.append(found.group(1))
            continue
        if current:
            texts.append(" ".join(current))
            current = []
        if found:                                   # a comment after code on the same line
            texts.append(found.group(1))
    if current:
        texts.append(" ".join(current))
    return texts


def explains(sentence, name, lesson, markdown=True):
    """Does this sentence name `name`, point to `lesson` and say something (rule for functions)?"""
    if markdown:
        named = re.search(rf"`(quatlib\.)?{re.escape(name)}\b[^`]*`", sentence)
    else:
        named = re.search(rf"\bquatlib\.{re.escape(name)}\b", sentence)
    return bool(named and re.search(rf"\blesson {lesson:02d}\b", sentence, re.IGNORECASE)
                and len(sentence.split()) >= MIN_WORDS)


def function_violations(all_lessons, table=FUNCTIONS):
    """Problems with the order of functions, as sentences; [] when the lessons follow it."""
    problems = []
    for number, cells in sorted(all_lessons.items()):
        seen = set()
        for index, (kind, source) in enumerate(cells):
            if kind != "code":
                continue
            for name in sorted(quatlib_names(source) - seen):
                seen.add(name)
                if name not in table:
                    problems.append(f"lesson {number:02d}, cell {index}: quatlib.{name} is not in "
                                    "lessons/prerequisites.py FUNCTIONS")
                    continue
                taught = table[name][0]
                if taught <= number:
                    continue
                before = next((src for k, src in reversed(cells[:index]) if k == "markdown"), "")
                if any(explains(s, name, taught) for s in sentences(before)) or any(
                        explains(s, name, taught, markdown=False)
                        for text in comments(source) for s in sentences(text)):
                    continue
                problems.append(
                    f"lesson {number:02d}, cell {index}: calls quatlib.{name}, taught in lesson "
                    f"{taught:02d}, without a sentence naming `{name}` and 'lesson {taught:02d}' "
                    "that says what it does (in a comment or the markdown cell before)")
    return problems


def idea_violations(all_lessons, table=IDEAS):
    """Problems with the order of ideas, as sentences; [] when the lessons follow it."""
    problems = []
    for idea, (taught, phrase, words) in table.items():
        pattern = re.compile("|".join(re.escape(w) for w in words), re.IGNORECASE)
        cells = all_lessons.get(taught, [])
        first = next((src for kind, src in cells[1:]          # cell 0 is the lesson's header
                      if kind == "markdown" and pattern.search(src)), None)
        if first is None or phrase not in first:
            problems.append(f"{idea}: lesson {taught:02d} must define it ({phrase!r}) in the first "
                            "markdown cell that mentions it")
        for number, earlier in sorted(all_lessons.items()):
            if number >= taught:
                continue
            for index, (kind, source) in enumerate(earlier):
                if kind != "markdown":
                    continue
                for sentence in sentences(source):
                    if pattern.search(sentence) and not re.search(
                            rf"\blesson {taught:02d}\b", sentence, re.IGNORECASE):
                        problems.append(f"lesson {number:02d}, cell {index}: mentions {idea} "
                                        f"(taught in lesson {taught:02d}) without pointing there")
    return problems
