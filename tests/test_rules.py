"""Rules like "without calling quatlib.slerp" are decided from what the code loads, the same way
in the student's kernel (a live function) and in the grader (the notebook's code alone)."""

import linecache

import pytest

from lessons.rules import uses_in_function, uses_in_notebook

SETUP = """import numpy as np
import quatlib
s = quatlib.slerp
from quatlib import slerp as sl
import quatlib as ql
h = lambda a, b: quatlib.multiply(a, b)"""

CASES = [
    ("a local name that shadows an alias", "def f(a, b, t):\n    s = 1.0\n    return s * a", []),
    ("a module-level alias", "def f(a, b, t):\n    return s(a, b, t)", ["quatlib.slerp"]),
    ("an imported alias, and a comment", "def f(a, b, t):\n    return sl(a, b, t)  # no quatlib.slerp",
     ["quatlib.slerp"]),
    ("a docstring and np.multiply", "def f(a, b, t):\n    '''like quatlib.slerp'''\n"
                                    "    return np.multiply(a, t)", []),
    ("the module under another name", "def f(a, b, t):\n    return ql.slerp(a, b, t)", ["quatlib.slerp"]),
    ("an import inside", "def f(a, b, t):\n    from quatlib import slerp as z\n    return z(a, b, t)",
     ["quatlib.slerp"]),
    ("a submodule", "def f(a, b, t):\n    import quatlib.interpolation as qi\n"
                    "    return qi.slerp(a, b, t)", ["quatlib.slerp"]),
    ("getattr", "def f(a, b, t):\n    return getattr(quatlib, 'slerp')(a, b, t)", ["quatlib.slerp"]),
    ("through a helper of the student's", "def helper(a, b, t):\n    return quatlib.slerp(a, b, t)\n"
                                          "def f(a, b, t):\n    return helper(a, b, t)", ["quatlib.slerp"]),
    ("the forbidden name inside another name", "def slerp_formula(a, b, t):\n    return a\n"
                                               "def f(a, b, t):\n    return slerp_formula(a, b, t)", []),
    ("the function itself", "f = quatlib.slerp", ["quatlib.slerp"]),
    ("a lambda", "f = lambda a, b, t: quatlib.slerp(a, b, t)", ["quatlib.slerp"]),
    ("an allowed helper lambda", "def f(a, b, t):\n    return h(a, b)", []),
]


@pytest.mark.parametrize("name, source, expected", CASES, ids=[c[0] for c in CASES])
def test_kernel_and_grader_agree(name, source, expected):
    assert sorted(set(uses_in_notebook([SETUP, source], "f", ("quatlib.slerp",)) or [])) == expected
    namespace = {"__name__": "__main__"}
    exec(SETUP, namespace)
    filename = f"<cell {abs(hash(source))}>"
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    exec(compile(source, filename, "exec"), namespace)
    assert sorted(set(uses_in_function(namespace["f"], ("quatlib.slerp",)))) == expected


def test_a_whole_package_can_be_forbidden():
    assert uses_in_notebook(["import quatlib", "def f(q):\n    return quatlib.normalize(q)"], "f",
                            ("quatlib",)) == ["quatlib"] * 2   # the module and its function
    assert uses_in_notebook(["import numpy as np", "def f(q):\n    return q / np.linalg.norm(q)"],
                            "f", ("quatlib",)) == []


def test_a_function_without_def_is_reported_as_missing():
    assert uses_in_notebook(["x = 1"], "f", ("quatlib.slerp",)) is None


@pytest.mark.parametrize("body", [
    "return vars(quatlib)['sl' + 'erp'](a, b, t)",
    "import importlib\n    return importlib.import_module('quatlib').slerp(a, b, t)",
    "import sys\n    return sys.modules['quatlib'].slerp(a, b, t)",
    "return eval('quatlib.sl' + 'erp')(a, b, t)",
    "name = 'slerp'\n    return getattr(quatlib, name)(a, b, t)",
])
def test_lookups_by_name_count_as_using_what_is_forbidden(body):
    source = f"def f(a, b, t):\n    {body}"
    assert uses_in_notebook([SETUP, source], "f", ("quatlib.slerp",)), body
