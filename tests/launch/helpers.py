"""What the process tests share: a free port (the launcher's own) and waiting for a condition."""

from __future__ import annotations

import time

from sarbot.launch.live import free_port

__all__ = ["free_port", "wait_until"]


def wait_until(cond, timeout_s: float) -> bool:
    """Poll ``cond`` every 50 ms until it holds or ``timeout_s`` passed; its last value."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end and not cond():
        time.sleep(0.05)
    return cond()
