"""Run a command, pass its output through, and say that it is still working when it goes quiet.

    python3 scripts/heartbeat.py "installing the packages" -- pip install ...

The Makefile runs its long set-up steps through this (pip's install phase, npm), so that a first
`make test` never goes more than QUIET seconds without a line. Only the standard library: it
runs before .venv exists. Exits with the command's status.
"""

import os
import subprocess
import sys
import threading
import time

QUIET = 10.0


def main(argv):
    if "--" not in argv:
        raise SystemExit("usage: heartbeat.py WHAT -- COMMAND ...")
    split = argv.index("--")
    what, command = " ".join(argv[:split]), argv[split + 1:]
    start = last = time.monotonic()
    lock = threading.Lock()
    # On a terminal the command gets one too (a pseudo-terminal), so that pip draws its progress
    # bars; in a log it writes plain lines.
    if sys.stdout.isatty() and sys.platform != "win32":
        import pty

        master, slave = pty.openpty()
        process = subprocess.Popen(command, stdout=slave, stderr=slave, stdin=subprocess.DEVNULL)
        os.close(slave)
        reader = master
    else:
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL)
        reader = process.stdout.fileno()
    done = threading.Event()

    def beat():
        nonlocal last
        while not done.wait(1.0):
            with lock:
                if time.monotonic() - last >= QUIET:
                    print(f"  ... still {what} ({time.monotonic() - start:.0f} s so far)", flush=True)
                    last = time.monotonic()

    thread = threading.Thread(target=beat, daemon=True)
    thread.start()
    while True:
        try:
            chunk = os.read(reader, 65536)
        except OSError:                       # the pseudo-terminal closes with EIO at the end
            chunk = b""
        if not chunk:
            break
        with lock:
            sys.stdout.buffer.write(chunk)
            sys.stdout.flush()
            last = time.monotonic()
    status = process.wait()
    done.set()
    thread.join()
    print(f"  ({what}: {time.monotonic() - start:.0f} s)", flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
