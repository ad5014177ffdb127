import json

import cv2
import numpy as np
import pytest
import yaml

from sarbot.cli import main
from sarbot.perception.camera import StereoCamera
from sarbot.perception.disparity import read_kitti_disparity


def test_export_stereo_layout(tmp_path, capsys):
    out = tmp_path / "stereo"
    assert main(["sim", "export-stereo", str(out), "--scenario", "passages", "--seed", "2", "--frames", "3",
                 "--width", "160", "--height", "120", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["frames"] == 3
    meta = yaml.safe_load((out / "sarbot-stereo.yaml").read_text())
    assert meta["format"] == "sarbot-stereo" and meta["version"] == 1 and meta["frames"] == 3
    assert meta["scenario"] == "passages" and meta["seed"] == 2
    cam = StereoCamera.from_yaml(out / "calib.yaml")
    assert (cam.width, cam.height) == (160, 120) and cam.baseline_m == pytest.approx(0.12)
    for i in range(3):
        name = f"{i:06d}.png"
        left = cv2.imread(str(out / "left" / name), cv2.IMREAD_UNCHANGED)
        assert left.shape == (120, 160, 3) and left.dtype == np.uint8
        assert cv2.imread(str(out / "right" / name)).shape == (120, 160, 3)
        ob = cv2.imread(str(out / "obstacle" / name), cv2.IMREAD_UNCHANGED)
        assert ob.shape == (120, 160) and set(np.unique(ob)) <= {0, 128, 255} and (ob == 0).any()
        disp = read_kitti_disparity(out / "disparity" / name)
        assert np.isfinite(disp[ob != 128]).all() and np.isnan(disp[ob == 128]).all()
        assert np.nanmax(disp) < 160
        height = cv2.imread(str(out / "height" / name), cv2.IMREAD_UNCHANGED)
        assert height.dtype == np.uint16 and (height[ob == 128] == 65535).all()
        assert np.median(height[ob == 0]) < 50  # ground pixels lie on the terrain (mm)


def test_export_victims_layout(tmp_path, capsys):
    out = tmp_path / "victims"
    assert main(["sim", "export-victims", str(out), "--scenario", "field", "--seed", "1", "--frames", "4",
                 "--width", "160", "--height", "120", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert (out / "classes.txt").read_text().split() == ["head-left", "head-right", "other-pose", "standing"]
    poses = [json.loads(line) for line in (out / "poses.jsonl").read_text().splitlines()]
    assert len(poses) == 4
    assert all({"stamp_ns", "x", "y", "yaw", "lat_deg", "lon_deg"} <= set(p) for p in poses)
    assert poses[1]["stamp_ns"] > poses[0]["stamp_ns"]
    assert [p["segment"] for p in poses].count("background") == 1  # 20 % of 4, rounded
    assert not (out / "labels" / "000003.txt").read_text().strip()  # background frames come last
    nboxes = 0
    for i in range(4):
        assert cv2.imread(str(out / "images" / f"{i:06d}.png")).shape == (120, 160, 3)
        assert (out / "right" / f"{i:06d}.png").exists()
        for line in (out / "labels" / f"{i:06d}.txt").read_text().splitlines():
            cls, *xywh = line.split()
            assert 0 <= int(cls) <= 3
            assert all(0.0 <= float(v) <= 1.0 for v in xywh)
            nboxes += 1
    assert nboxes == sum(summary["boxes"].values())
    truth = json.loads((out / "victims.json").read_text())
    assert len(truth["people"]) >= 10
    assert {"east_m", "north_m", "lat_deg", "lon_deg", "kind", "orientation_rad"} <= set(truth["people"][0])
    StereoCamera.from_yaml(out / "calib.yaml")


def test_cli_list_and_errors(capsys, tmp_path):
    assert main(["sim", "list", "--json"]) == 0
    names = [s["name"] for s in json.loads(capsys.readouterr().out)["scenarios"]]
    assert names == ["field", "rubble", "passages"]
    assert main(["sim", "export-stereo", str(tmp_path / "x"), "--scenario", "moon", "--frames", "1"]) == 2
    assert "valid scenarios: field, rubble, passages" in capsys.readouterr().err
    assert main(["sim", "export-stereo", str(tmp_path / "y"), "--frames", "0"]) == 2


def test_view_writes_map_and_frames(tmp_path, capsys):
    assert main(["sim", "view", "--scenario", "rubble", "--seed", "0", "--out", str(tmp_path), "--frames", "1",
                 "--width", "160", "--height", "120"]) == 0
    m = cv2.imread(str(tmp_path / "map.png"))
    assert m.shape == (1024, 1024, 3)
    frames = sorted(tmp_path.glob("frame_*.png"))
    assert frames and frames[0].name == "frame_00.png"
    assert cv2.imread(str(frames[0])).shape == (240, 320, 3)  # left, right / overlay, mask at 160 x 120


def test_cost_map_blocks_thin_walls_and_leaves_the_gaps():
    from sarbot.config import Config
    from sarbot.sim.export import CELL_M, cost_map, plan
    from sarbot.sim.world import Simulator

    with Simulator("passages", Config(), 160, 120).reset(seed=1) as sim:
        cost, origin = cost_map(sim)
        walls = [g for g in sim.scenario.geoms if "/wall" in g.name and abs(g.pos[0] + 12.0) < 0.01]
        for g in walls:
            r, c = int((g.pos[1] - origin) / CELL_M), int((g.pos[0] - origin) / CELL_M)
            assert not np.isfinite(cost[r, c - 1: c + 2]).any()
        # yet the waypoints (which thread the gaps) are connected
        wps = sim.scenario.waypoints
        path = plan(cost, origin, wps[0], wps[1])
        assert path is not None
        assert min(abs(p[0] + 12.0) for p in path) < 0.3  # it crosses the wall line x = -12 ...
        crossing = path[np.argmin(np.abs(path[:, 0] + 12.0))]
        assert abs(crossing[1] - wps[0][1]) < 1.5  # ... through the gap
