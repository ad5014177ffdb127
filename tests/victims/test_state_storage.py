"""The robot's victims state on a real full disk: ``RLIMIT_FSIZE`` in a child process (SIGXFSZ ignored,
so SQLite's writes past the limit fail with EFBIG: "disk I/O error"). The victims node says degraded
once, its reports still go out every frame, the tracker keeps them in memory, and once the limit is
lifted the next write after the backoff (or the node's close) puts every sighting on disk, each once.
(SQLite's own full disk, ``max_page_count``, is in ``test_state.py`` and ``tests/nodes/test_victims_node.py``;
a SIGKILL while writing in ``test_state.py``.)"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

from sarbot.victims.state import read_state

REPO = Path(__file__).resolve().parents[2]

_CHILD = textwrap.dedent("""
    import json, os, resource, signal, sys, time
    sys.path.insert(0, {repo!r})
    from tests.nodes.test_victims_node import CFG, CAMERA_X_M, Scripted, _reports, _state, feed, pose_at
    from sarbot.nodes.victims import VictimsNode
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    path = {path!r}
    NO_LIMIT = (resource.RLIM_INFINITY, resource.RLIM_INFINITY)

    def full():  # no file may grow any more
        limit = max(os.path.getsize(path), os.path.getsize(path + "-wal"))
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))

    node = VictimsNode(CFG, CAMERA_X_M, detector=Scripted(), state=_state(path))
    out, sightings = {{}}, []
    for k in range(5):
        sightings += [r.sightings for r in _reports(feed(node, k, pose_at(k)))]
    full()
    for k in range(5, 15):
        sightings += [r.sightings for r in _reports(feed(node, k, pose_at(k)))]
    out["full"] = node.status()
    out["failures"] = node.state.failures
    resource.setrlimit(resource.RLIMIT_FSIZE, NO_LIMIT)
    feed(node, 15, pose_at(15))  # the backoff (0.5 s) not over: not tried yet
    out["lifted"] = node.status()
    t0 = time.monotonic()
    time.sleep(node.state.RETRY_S)
    feed(node, 16, pose_at(16))
    out["flush_s"] = time.monotonic() - t0
    out["after"] = node.status()
    full()  # full again, and the robot stops before the backoff is over: close() tries once more
    for k in range(17, 20):
        feed(node, k, pose_at(k))
    out["full_again"] = node.status()
    resource.setrlimit(resource.RLIMIT_FSIZE, NO_LIMIT)
    out["hits"] = node.tracker.tracks[0].hits
    node.close()
    out["sightings"] = sightings
    print(json.dumps(out))
""")


def test_a_file_size_limit_degrades_the_state_and_the_sightings_are_written_later_each_once(tmp_path):
    path = tmp_path / "victims.db"
    proc = subprocess.run([sys.executable, "-c", _CHILD.format(repo=str(REPO), path=str(path))], capture_output=True,
                          text=True, timeout=120, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["full"]["state"].startswith("degraded: ") and "disk I/O error" in out["full"]["state"]
    assert out["full"]["unsaved"] == 1 and out["failures"] == 1  # one victim behind; tried once in the backoff
    assert out["sightings"] == list(range(3, 16))  # confirmed at frame 2; its reports went out every frame all the same
    assert out["lifted"]["state"].startswith("degraded: ")
    assert out["after"]["state"] == "kept" and out["after"]["unsaved"] == 0
    assert out["full_again"]["state"].startswith("degraded: ")
    assert proc.stderr.count("degraded") == 2 and proc.stderr.count("written again") == 2  # once each way, each time
    _, saved = read_state(path)
    assert [t.hits for t in saved.tracks] == [out["hits"]] == [list(range(20))]  # every sighting, each once
    assert saved.frame_no == 20
