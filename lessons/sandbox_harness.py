"""Runs one handed-in exercise notebook inside the grading sandbox (started by lessons.sandbox).

It reads a request (JSON) on standard input: the notebook's code cells, and for each question
the name of the answer and, for function questions, the inputs per seed as plain data. It runs
the cells in order in an IPython shell (so `inspect` can read the student's sources, as in a
kernel), each cell with a time limit, then reads each answer: a variable's value, or the
function's results on every input, each call with a time limit. It writes JSON lines to the
file descriptor given as its argument: {"cell": k} before cell k runs, {"cell_done": k, ...} after it, one
{"question": ..., "seed": ..., "record": ...} per question and seed, and {"done": true}.

Nothing here decides a grade: the grader reads these lines and judges them in its own process.
Whatever the student's code prints goes nowhere. A student's code can of course change this
process (it runs in it); that is why only data come out and why nothing here is trusted.
"""

import json
import os
import resource
import signal
import sys
import types


class TimeLimit(BaseException):
    """A cell or a call ran over its time (a BaseException, so `except Exception` misses it)."""


def _alarm(signum, frame):
    raise TimeLimit()


def _drop_privileges():
    """As root inside the sandbox: become nobody, with no groups and no capabilities."""
    if os.getuid() == 0:
        os.setgroups([])
        os.setgid(65534)
        os.setuid(65534)


def _limits(request):
    limits = request["limits"]
    for kind, value in ((resource.RLIMIT_AS, limits["memory_bytes"]),
                        (resource.RLIMIT_CPU, limits["cpu_seconds"]),
                        (resource.RLIMIT_FSIZE, limits["file_bytes"]),
                        (resource.RLIMIT_NPROC, limits["processes"])):
        resource.setrlimit(kind, (value, value))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def _fake_otter():
    """The notebooks' first cell makes `grader = Notebook(...)`: a stand-in that checks nothing
    (grades are decided outside), so that no otter code runs in the sandbox."""
    class Notebook:
        def __init__(self, *args, **kwargs):
            pass

        def check(self, *args, **kwargs):
            return None

        def __getattr__(self, name):
            return lambda *args, **kwargs: None

    for name in ("otter", "lessons.exercise_notebook"):
        module = types.ModuleType(name)
        module.Notebook = Notebook
        sys.modules[name] = module


def main():
    from IPython.core.interactiveshell import InteractiveShell

    from lessons.feedback import call_plain, is_blank
    from lessons.plain import from_plain, raised, to_plain

    out = os.fdopen(int(sys.argv[1]), "w", buffering=1)
    request = json.loads(sys.stdin.read())
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    if not os.environ.get("QUATLIB_SANDBOX_DEBUG"):
        os.dup2(devnull, 2)
    _drop_privileges()
    _limits(request)
    _fake_otter()
    me = os.getpid()

    def emit(record):
        if os.getpid() == me:                   # never from a process the student forked
            out.write(json.dumps(record) + "\n")

    shell = InteractiveShell.instance(history_length=0)
    shell.history_manager.enabled = False
    signal.signal(signal.SIGALRM, _alarm)
    cell_seconds = request["limits"]["cell_seconds"]
    call_seconds = request["limits"]["call_seconds"]
    skip = set(request.get("skip", []))
    for index, source in enumerate(request["cells"]):
        if index in skip:
            continue
        emit({"cell": index})
        signal.setitimer(signal.ITIMER_REAL, cell_seconds)
        timed_out = False
        try:
            result = shell.run_cell(source, store_history=False, silent=True)
            error = result.error_in_exec or result.error_before_exec
            timed_out = isinstance(error, TimeLimit)
        except TimeLimit:
            timed_out = True
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        emit({"cell_done": index, "timed_out": timed_out})

    namespace = shell.user_ns

    def timed_call(function, args):
        signal.setitimer(signal.ITIMER_REAL, call_seconds)
        try:
            return call_plain(function, args)
        except TimeLimit:
            return {"t": "raised", "type": "TimeLimit",
                    "message": f"ran over {call_seconds:g} s (an endless loop?)"}
        except BaseException as error:          # SystemExit, KeyboardInterrupt from the student
            return raised(error)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)

    for question in request["questions"]:
        name = question["answer"]
        value = namespace.get(name, _MISSING)
        for seed, inputs in question.get("inputs", {"0": None}).items():
            if value is _MISSING:
                record = {"answer": {"t": "missing"}, "results": []}
            elif question["kind"] == "value" or not callable(value):
                try:
                    answer = to_plain(value)
                except BaseException as error:      # a value whose conversion raises
                    answer = {"t": "unsupported", "type": type(value).__name__}
                record = {"answer": answer, "results": []} if question["kind"] != "value" \
                    else {"answer": answer}
            else:
                try:
                    blank = is_blank(value)
                except BaseException:
                    blank = False
                args_list = [from_plain(args) for args in inputs]
                record = {"answer": {"t": "function", "blank": blank},
                          "results": [timed_call(value, tuple(args)) for args in args_list]}
            emit({"question": question["name"], "seed": seed, "record": record})
    emit({"done": True})
    out.flush()
    os._exit(0)


_MISSING = object()

if __name__ == "__main__":
    main()
