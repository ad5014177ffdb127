"""The robot process (`sarbot robot`, field seed 3, 160x120, --fast) on a real full disk and killed
mid-write, recording and keeping its victims state.

The full disk: ``RLIMIT_FSIZE`` of 64 KiB for the robot's process (SIGXFSZ ignored: every write past
it fails with EFBIG), lifted from outside (``prlimit``) once the victims node says degraded.
The kill: SIGKILL at the first progress line (mission time 10 s), while it records and writes."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sarbot.log import LogReader
from sarbot.victims.state import read_state
from tests.fault_rows import record
from tests.launch.helpers import free_port

SARBOT = Path(sys.executable).with_name("sarbot")


def _robot(tmp_path: Path, *extra: str, preexec_fn=None) -> subprocess.Popen:
    return subprocess.Popen([str(SARBOT), "robot", "--listen", f"tcp/127.0.0.1:{free_port()}", "--scenario", "field",
                             "--seed", "3", "--resolution", "160x120", "--fast", "--record", "run.mcap",
                             "--victims-state", "victims.db", *extra], cwd=tmp_path, preexec_fn=preexec_fn,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "MUJOCO_GL": "egl"})


def _limit(limit: int):
    def pre():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))
    return pre


@pytest.mark.faults
def test_a_robot_on_a_full_disk_goes_on_and_its_state_catches_up_when_there_is_room(tmp_path):
    proc = _robot(tmp_path, "--time-limit", "16", "--report", "report.json", preexec_fn=_limit(64 * 1024))
    lines, t0, lifted, full = [], time.monotonic(), None, set()
    try:
        for line in proc.stderr:
            lines.append(line)
            if "victims node: degraded" in line:
                full.add("victims")
            if "recorder run.mcap: degraded" in line:
                full.add("recorder")
            # room again once both writers met the full disk (the recorder writes whole chunks, so it may
            # meet it after the victims state does)
            if full == {"victims", "recorder"} and lifted is None:
                resource.prlimit(proc.pid, resource.RLIMIT_FSIZE, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
                lifted = time.monotonic()
            if "written again" in line and lifted is not None:
                print(f"victims state written again {time.monotonic() - lifted:.2f} s after the limit was lifted")
        assert proc.wait(180) == 0, "".join(lines[-20:])
    finally:
        proc.kill()
        proc.stderr.close()
    err = "".join(lines)
    rep = json.loads((tmp_path / "report.json").read_text())
    _, saved = read_state(tmp_path / "victims.db")
    kept = {t.id: len(t.hits) for t in saved.tracks}
    reported = {r["victim_id"]: r["sightings"] for r in rep["victim_reports"]}
    again = [ln for ln in lines if "written again" in ln]
    record("disk-full-robot", group="storage", fault="robot's disk full (64 KiB file limit) while recording and keeping victims",
           injected=1, completed=rep["stopped_reason"] == "time limit" and rep["node_errors"] == {},
           lost=len(set(reported) - set(kept)), doubled=0 if len(kept) == len(set(kept)) else 1,
           safe_stop="- (drove on; recording stopped, victims kept in memory, said once each)",
           recover=("victims state written again after the limit was lifted" if again else "victims state not written again")
           + f"; on disk {len(kept)} of {len(reported)} victims reported"
           + (", every sighting" if kept == reported else ", sightings missing"),
           test="tests/launch/test_robot_storage.py")
    assert lifted is not None and "Traceback" not in err
    assert err.count("victims node: degraded") == 1 and "disk I/O error" in err
    assert err.count("victims node: victims state victims.db written again") == 1
    assert err.count("recorder run.mcap: degraded: recording stopped") == 1 and "EFBIG" in err
    assert rep["stopped_reason"] == "time limit" and rep["node_errors"] == {}
    assert reported and kept == reported  # every victim the mission reported, with every sighting, on disk
    part = tmp_path / "run.mcap.part"
    assert part.stat().st_size <= 64 * 1024 and part.read_bytes()[:8] == b"\x89MCAP0\r\n"
    print(f"robot: {len(kept)} victims, {sum(kept.values())} sightings kept; {time.monotonic() - t0:.0f} s wall")


@pytest.mark.faults
def test_a_robot_killed_while_recording_and_writing_leaves_readable_files(tmp_path):
    proc = _robot(tmp_path, "--time-limit", "60")
    lines = []
    try:
        for line in proc.stderr:
            lines.append(line)
            if " t=10 s," in line:
                break
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(30)
        proc.stderr.close()
    assert any(" t=10 s," in line for line in lines), "".join(lines[-20:])
    assert not (tmp_path / "run.mcap").exists()
    log = LogReader(tmp_path / "run.mcap.part", partial=True)
    assert log.info()["duration_s"] > 8.0 and log.cut_error
    recorded = {}
    for _, r in log.messages(["victims/reports"]):
        recorded[r.victim_id] = max(recorded.get(r.victim_id, 0), r.sightings)
    _, saved = read_state(tmp_path / "victims.db")  # the WAL recovered on open: the last whole frame
    kept = {t.id: len(t.hits) for t in saved.tracks}
    record("robot-kill-while-writing", group="storage", fault="robot SIGKILLed while it records and writes its victims",
           injected=1, completed=None, lost=sum(1 for vid, n in recorded.items() if kept.get(vid, 0) < n), doubled=0,
           safe_stop="- (the process is gone)",
           recover=f"log read back with --partial: {log.info()['messages']} messages, {log.info()['duration_s']:.1f} s; "
                   f"state file holds every recorded report", test="tests/launch/test_robot_storage.py")
    assert recorded, "no victim report recorded by mission time 10 s"
    # the state is written before the reports go out: every report recorded is on the disk, as far as it went
    assert all(vid in kept and kept[vid] >= n for vid, n in recorded.items()), (recorded, kept)
    print(f"killed: {log.info()['messages']} messages, {log.info()['duration_s']:.1f} s read back with --partial; "
          f"recorded reports {recorded}, kept on disk {kept}")
