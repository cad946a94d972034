"""Rules such as "without calling quatlib.multiply", decided from what the code does.

A rule names the forbidden things by their dotted names: a function ("quatlib.multiply"), a
class ("quatlib.Quaternion") or a whole module ("quatlib.interpolation", or "quatlib" for all of
quatlib). An answer breaks the rule if its function, or a function of the student's own that it
uses, *loads* one of them: calls it, passes it on, imports it, under its own name or an alias
(`from quatlib import slerp as s`, `s = quatlib.slerp`, `import quatlib as ql; ql.slerp`,
`getattr(quatlib, "slerp")`). Names are resolved, never matched as text, so comments,
docstrings, the function's own name (`def quaternion_to_matrix`) and `np.multiply` never count.

Two ways in, one analysis:

- `uses_in_function(function, forbidden)`: in the student's kernel, from the live function
  (its source as IPython keeps it, and its globals to resolve names);
- `uses_in_notebook(cells, name, forbidden)`: in the grader, from the notebook's code alone
  (aliases resolved from the cells' imports and assignments; nothing of the student's runs).
"""

import ast
import builtins
import importlib
import inspect
import textwrap
import types

# Only these packages are imported to resolve a student's names in the grader.
RESOLVABLE = ("quatlib", "numpy")


def _resolve_dotted(dotted):
    """The object a dotted name such as 'quatlib.splines.bezier' refers to (None if none)."""
    parts = dotted.split(".")
    if parts[0] not in RESOLVABLE:
        return None
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attribute in parts[cut:]:
            obj = getattr(obj, attribute, None)
            if obj is None:
                return None
        return obj
    return None


def _module_name(obj):
    if isinstance(obj, types.ModuleType):
        return obj.__name__
    return getattr(obj, "__module__", None) or ""


def is_forbidden(obj, forbidden):
    """The forbidden dotted name that `obj` is, or lies in (None if it is allowed)."""
    if obj is None:
        return None
    for dotted in forbidden:
        target = _resolve_dotted(dotted)
        if target is None:
            continue
        if obj is target:
            return dotted
        if isinstance(target, types.ModuleType):
            name = _module_name(obj)
            if isinstance(name, str) and (name == target.__name__ or name.startswith(target.__name__ + ".")):
                return dotted
    return None


class _Scope:
    """Names bound in a piece of code: name -> an object, or an AST node (a student's def)."""

    def __init__(self, lookup, parent=None):
        self.lookup, self.parent, self.bound = lookup, parent, {}

    def get(self, name):
        if name in self.bound:
            return self.bound[name]
        if self.parent is not None:
            return self.parent.get(name)
        return self.lookup(name)


def _value_of(node, scope):
    """The object an expression (a name, an attribute chain, getattr(x, 'name')) refers to."""
    if isinstance(node, ast.Name):
        return scope.get(node.id)
    if isinstance(node, ast.Attribute):
        base = _value_of(node.value, scope)
        if isinstance(base, (types.ModuleType, type)) or callable(base):
            return getattr(base, node.attr, None)
        return None
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "getattr"
            and len(node.args) >= 2 and isinstance(node.args[1], ast.Constant)
            and isinstance(node.args[1].value, str)):
        base = _value_of(node.args[0], scope)
        return getattr(base, node.args[1].value, None) if base is not None else None
    return None


def _bind_imports_and_aliases(statements, scope, import_module):
    """Record `import`, `from ... import` and `name = <attribute chain>` bindings in `scope`."""
    for node in statements:
        for sub in ast.walk(node) if not isinstance(node, (ast.FunctionDef, ast.Lambda)) else []:
            if isinstance(sub, ast.Import):
                for alias in sub.names:
                    top = alias.name.split(".")[0]
                    module = import_module(alias.name if alias.asname else top)
                    scope.bound[alias.asname or top] = module
            elif isinstance(sub, ast.ImportFrom) and sub.module and sub.level == 0:
                module = import_module(sub.module)
                for alias in sub.names:
                    value = getattr(module, alias.name, None) if module is not None else None
                    if value is None and module is not None:
                        value = import_module(f"{sub.module}.{alias.name}")
                    scope.bound[alias.asname or alias.name] = value
            elif isinstance(sub, ast.Assign) and len(sub.targets) == 1 and isinstance(sub.targets[0], ast.Name):
                value = _value_of(sub.value, scope)
                if value is not None:
                    scope.bound[sub.targets[0].id] = value
                elif isinstance(sub.value, ast.Lambda):
                    scope.bound[sub.targets[0].id] = sub.value
                else:
                    scope.bound[sub.targets[0].id] = None       # something else: not an alias


def _safe_import(name):
    return _resolve_dotted(name) if name.split(".")[0] in RESOLVABLE else None


def _uses(function_node, scope, forbidden, visit_function, seen):
    """Forbidden dotted names that the code of `function_node` loads."""
    local = _Scope(lambda name: None, parent=scope)
    body = function_node.body if isinstance(function_node.body, list) else [function_node.body]
    local.bound.update(dict.fromkeys(_local_names(function_node)))   # they shadow the globals
    _bind_imports_and_aliases(body, local, _safe_import)
    found = []
    for node in ast.walk(function_node):
        if _looks_up_by_name(node):
            found.append(RUN_TIME_LOOKUP)
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for alias in node.names:
                hit = is_forbidden(_resolve_dotted(f"{node.module}.{alias.name}"), forbidden)
                if hit:
                    found.append(hit)
        if isinstance(node, (ast.Name, ast.Attribute, ast.Call)) and (
                not isinstance(node, ast.Name) or isinstance(node.ctx, ast.Load)):
            value = _value_of(node, local)
            hit = is_forbidden(value, forbidden)
            if hit:
                found.append(hit)
            elif value is not None and id(value) not in seen:
                seen.add(id(value))
                found += visit_function(value, forbidden, seen)
    return found


def _local_names(function_node):
    """Parameters and names assigned anywhere in the function (Python makes them local)."""
    arguments = function_node.args
    names = {a.arg for a in [*arguments.posonlyargs, *arguments.args, *arguments.kwonlyargs]}
    names |= {a.arg for a in (arguments.vararg, arguments.kwarg) if a is not None}
    body = function_node.body if isinstance(function_node.body, list) else [function_node.body]
    declared_global = {name for node in ast.walk(function_node) if isinstance(node, (ast.Global, ast.Nonlocal))
                       for name in node.names}
    for statement in body:
        for node in ast.walk(statement):
            if isinstance(node, ast.Name) and isinstance(node.ctx, (ast.Store, ast.Del)):
                names.add(node.id)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(node.name)
    return names - declared_global


RUN_TIME_LOOKUP = "a run-time lookup by name (vars, globals, importlib, sys.modules, eval)"
_LOOKUPS = {"vars", "globals", "locals", "eval", "exec", "__import__"}


def _looks_up_by_name(node):
    """A call or a name that can reach any function from a string: `vars(quatlib)["du" + "al"]`,
    `importlib.import_module(...)`, `sys.modules[...]`, `eval(...)`, `getattr(x, name)` with a
    name that is not a constant. Where a rule forbids something, these count as using it."""
    if isinstance(node, ast.Call):
        function = node.func
        if isinstance(function, ast.Name) and function.id in _LOOKUPS:
            return True
        if isinstance(function, ast.Attribute) and function.attr == "import_module":
            return True
        if (isinstance(function, ast.Name) and function.id == "getattr" and len(node.args) >= 2
                and not isinstance(node.args[1], ast.Constant)):
            return True
    return isinstance(node, ast.Attribute) and node.attr == "modules" and \
        isinstance(node.value, ast.Name) and node.value.id == "sys"


def _function_node(source, name=None):
    """The first def (or lambda) in `source`, or the def called `name`."""
    tree = ast.parse(textwrap.dedent(source))
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and name in (None, node.name):
            return node
        if isinstance(node, ast.Lambda) and name is None:
            return node
    return None


def uses_in_function(function, forbidden, seen=None):
    """Forbidden dotted names used by a live function (or a student's function it calls)."""
    seen = set() if seen is None else seen
    if is_forbidden(function, forbidden):
        return [is_forbidden(function, forbidden)]
    if not isinstance(function, types.FunctionType):
        return []
    globals_ = function.__globals__
    if globals_.get("__name__") not in ("__main__", None) and "__file__" in globals_:
        return []                          # a library's function, not the student's own code

    def lookup(name):
        if name in globals_:
            return globals_[name]
        return getattr(builtins, name, None)

    try:
        node = _function_node(inspect.getsource(function),
                              None if function.__name__ == "<lambda>" else function.__name__)
    except (OSError, TypeError, SyntaxError):
        node = None
    if node is None:
        return _uses_in_code(function.__code__, lookup, forbidden)
    return _uses(node, _Scope(lookup), forbidden, uses_in_function, seen)


def _uses_in_code(code, lookup, forbidden):
    """Without source (a function made by exec): the names its code object loads."""
    found = []
    for name in code.co_names:
        hit = is_forbidden(lookup(name), forbidden)
        if hit:
            found.append(hit)
    modules = [lookup(name) for name in code.co_names if isinstance(lookup(name), types.ModuleType)]
    for module in modules:
        for name in code.co_names:
            hit = is_forbidden(getattr(module, name, None), forbidden)
            if hit:
                found.append(hit)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            found += _uses_in_code(const, lookup, forbidden)
    return found


def uses_in_notebook(cells, name, forbidden):
    """Forbidden dotted names used by the function `name` defined in a notebook's code cells.

    `cells` are the code cells' sources, in order. Returns None if no cell defines `name` with
    `def` (or as a lambda), otherwise the list of forbidden names it uses (empty: the rule holds).
    IPython's magics and shell lines are skipped; a cell that does not parse is skipped.
    """
    trees = []
    for source in cells:
        lines = [line for line in source.splitlines() if not line.lstrip().startswith(("%", "!"))]
        try:
            trees.append(ast.parse("\n".join(lines)))
        except SyntaxError:
            continue
    scope = _Scope(lambda n: getattr(builtins, n, None))
    definitions = {}
    for tree in trees:
        _bind_imports_and_aliases(tree.body, scope, _safe_import)
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                definitions[node.name] = node
                scope.bound[node.name] = node
            elif (isinstance(node, ast.Assign) and len(node.targets) == 1
                  and isinstance(node.targets[0], ast.Name)):
                if isinstance(node.value, ast.Lambda):
                    definitions[node.targets[0].id] = node.value
                    scope.bound[node.targets[0].id] = node.value
                elif _value_of(node.value, scope) is not None:
                    definitions[node.targets[0].id] = _value_of(node.value, scope)
                else:
                    definitions.pop(node.targets[0].id, None)
    target = definitions.get(name)
    if target is None:
        return None
    if not isinstance(target, ast.AST):
        hit = is_forbidden(target, forbidden)
        return [hit] if hit else []

    def visit(value, forbidden_, seen):
        if isinstance(value, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            return _uses(value, scope, forbidden_, visit, seen)
        return []

    return _uses(target, scope, forbidden, visit, {id(target)})
