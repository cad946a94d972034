"""A sandbox for one handed-in notebook: bubblewrap, resource limits, plain data out.

`run(cells, questions, limits)` starts `lessons/sandbox_harness.py` inside bubblewrap (`bwrap`,
Debian's package `bubblewrap`) and returns what it reported. The sandbox has

- no network (its own network namespace, with only its own loopback);
- its own process and IPC namespaces, killed as a whole when it ends or runs over time;
- the whole filesystem read-only, with the user's home, /root, /tmp, the repository and the
  submissions hidden behind empty directories; only Python's own installation, the virtual
  environment, and the repository's `quatlib/` and `lessons/` are visible again (read-only);
  a small private /tmp (a tmpfs of `limits.scratch_bytes`) is the only writable place;
- when started as root, the student's code runs as `nobody` without capabilities;
- limits on memory (address space), CPU time, file size and processes (setrlimit), on each
  cell's and each call's time (an alarm), and on the whole notebook's wall time (killed).

It does not protect against: reading world-readable files outside the hidden directories
(system files such as /etc/passwd), using CPU and memory up to the limits, a kernel bug, or a
student whose code computes a right answer by some other means than the one the question asks
for (the syntax-tree rules see only the answer's own functions).
"""

import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HARNESS = ROOT / "lessons" / "sandbox_harness.py"
MAX_REPORT = 50_000_000            # bytes of JSON lines read back at most


@dataclass
class Limits:
    wall_seconds: float = 180.0      # the whole notebook
    cell_seconds: float = 60.0       # one cell
    call_seconds: float = 10.0       # one call of a student's function
    cpu_seconds: int = 150
    memory_bytes: int = 3 * 2**30
    file_bytes: int = 64 * 2**20
    scratch_bytes: int = 256 * 2**20
    processes: int = 16


class SandboxUnavailable(RuntimeError):
    """bubblewrap is missing or cannot create its namespaces here."""


def _needed_paths():
    """Directories the harness needs: Python's installation, the venv, quatlib and lessons."""
    paths = {Path(sys.base_prefix), Path(sys.prefix), Path(sys.exec_prefix),
             ROOT / "quatlib", ROOT / "lessons"}
    executable = Path(sys.executable)
    paths.add(executable.parent)
    paths.add(executable.resolve().parent.parent)
    paths = sorted({p.resolve() for p in paths if p.exists()})
    return [p for p in paths if not any(other in p.parents for other in paths)]


def _hidden_paths(extra=()):
    home = Path(os.path.expanduser("~"))
    hidden = {Path("/root"), Path("/home"), Path("/tmp"), Path("/var/tmp"), home, ROOT,
              *map(Path, extra)}
    return sorted({p.resolve() for p in hidden if p.exists()}, key=lambda p: len(p.parts))


def command(limits, hide=()):
    """The bwrap command line (a list) that starts the harness."""
    bwrap = shutil.which("bwrap")
    if bwrap is None:
        raise SandboxUnavailable("bubblewrap (bwrap) is not installed: `apt-get install "
                                 "bubblewrap` on Debian or Ubuntu; make grade needs it")
    args = [bwrap, "--ro-bind", "/", "/", "--dev", "/dev", "--proc", "/proc"]
    hidden = _hidden_paths(hide)
    for path in hidden:
        if path == Path("/tmp"):
            args += ["--perms", "1777", "--size", str(limits.scratch_bytes), "--tmpfs", "/tmp"]
        else:
            args += ["--tmpfs", str(path)]
    made = set()
    for path in _needed_paths():
        for parent in reversed(path.parents):
            if any(parent == h or h in parent.parents for h in hidden) and parent not in made \
                    and parent not in hidden:
                args += ["--dir", str(parent)]
                made.add(parent)
        args += ["--ro-bind", str(path), str(path)]
    args += ["--unshare-ipc", "--unshare-pid", "--unshare-net", "--unshare-uts",
             "--unshare-cgroup-try", "--die-with-parent", "--new-session", "--chdir", "/tmp",
             "--setenv", "HOME", "/tmp", "--setenv", "IPYTHONDIR", "/tmp/.ipython", "--setenv", "PYTHONPATH", str(ROOT),
             "--setenv", "OPENBLAS_NUM_THREADS", "1", "--setenv", "OMP_NUM_THREADS", "1",
             "--setenv", "MPLBACKEND", "Agg", "--setenv", "PYTHONDONTWRITEBYTECODE", "1"]
    if os.geteuid() != 0:
        args += ["--unshare-user"]
    return args + ["--", sys.executable, str(HARNESS)]


def check_available():
    """Raise SandboxUnavailable with the reason if a sandbox cannot start here."""
    try:
        result = subprocess.run(command(Limits())[:-3] + ["--", "/bin/true"], capture_output=True,
                                text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise SandboxUnavailable(f"bubblewrap could not start: {error}") from None
    if result.returncode != 0:
        raise SandboxUnavailable(
            f"bubblewrap cannot create its namespaces here ({result.stderr.strip()}). On Ubuntu "
            f"24.04 and later, unprivileged user namespaces are restricted by AppArmor: run make "
            f"grade as root (sudo), or allow them (see the README's grading section)")


@dataclass
class Report:
    """What came back from one run: the JSON lines, how it ended, and in which cell."""
    lines: list
    status: str                  # "done", "timeout", "died", "too much output"
    exit_code: int | None
    last_cell: int | None        # the cell that was running when it ended (None if none)
    seconds: float

    def records(self):
        """{(question, seed): record} of the questions answered before the end."""
        return {(line["question"], str(line["seed"])): line["record"] for line in self.lines
                if isinstance(line, dict) and "question" in line and "record" in line}

    def timed_out_cells(self):
        return [line["cell_done"] for line in self.lines
                if isinstance(line, dict) and line.get("timed_out") and "cell_done" in line]


def run(cells, questions, limits=None, skip=(), hide=()):
    """Run the notebook's `cells` in a sandbox and collect the answers to `questions`."""
    limits = limits or Limits()
    request = json.dumps({"cells": cells, "questions": questions, "limits": asdict(limits),
                          "skip": sorted(skip)})
    read_end, write_end = os.pipe()
    with tempfile.TemporaryFile() as stdin:
        stdin.write(request.encode())
        stdin.seek(0)
        start = time.monotonic()
        process = subprocess.Popen(command(limits, hide) + [str(write_end)], stdin=stdin,
                                   stdout=subprocess.DEVNULL,
                                   stderr=None if os.environ.get("QUATLIB_SANDBOX_DEBUG") else subprocess.DEVNULL,
                                   pass_fds=(write_end,), start_new_session=True)
    os.close(write_end)
    chunks, size, status = [], 0, None
    deadline = start + limits.wall_seconds
    with os.fdopen(read_end, "rb") as report:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                status = "timeout"
                break
            ready, _, _ = select.select([report], [], [], min(left, 1.0))
            if not ready:
                continue
            chunk = os.read(report.fileno(), 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
            if size > MAX_REPORT:
                status = "too much output"
                break
    if status is not None:
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        exit_code = process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        exit_code = process.wait()
    lines = []
    for raw in b"".join(chunks).splitlines():
        try:
            lines.append(json.loads(raw))
        except (ValueError, UnicodeDecodeError):
            continue
    done = any(isinstance(line, dict) and line.get("done") for line in lines)
    if status is None:
        status = "done" if done else "died"
    started = [line["cell"] for line in lines if isinstance(line, dict) and "cell" in line
               and isinstance(line["cell"], int)]
    finished = {line["cell_done"] for line in lines if isinstance(line, dict) and "cell_done" in line}
    running = [c for c in started if c not in finished]
    return Report(lines, status, exit_code, running[-1] if running else None,
                  time.monotonic() - start)
