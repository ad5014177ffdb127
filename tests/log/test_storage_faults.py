"""The recorder on a full disk and killed mid-write: it says so once, never raises, the run goes on,
and the file left reads back (complete, or up to the cut with ``--partial``).

The full disk is a real one for the process where it can be: ``RLIMIT_FSIZE`` in a child process with
SIGXFSZ ignored, so a write past the limit fails with EFBIG (no root, nothing else on the machine
touched); ENOSPC is injected into the recorder's file (both are handled alike); a disk running low is
an injected free-space figure."""

from __future__ import annotations

import errno
import json
import os
import resource
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from sarbot import msgs
from sarbot.log import LogError, LogReader, Recorder
from sarbot.log import recorder as recorder_mod
from sarbot.log.recorder import THINNED_TOPICS
from tests.fault_rows import record
from tests.log.test_recorder import sample_messages

REPO = Path(__file__).resolve().parents[2]
SARBOT = Path(sys.executable).with_name("sarbot")


def _file_size_limit(limit: int):
    def pre():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG) instead of killing
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))
    return pre


def _lossless(counts: dict[str, int]) -> int:
    return sum(n for c, n in counts.items() if c.startswith("/sarbot/"))


@pytest.mark.faults
def test_a_mission_recording_onto_a_full_disk_goes_on_and_leaves_a_readable_log(tmp_path):
    """A real headless mission whose process may write files of 1.5 MB at most: the log fills at about
    1.4 s of the 4-s mission; the mission runs to its time limit all the same."""
    limit = 1_500_000
    log, report = tmp_path / "run.mcap", tmp_path / "report.json"
    t0 = time.monotonic()
    proc = subprocess.run([str(SARBOT), "run", "--headless", "--scenario", "field", "--seed", "0", "--time-limit", "4",
                           "--resolution", "160x120", "--report", str(report), "--record", str(log)],
                          preexec_fn=_file_size_limit(limit), env={**os.environ, "MUJOCO_GL": "egl"}, cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    wall = time.monotonic() - t0
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    said = [line for line in proc.stderr.splitlines() if "recorder" in line]
    assert len(said) == 1 and "degraded: recording stopped" in said[0] and "EFBIG" in said[0], proc.stderr
    rep = json.loads(report.read_text())
    assert rep["stopped_reason"] == "time limit" and rep["sim_time_s"] == pytest.approx(4.0)  # the mission went on
    assert rep["recording"]["state"] == "stopped" and rep["recording"]["file"].endswith("run.mcap.part")
    assert "recording stopped early" in proc.stderr and "wrote " + str(log) not in proc.stderr
    part = tmp_path / "run.mcap.part"
    assert not log.exists() and part.exists() and part.stat().st_size <= limit
    info = LogReader(part, partial=True).info()
    record("disk-full-recording", group="storage", fault="disk full (1.5 MB file limit) while a headless mission records",
           injected=1, completed=rep["stopped_reason"] == "time limit", lost=None, doubled=None,
           safe_stop="- (the mission went on; the recorder said degraded once and stopped writing)",
           recover=f"the .part reads back with --partial: {info['messages']} messages, {info['duration_s']:.1f} s, "
                   f"cut at a record's end ({info['cut']})", test="tests/log/test_storage_faults.py")
    with pytest.raises(LogError, match="--partial"):
        LogReader(part)
    assert info["cut"] == "EndOfFile"  # cut at a record's end: nothing half-written left in it
    assert {"camera/stereo", "localization/pose", "control/motors"} <= set(info["sarbot_topics"])
    assert 0 < info["duration_s"] < 3.0 and info["messages"] > 100
    assert int(said[0].split(" holds ")[1].split()[0]) == info["messages"]  # what it said is what the file holds
    out = subprocess.run([str(SARBOT), "replay", str(part), "--info", "--partial"], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0 and "PARTIAL" in out.stdout, out.stderr
    print(f"full disk: {info['messages']} messages, {info['duration_s']:.1f} s of 4 s in {part.stat().st_size} B "
          f"(limit {limit}); mission {wall:.1f} s wall")


_CHILD = textwrap.dedent("""
    import json, resource, signal, sys
    sys.path.insert(0, {repo!r})
    from sarbot.log import Recorder
    from tests.log.test_recorder import sample_messages
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, ({limit}, resource.RLIM_INFINITY))
    rec = Recorder({path!r}, flush_every_s=1e-9, thin_below_bytes=0, close_below_bytes=0)
    given = 0
    for k in range(100):
        for topic, m in sample_messages(k * 100_000_000):
            rec(topic, m)  # never raises
            given += 1
    left = rec.close()
    print(json.dumps({{"status": rec.status(), "counts": rec.counts, "given": given, "left": str(left)}}))
""")


def test_a_file_size_limit_stops_the_recording_at_a_record_boundary_and_says_so_once(tmp_path):
    path, limit = tmp_path / "limit.mcap", 400_000
    proc = subprocess.run([sys.executable, "-c", _CHILD.format(repo=str(REPO), limit=limit, path=str(path))],
                          capture_output=True, text=True, timeout=60, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.count("degraded") == 1 and "File too large (EFBIG)" in proc.stderr
    out = json.loads(proc.stdout)
    st = out["status"]
    part = Path(out["left"])
    assert part.name == "limit.mcap.part" and not path.exists()
    assert st["state"] == "stopped" and "EFBIG" in st["error"]
    assert part.stat().st_size == st["bytes"] <= limit  # cut back to the last whole record
    log = LogReader(part, partial=True)
    assert log.cut_error == "EndOfFile"
    assert log.counts == {c: n for c, n in out["counts"].items() if n}  # the status counts what the file holds
    assert st["dropped"] == out["given"] - _lossless(log.counts) > 0  # nothing unaccounted for
    stamps = [m.stamp_ns for _, m in log.messages(["sensors/compass"])]
    assert stamps == [k * 100_000_000 for k in range(len(stamps))] and len(stamps) > 5  # a prefix of the run


def test_enospc_mid_write_is_handled_as_efbig_and_the_half_written_chunk_is_cut(tmp_path, monkeypatch, capsys):
    path = tmp_path / "nospace.mcap"
    real_write = recorder_mod._File.write
    room = [300_000]

    def write(self, data):  # the disk fills part-way through a chunk: some bytes go out, then ENOSPC
        view = memoryview(data).cast("B")
        if self.pos + len(view) > room[0]:
            n = max(0, room[0] - self.pos)
            os.write(self.fd, view[:n])
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return real_write(self, data)

    monkeypatch.setattr(recorder_mod._File, "write", write)
    rec = Recorder(path, flush_every_s=1e-9, thin_below_bytes=0, close_below_bytes=0)
    for k in range(60):
        for topic, m in sample_messages(k * 100_000_000):
            rec(topic, m)
    assert rec.close() == rec.part_path
    st = rec.status()
    assert st["state"] == "stopped" and "ENOSPC" in st["error"]
    assert capsys.readouterr().err.count("degraded") == 1
    assert rec.part_path.stat().st_size == st["bytes"] < room[0]  # the torn chunk is gone
    log = LogReader(rec.part_path, partial=True)
    assert log.cut_error == "EndOfFile" and sum(log.counts.values()) == st["messages"] > 0


def test_a_disk_running_low_thins_the_recording_then_closes_it_complete(tmp_path, capsys):
    path = tmp_path / "low.mcap"
    free = [10 * 2**30]
    rec = Recorder(path, flush_every_s=1e-9, thin_below_bytes=500 * 2**20, close_below_bytes=50 * 2**20,
                   free_space=lambda _: free[0])
    given = 0
    for k in range(30):
        free[0] = {10: 400 * 2**20, 20: 40 * 2**20}.get(k, free[0])  # low from 1.0 s, too low from 2.0 s
        for topic, m in sample_messages(k * 100_000_000):
            rec(topic, m)
            given += 1
        if k == 15:
            assert rec.status()["state"] == "thinned"
    assert rec.status()["state"] == "closed" and rec.close() == path
    err = capsys.readouterr().err
    assert err.count("degraded") == 2 and "thinned" in err and "closed" in err
    log = LogReader(path)  # complete: summary and footer
    assert log.complete and log.cut_error is None
    big = [m.stamp_ns for t, m in log.messages(sorted(THINNED_TOPICS))]
    small = [m.stamp_ns for _, m in log.messages(["clock"])]
    # the flush after the message of 1.0 s sees the low disk: images up to there, small messages until 2.0 s
    assert max(big) == 1_000_000_000 and max(small) == 2_000_000_000 and len(small) == 21
    assert not any(c.startswith("/camera/") and n > 11 for c, n in log.counts.items())  # the viewer channels too
    assert rec.status()["dropped"] == given - _lossless(log.counts)


def test_a_recorder_killed_while_writing_leaves_its_chunks_readable(tmp_path):
    """SIGKILL at three moments while the child writes without pause (images and small messages, a chunk
    every 10 ms): each time the .part file reads back with --partial, a gap-free prefix of the run."""
    script = textwrap.dedent("""
        import sys
        sys.path.insert(0, {repo!r})
        from sarbot.log import Recorder
        from tests.log.test_recorder import sample_messages
        rec = Recorder(sys.argv[1], flush_every_s=0.01)
        k = 0
        while True:
            for topic, m in sample_messages(k * 100_000_000):
                rec(topic, m)
            if k == 5:
                print("writing", flush=True)
            k += 1
    """).format(repo=str(REPO))
    for i, delay in enumerate((0.05, 0.3, 0.8)):
        path = tmp_path / f"killed{i}.mcap"
        proc = subprocess.Popen([sys.executable, "-c", script, str(path)], stdout=subprocess.PIPE, text=True, cwd=REPO)
        try:
            assert proc.stdout.readline().strip() == "writing"
            time.sleep(delay)
        finally:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(10)
            proc.stdout.close()
        log = LogReader(Path(f"{path}.part"), partial=True)
        stamps = [m.stamp_ns for _, m in log.messages(["sensors/compass"])]
        assert len(stamps) >= 5 and stamps == [k * 100_000_000 for k in range(len(stamps))]
        frames = [m.stamp_ns for _, m in log.messages(["camera/stereo"])]
        assert stamps == frames[:len(stamps)] and len(frames) - len(stamps) <= 1  # every topic up to the cut, in order
