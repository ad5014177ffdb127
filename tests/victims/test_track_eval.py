import json
import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

from sarbot.cli import main  # noqa: E402
from sarbot.config import Config  # noqa: E402
from sarbot.victims.commands import track_eval  # noqa: E402
from sarbot.victims.detect import Detection  # noqa: E402


class TruthBoxes:
    """Stands in for the detector to check track-eval's own bookkeeping: each call returns the next
    frame's true victim boxes at least 30 x 8 px (the smallest the real one reports), or none."""

    window = (40, 12)
    upper_window = (0, 0)

    def __init__(self, drive, blind=False, kind="head-left"):
        recs = [json.loads(line) for line in (drive / "poses.jsonl").read_text().splitlines()]
        people = {p["id"]: p for p in json.loads((drive / "victims.json").read_text())["people"]}
        self.frames = [[] if blind else
                       [Detection(kind, x0, y0, x1 - x0, y1 - y0, 10.0)
                        for b in r["boxes"] if people[b["person"]]["victim"] for x0, y0, x1, y1 in [b["box"]]
                        if x1 - x0 >= 30 and y1 - y0 >= 8]
                       for r in recs]

    def detect(self, image, *priors):
        return self.frames.pop(0)


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    out = tmp_path_factory.mktemp("drive") / "field_3"
    assert main(["sim", "export-victims", str(out), "--scenario", "field", "--seed", "3", "--frames", "12",
                 "--width", "320", "--height", "240"]) == 0
    return out


def test_a_perfect_detector_finds_every_victim_in_view_and_places_it(drive):
    cfg = Config()
    r = track_eval(TruthBoxes(drive), [drive], cfg, true_pose=True)
    assert r["victims_present"] >= 1
    assert r["victims_found"] == r["victims_present"] and r["false_reports"] == r["duplicate_reports"] == 0
    assert r["position_error_m"] < 1.0  # stereo at 320 x 240, boxes' central disparity
    rows = r["datasets"][0]["victims"]
    assert all(v["found"] and v["frames_detected"] == v["frames_usable"] for v in rows)


def test_a_blind_detector_reports_nothing(drive):
    r = track_eval(TruthBoxes(drive, blind=True), [drive], Config(), true_pose=True)
    assert r["victims_found"] == 0 and r["reports"] == 0 and r["position_error_m"] is None
    assert r["victims_present"] >= 1


def test_people_seen_standing_are_not_placed_as_victims(drive):
    r = track_eval(TruthBoxes(drive, kind="standing"), [drive], Config(), true_pose=True)
    assert r["victims_present"] >= 1 and r["reports"] == 0
    r = track_eval(TruthBoxes(drive, kind="other-pose"), [drive], Config(), true_pose=True)
    assert r["victims_found"] == r["victims_present"]


def test_the_shipped_network_finds_victims_on_a_drive_it_never_saw(drive):
    from sarbot.victims.detect import default_network, detector_from_config

    det = detector_from_config(Config().victims, network=default_network(), lying=False, verifier=None, upper_body=False,
                               for_tracking=True)
    r = track_eval(det, [drive], Config(), true_pose=True)
    assert r["victims_present"] >= 1 and r["victims_found"] == r["victims_present"]
