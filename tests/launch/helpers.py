"""What the process tests share: a free port (the launcher's own) and waiting for a condition."""

from __future__ import annotations

import subprocess
import time

from sarbot.launch.live import free_port

__all__ = ["free_port", "stop", "wait_until"]


def wait_until(cond, timeout_s: float) -> bool:
    """Poll ``cond`` every 50 ms until it holds or ``timeout_s`` passed; its last value."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end and not cond():
        time.sleep(0.05)
    return cond()


def stop(proc: subprocess.Popen, timeout_s: float = 15.0) -> None:
    """SIGTERM, and SIGKILL if it has not ended within ``timeout_s`` (a process a test started)."""
    proc.terminate()
    try:
        proc.wait(timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
