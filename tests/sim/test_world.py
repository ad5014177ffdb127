import math

import numpy as np
import pytest

from sarbot.config import CameraConfig, Config
from sarbot.sim.scenarios import SCENARIOS
from sarbot.sim.world import GROUND, Simulator



@pytest.mark.parametrize("name", list(SCENARIOS))
def test_every_scenario_steps_with_noisy_commands_without_warnings(name, make_sim):
    with make_sim(name, seed=1) as sim:
        rng = np.random.default_rng(0)
        x0, y0, _ = sim.pose()
        for _ in range(50):  # 1 s
            info = sim.step(0.8 + rng.normal(0, 0.2), rng.normal(0, 0.4))
        assert sim.warnings() == {}, sim.warnings()
        assert info.time_s == pytest.approx(1.0)
        x, y, _ = sim.pose()
        assert 0.2 < math.hypot(x - x0, y - y0) < 1.1
        R = sim.data.xmat[sim._robot_body].reshape(3, 3)
        assert R[2, 2] > 0.9  # upright
        left, right = sim.render_stereo()
        assert left.shape == (120, 160, 3) and left.dtype == np.uint8 and left.std() > 10


def test_same_seed_same_trajectory_bit_for_bit(make_sim):
    runs = []
    for _ in range(2):
        with make_sim("rubble", seed=4) as sim:
            rng = np.random.default_rng(9)
            for _ in range(40):
                sim.step(rng.uniform(0, 1), rng.normal(0, 0.5))
            runs.append((sim.data.qpos.copy(), sim.data.qvel.copy(), sim.gps_fix()))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert runs[0][2] == runs[1][2]


def test_drives_at_commanded_speed_and_turns_left_for_positive_alpha(make_sim):
    with make_sim("field", seed=0) as sim:
        _, _, yaw0 = sim.pose()
        sim.step(1.0, 0.0, 3.0)
        v = float(sim.data.sensordata[sim._vel])
        assert v == pytest.approx(1.0, abs=0.1)
        _, _, yaw1 = sim.pose()
        assert abs(yaw1 - yaw0) < 0.1
        sim.step(0.0, 0.4, 2.0)  # turn on the spot towards the left
        _, _, yaw2 = sim.pose()
        dyaw = math.atan2(math.sin(yaw2 - yaw1), math.cos(yaw2 - yaw1))
        assert 0.6 < dyaw < 1.8  # ω = α/τ = 0.67 rad/s for 2 s, with spin-up


def test_collision_with_a_barrel_is_reported(make_sim):
    with make_sim("field", seed=0) as sim:
        barrel = next(o for o in sim.scenario.obstacles if o["kind"] == "barrel")
        # start 2 m from the barrel, facing it, and drive into it
        ang = 0.3
        sim.place_robot(barrel["x"] - 2.2 * math.cos(ang), barrel["y"] - 2.2 * math.sin(ang), ang)
        sim._touching.clear()
        sim.collisions.clear()
        sim.step(0.8, 0.0, 3.0)
        assert any(c["with"] == "obstacle" and c["index"] == barrel["index"] for c in sim.collisions)


def test_bad_inputs(make_sim):
    with pytest.raises(ValueError, match="valid scenarios"):
        Simulator("moon")
    with make_sim("field") as sim:
        with pytest.raises(ValueError, match="finite"):
            sim.step(float("nan"), 0.0)
        with pytest.raises(ValueError, match="outside the site"):
            sim.place_robot(40.0, 0.0, 0.0)
        with pytest.raises(ValueError, match="camera"):
            sim.render("middle")
    cfg = Config(camera=CameraConfig(cx=300.0))
    with pytest.raises(ValueError, match="principal point"):
        Simulator("field", cfg)


def test_cameras_follow_the_camera_config():
    cfg = Config(camera=CameraConfig(height_m=1.2, pitch_rad=0.3, baseline_m=0.2))
    with Simulator("field", cfg, 160, 120).reset(seed=0) as sim:
        pl, Rl = sim.camera_pose("left")
        pr, Rr = sim.camera_pose("right")
        x, y, yaw = sim.pose()
        ground = sim.scenario.terrain.height(pl[0], pl[1])
        assert pl[2] - ground == pytest.approx(1.2, abs=0.05)
        # right camera at +baseline along the optical x axis (to the robot's right)
        assert (pr - pl) @ Rl[:, 0] == pytest.approx(0.2, abs=1e-6)
        # optical axis pitched down by 0.3 rad
        assert math.asin(-Rl[2, 2]) == pytest.approx(0.3, abs=0.03)
        import mujoco

        fovy = sim.model.cam_fovy[mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, "left")]
        assert math.radians(fovy) == pytest.approx(2 * math.atan(60 / sim.rig.fy), abs=1e-6)


def test_driving_into_a_person_is_reported_as_such(make_sim):
    with make_sim("field", seed=0) as sim:
        p = next(p for p in sim.scenario.people if p.kind == "standing")
        sim.place_robot(p.x - 2.0, p.y, 0.0)
        sim._touching.clear()
        sim.collisions.clear()
        sim.step(0.8, 0.0, 3.0)
        hits = [c for c in sim.collisions if c["with"] == "person"]
        assert hits and hits[0]["index"] == p.index


def test_drives_a_planned_path_to_the_first_waypoint_on_uneven_ground(make_sim):
    from sarbot.sim.export import cost_map, plan

    with make_sim("field", seed=0) as sim:
        cost, origin = cost_map(sim)
        x, y, _ = sim.pose()
        goal = sim.scenario.waypoints[0]
        path = plan(cost, origin, (x, y), goal)
        assert path is not None
        k = 0
        for _ in range(int(60 / 0.1)):  # at most 60 s
            x, y, yaw = sim.pose()
            while k < len(path) - 1 and math.hypot(path[k][0] - x, path[k][1] - y) < 1.5:
                k += 1  # pure pursuit: aim 1.5 m ahead on the path
            bearing = math.atan2(path[k][1] - y, path[k][0] - x) - yaw
            alpha = math.atan2(math.sin(bearing), math.cos(bearing))
            sim.step(0.8 * max(0.2, math.cos(alpha)), alpha, 0.1)
            if math.hypot(goal[0] - x, goal[1] - y) < 1.0:
                break
        assert math.hypot(goal[0] - x, goal[1] - y) < 1.0
        assert sim.collisions == [] and sim.warnings() == {}
        assert sim.time_s < 50


def test_camera_noise_is_seeded():
    from sarbot.config import SimConfig

    cfg = Config(sim=SimConfig(image_noise_sigma=3.0))
    pairs = []
    for _ in range(2):
        with Simulator("field", cfg, 160, 120).reset(seed=2) as sim:
            pairs.append(sim.render_stereo())
            clean = sim.render("left", "rgb")[..., ::-1].astype(float)
    np.testing.assert_array_equal(pairs[0][0], pairs[1][0])
    diff = pairs[0][0].astype(float) - clean
    assert 2.0 < diff.std() < 4.0  # about the configured sigma (clipping aside)


@pytest.mark.parametrize("name", ["field", "rubble"])
def test_culling_geoms_outside_the_view_changes_no_pixel(name):
    """Leaving out the geoms outside each camera's frustum (plus the shadow margin) renders the same
    images, shadows included (rubble's sun casts them), and leaves out a good share of the site."""
    from sarbot.sim.world import Simulator

    base = Config()
    off = base.model_copy(update={"sim": base.sim.model_copy(update={"render_cull_margin_m": None})})
    culled, full = Simulator(name, base, 160, 120).reset(3), Simulator(name, off, 160, 120).reset(3)
    left_out = []
    for x, y, yaw in [(0.0, 0.0, 0.0), (8.0, -6.0, 2.2), (-12.0, 10.0, -1.0)]:
        for s in (culled, full):
            s.place_robot(x, y, yaw)
        np.testing.assert_array_equal(culled.render("left"), full.render("left"))
        np.testing.assert_array_equal(culled.render("right", "depth"), full.render("right", "depth"))
        left_out.append(culled._culled("left").mean())
        assert not full._culled("left").any()
    assert max(left_out) > 0.3


def test_render_samples_set_the_offscreen_multisampling():
    base = Config()
    none = base.model_copy(update={"sim": base.sim.model_copy(update={"render_samples": 0})})
    a, b = Simulator("field", base, 160, 120).reset(0), Simulator("field", none, 160, 120).reset(0)
    assert (a.model.vis.quality.offsamples, b.model.vis.quality.offsamples) == (4, 0)
    la, lb = a.render("left"), b.render("left")
    # the same scene, edges drawn without their sub-pixel coverage: close, not equal
    assert la.shape == lb.shape and not np.array_equal(la, lb)
    assert np.abs(la.astype(int) - lb.astype(int)).mean() < 3.0


def test_a_zero_command_stops_the_base_within_half_a_second_after_a_turn(make_sim):
    """The drive's speed loop must not keep the wheels going on what it wound up while the base lagged a
    turn (it did: 0.5 m and 0.2 rad after a teleoperated turn was let go)."""
    with make_sim("field", seed=3) as sim:
        for v, alpha in ((0.3, math.pi / 2), (0.7, -1.5), (1.0, 0.0)):
            sim.step(v, alpha, 2.0)
            sim.step(0.0, 0.0, 0.5)
            x1, y1, yaw1 = sim.pose()
            sim.step(0.0, 0.0, 1.5)
            x2, y2, yaw2 = sim.pose()
            # it stands: a few cm at most (the brake settling on the slope), no turning on
            assert math.hypot(x2 - x1, y2 - y1) < 0.03 and abs(yaw2 - yaw1) < 0.02, (v, alpha, x2 - x1, y2 - y1, yaw2 - yaw1)
            sim.step(0.0, 0.0, 0.5)
            x3, y3, _ = sim.pose()
            assert math.hypot(x3 - x2, y3 - y2) < 0.005  # and has settled


def test_a_zero_command_after_a_downhill_turn_brakes_without_backing_up(make_sim):
    """Stopped going downhill faster than commanded (wheels slipping at their limit), the brake must not
    drive the base back to where the stop came: it did (0.2 m back over 1.5 s), the speed integral being
    anchored while the base still rolled."""
    with make_sim("field", seed=0) as sim:
        sim.place_robot(13.11, -3.63, 0.31)  # on the slope south-east of the start
        sim.step(0.0, 0.0, 1.0)
        sim.step(0.7, -1.57, 2.0)
        x0, y0, _ = sim.pose()
        track = []
        for _ in range(40):
            sim.step(0.0, 0.0, 0.05)
            track.append(sim.pose()[:2])
        track = np.array(track)
        # stands within 0.5 s (a few cm of settling at most after that) and never heads back towards the stop
        assert np.hypot(*(track[-1] - track[9])) < 0.03, track
        gone = np.hypot(track[:, 0] - x0, track[:, 1] - y0)
        assert gone[-1] >= gone.max() - 0.03, gone


@pytest.mark.parametrize("apron_m, ground_expected", [(30.0, True), (0.0, False)])
def test_a_camera_at_the_site_edge_sees_ground_beyond_it(apron_m, ground_expected):
    # Rubble seed 214 stood 30 s at the southern edge: its camera saw sky below the horizon, the
    # stereo found no disparity there and the robot held as if blind. The apron is more ground.
    base = Config()
    cfg = base.model_copy(update={"sim": base.sim.model_copy(update={"apron_m": apron_m})})
    with Simulator("rubble", cfg, 160, 120).reset(seed=214) as sim:
        half = sim.scenario.terrain.half_size_m
        sim.place_robot(-18.0, -half + 1.2, -math.pi / 2)
        seg = sim.render("left", "segmentation")
        lower = seg[seg.shape[0] // 2:]
        ground = (lower >= 0) & (sim.geom_kind[np.clip(lower, 0, None)] == GROUND)
        assert (ground.mean() > 0.99) == ground_expected, ground.mean()
