"""Ctrl-C (SIGINT) during a simulation run: remembered, so that no phase can lose it.

Python turns SIGINT into KeyboardInterrupt at the next bytecode, wherever that is. Raised
inside a finaliser (an HDF5 object being freed, say) or inside code that catches broadly,
the exception is lost and the run would go on as if nothing had happened. The handler
installed here therefore also sets a flag, which the simulation loop and the writer check
at their own checkpoints; and while a result is being built or written (`deferred`), it
only sets the flag, so that the result is finished, marked interrupted, and written whole.

`BGC_TEST_HOOK=phase:action` lets tests act at a named phase of a run (`hook`): action
`interrupt` sends SIGINT to the process itself, `swallow` does so and catches the
KeyboardInterrupt as a careless callee would, `pause` touches `$BGC_TEST_HOOK_FILE`
and sleeps until interrupted (at most 60 s), so a test can send a real signal at that phase.
"""
from __future__ import annotations

import contextlib
import os
import signal
import threading
import time

_state = {"requested": False, "deferred": 0, "installed": 0}


def requested() -> bool:
    """Has SIGINT arrived since the handler was installed?"""
    return _state["requested"]


def _handler(signum, frame):
    _state["requested"] = True
    if not _state["deferred"]:
        raise KeyboardInterrupt


@contextlib.contextmanager
def handled():
    """Install the remembering SIGINT handler for the duration (main thread only; elsewhere
    a no-op). A parent that started the run with SIGINT ignored (a background job of a
    non-interactive shell) still gets to interrupt it: the run keeps what it computed."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, _handler)
    if not _state["installed"]:
        _state["requested"] = False
    _state["installed"] += 1
    try:
        yield
    finally:
        _state["installed"] -= 1
        signal.signal(signal.SIGINT, previous)
        # the outermost block's Ctrl-C belonged to its run, which has been marked by now: a
        # later run outside handled() in this process must not find the flag still set
        if not _state["installed"]:
            _state["requested"] = False


@contextlib.contextmanager
def deferred():
    """SIGINT only sets the flag inside this block (results are being built or written)."""
    _state["deferred"] += 1
    try:
        yield
    finally:
        _state["deferred"] -= 1


def hook(phase: str) -> None:
    """Test hook: act at `phase` when BGC_TEST_HOOK names it (see the module docstring)."""
    spec = os.environ.get("BGC_TEST_HOOK")
    if not spec:
        return
    name, _, action = spec.partition(":")
    if name != phase:
        return
    if action == "interrupt":
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)  # let the handler run here, inside the phase
    elif action == "swallow":  # code that catches KeyboardInterrupt (a finaliser, a broad except)
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
        except KeyboardInterrupt:
            pass
    elif action == "pause":
        marker = os.environ.get("BGC_TEST_HOOK_FILE")
        if marker:
            with open(marker, "w", encoding="utf-8") as fh:
                fh.write(phase)
        end = time.monotonic() + 60.0
        while time.monotonic() < end and not _state["requested"]:
            time.sleep(0.01)
