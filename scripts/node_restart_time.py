"""Time from a SIGKILL of a node process to its first message again under the launcher (the steps of
tests/launch/test_processes.py, timed): `PYTHONPATH=. .venv/bin/python scripts/node_restart_time.py [RUNS]`."""
import io, signal, sys, time
from pathlib import Path
from sarbot.bus import Bus
from sarbot.launch.processes import Launcher
from tests.launch.helpers import free_port, wait_until

SARBOT = str(Path(sys.executable).with_name("sarbot"))
for run in range(int(sys.argv[1]) if len(sys.argv) > 1 else 3):
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    got = []
    with Bus("robot", listen=[endpoint]) as bus:
        bus.subscribe("control/motors", lambda m: got.append(time.monotonic()))
        with Launcher({"control": [SARBOT, "node", "control", "--connect", endpoint]}, restart_delay_s=0.2, log=io.StringIO()) as l:
            t_start = time.monotonic()
            assert wait_until(lambda: len(got) >= 5, 60)
            first = got[0] - t_start
            t_kill = time.monotonic()
            l.children["control"].process.send_signal(signal.SIGKILL)
            assert wait_until(lambda: got and got[-1] > t_kill + 0.05 and any(t > t_kill + 0.3 for t in got), 60)
            again = min(t for t in got if t > t_kill + 0.15) - t_kill
    print(f"run {run}: first message {first:.2f} s after the start, again {again:.2f} s after the SIGKILL")
