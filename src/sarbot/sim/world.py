"""The simulated site as a MuJoCo model: build, step, place the robot, render, ground truth.

:class:`Simulator` follows the Gymnasium habit: ``reset(seed=...)`` is the one place where
randomness enters (the world, the lighting and the GPS noise all derive from the seed), and
the same seed gives the same world and the same trajectory for the same commands, bit for bit.

Frames (REP 103/105): the map frame is ENU at the GPS datum (x east, y north, z up);
``base_link`` is x forward, y left, z up at the chassis centre, axle height. The robot is
commanded in (v, α): forward speed v (m/s, clipped to ±``max_speed_mps``) and steering
direction α (rad, positive = left), turned into a yaw rate ω = α / τ (clipped); a wheel-speed
PI loop on the measured body speed and yaw rate makes the four skid-steer wheels track it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import mujoco

from sarbot.config import CameraConfig, Config, SimConfig
from sarbot.navigation.geodesy import LocalFrame
from sarbot.perception.camera import StereoCamera
from sarbot.sim import gl
from sarbot.sim.geoms import quat_from_matrix, rot_x, rot_y, rot_z
from sarbot.sim.gps import GpsFix, GpsReceiver
from sarbot.sim.odometry import WheelOdometry
from sarbot.sim.scenarios import Scenario, generate
from sarbot.sim.terrain import apron_heights, ground_texture, noise_texture

ROBOT_DIR = Path(__file__).resolve().parent / "robot"
WHEEL_RADIUS_M = 0.22
TRACK_M = 0.66
WHEELBASE_M = 0.60
HOLD_SPEED_MPS = 0.05  # stopped, the brake holds the base where it is once it rolls slower than this

# ground-truth classes of geoms
GROUND, LOW, OBSTACLE, PERSON, ROBOT = 0, 1, 2, 3, 4
_KIND = {"ground": GROUND, "low": LOW, "obstacle": OBSTACLE, "person": PERSON}

_MATERIALS = {  # name: (base RGB 0-255 of the speckle texture, contrast, scale px)
    "concrete": ((205, 205, 200), 0.30, 1.5),
    "brick": ((215, 200, 190), 0.25, 1.2),
    "rust": ((215, 190, 170), 0.40, 2.5),
    "metal": ((215, 215, 215), 0.22, 3.0),
    "bark": ((200, 190, 175), 0.45, 1.0),
    "leaves": ((190, 215, 180), 0.55, 1.0),
}


@dataclass
class StepInfo:
    """What happened during one :meth:`Simulator.step`."""

    time_s: float
    collisions: list[dict] = field(default_factory=list)  # new contacts with obstacles or people
    warnings: dict[str, int] = field(default_factory=dict)


_CULLED_GROUP = 5  # a geom group MuJoCo's default render options hide (groups 3-5 are off)


def _rgb(c) -> str:
    return " ".join(f"{float(v):.3g}" for v in c)


IMAGE_PX = (8, 4096)
"""The image sizes the simulator renders (px, each side): MuJoCo's offscreen buffer holds no more."""


def check_image_size(width: int | None, height: int | None, names: tuple[str, str] = ("width", "height")) -> None:
    """``ValueError`` naming the size (``names``: how the caller calls them, e.g. the flags) unless each
    given one is a whole number of :data:`IMAGE_PX` pixels."""
    lo, hi = IMAGE_PX
    for name, v in zip(names, (width, height)):
        if v is not None and (isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi):
            raise ValueError(f"{name} is {v!r}; expected an image size of {lo} to {hi} px")


def stereo_camera(cam: CameraConfig | StereoCamera, width: int | None = None, height: int | None = None) -> StereoCamera:
    """The rig as a :class:`StereoCamera`, optionally scaled to another image size (:data:`IMAGE_PX`; a
    height left out keeps the rig's aspect ratio)."""
    rig = cam if isinstance(cam, StereoCamera) else StereoCamera.from_config(cam)
    if width is not None or height is not None:
        check_image_size(width, height)
        w = int(width if width is not None else rig.width)
        h = int(height if height is not None else max(1, round(rig.height * w / rig.width)))
        check_image_size(w, h, ("width", f"height (width {w} at the camera's aspect ratio)"))
        rig = rig.scaled(w, h)
    else:
        check_image_size(rig.width, rig.height, ("camera width", "camera height"))
    return rig


def sun_light(scn: Scenario) -> tuple[np.ndarray, str]:
    """Direction of the sunlight and its MJCF ``<light>`` (placed in the robot's body, see below)."""
    L = scn.lighting
    sun = -np.array([math.cos(L.sun_elevation) * math.cos(L.sun_azimuth), math.cos(L.sun_elevation) * math.sin(L.sun_azimuth), math.sin(L.sun_elevation)])
    diffuse = 0.85 * (1 - L.overcast) + 0.25 * L.overcast
    shadow = "true" if L.overcast < 0.5 else "false"
    # a low sun is warmer (morning / evening light)
    warm = float(np.clip((0.7 - L.sun_elevation) / 0.25, 0.0, 1.0)) * (1 - L.overcast)
    tint = np.array([1.0, 1.0 - 0.12 * warm, 0.95 - 0.25 * warm]) * diffuse
    # The sun travels with the robot (mode "track": fixed offset, fixed world orientation) so that
    # its shadow map covers the area in front of the cameras at a useful resolution.
    pos = np.array([6.0, 0.0, 0.0]) - 30.0 * sun
    return sun, (f'<light name="sun" mode="track" directional="true" pos="{_rgb(pos)}" dir="{_rgb(sun)}" '
                 f'diffuse="{_rgb(tint)}" specular="0.2 0.2 0.2" castshadow="{shadow}"/>')


def robot_mjcf(scn: Scenario) -> str:
    """The robot model text with the scenario's sun attached to ``base_link``."""
    text = (ROBOT_DIR / "robot.xml").read_text(encoding="utf-8")
    marker = '<freejoint name="root"/>'
    if marker not in text:
        raise ValueError("robot.xml must give base_link a freejoint named 'root'")
    return text.replace(marker, marker + "\n      " + sun_light(scn)[1], 1)


def build_mjcf(scn: Scenario, sim: SimConfig, rig: StereoCamera, map_px: int = 1024,
               apron: tuple[np.ndarray, float] | None = None) -> str:
    """MJCF text of the scenario with the robot included (``robot.xml`` is given as an asset, see :func:`robot_mjcf`);
    ``apron``: :func:`~sarbot.sim.terrain.apron_heights` of it, when already made (made here otherwise)."""
    t = scn.terrain
    zmin, zmax = float(t.heights.min()), float(t.heights.max())
    zrange = max(zmax - zmin, 0.01)
    L = scn.lighting
    sun = sun_light(scn)[0]
    ambient = 0.25 + 0.35 * L.overcast
    geoms = "\n      ".join(g.xml() for g in scn.geoms)
    materials = "\n    ".join(
        f'<texture name="tex_{m}" type="cube" builtin="flat" width="128" height="128" rgb1="1 1 1"/>'
        f'<material name="{m}" texture="tex_{m}" specular="0.1" shininess="0.1"/>'
        for m in _MATERIALS
    )
    off = max(rig.width, rig.height, map_px)
    half = t.half_size_m
    apron_asset = apron_geom = ""
    if sim.apron_m > 0:
        ah, outer = apron if apron is not None else apron_heights(t, sim.apron_m)
        rep = 2 * outer / sim.ground_texture_m
        apron_asset = (f'<material name="apron" texture="ground" texrepeat="{rep:.3f} {rep:.3f}" specular="0.05" shininess="0.05"/>\n    '
                       f'<hfield name="apron" nrow="{ah.shape[0]}" ncol="{ah.shape[1]}" size="{outer} {outer} {max(float(np.ptp(ah)), 0.01):.4f} 0.5"/>')
        apron_geom = (f'<geom name="apron" type="hfield" hfield="apron" pos="0 0 {float(ah.min()):.4f}" material="apron" '
                      f'contype="1" conaffinity="0" friction="1.0 0.02 0.001"/>')
    return f"""<mujoco model="sarbot site {scn.name} seed {scn.seed}">
  <compiler angle="radian"/>
  <include file="robot.xml"/>
  <option timestep="{sim.timestep_s}"/>
  <statistic center="0 0 0" extent="{2 * half:.1f}"/>
  <visual>
    <global offwidth="{off}" offheight="{off}"/>
    <quality offsamples="{sim.render_samples}" shadowsize="{sim.shadow_size}" numslices="{sim.mesh_slices}" numstacks="{max(4, sim.mesh_slices // 2)}" numquads="1"/>
    <map znear="{0.05 / (2 * half):.6f}" zfar="2.0" shadowclip="{sim.shadow_clip}"/>
    <headlight ambient="{ambient:.3f} {ambient:.3f} {ambient:.3f}" diffuse="0 0 0" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="{_rgb(L.sky_top)}" rgb2="{_rgb(L.sky_horizon)}" width="64" height="384"/>
    <texture name="ground" type="2d" builtin="flat" width="1024" height="1024" rgb1="0.5 0.5 0.5"/>
    <material name="ground" texture="ground" texrepeat="{2 * half / sim.ground_texture_m:.3f} {2 * half / sim.ground_texture_m:.3f}" specular="0.05" shininess="0.05"/>
    {materials}
    <hfield name="terrain" nrow="{t.n}" ncol="{t.n}" size="{half} {half} {zrange:.4f} 0.5"/>
    {apron_asset}
  </asset>
  <worldbody>
    <light name="fill" directional="true" pos="0 0 30" dir="{_rgb(-sun * np.array([-1, -1, 1]))}" diffuse="0.15 0.15 0.17" specular="0 0 0" castshadow="false"/>
    <camera name="topdown" pos="0 0 {zmax + 60:.1f}" xyaxes="1 0 0 0 1 0" projection="orthographic" fovy="{2 * half:.1f}"/>
    <geom name="terrain" type="hfield" hfield="terrain" pos="0 0 {zmin:.4f}" material="ground" contype="1" conaffinity="0" friction="1.0 0.02 0.001"/>
    {apron_geom}
    <body name="site">
      {geoms}
    </body>
  </worldbody>
</mujoco>
"""


class Simulator:
    """One simulated site with the robot: build it with :meth:`reset`, drive it with :meth:`step`.

    ``width``/``height`` override the camera image size (the intrinsics scale with it).
    """

    def __init__(self, scenario: str = "field", config: Config | None = None, width: int | None = None, height: int | None = None):
        from sarbot.sim.scenarios import check_scenario_name

        self.config = config or Config()
        self.scenario_name = check_scenario_name(scenario)
        self.sim_cfg: SimConfig = self.config.sim
        self.rig = stereo_camera(self.config.camera, width, height)
        if abs(self.rig.cx - (self.rig.width - 1) / 2) > 0.5 or abs(self.rig.cy - (self.rig.height - 1) / 2) > 0.5:
            raise ValueError(
                f"the simulated cameras have their principal point at the image centre ((w-1)/2, (h-1)/2) = "
                f"({(self.rig.width - 1) / 2}, {(self.rig.height - 1) / 2}); got cx={self.rig.cx}, cy={self.rig.cy}"
            )
        self.frame = LocalFrame.from_config(self.config.navigation)
        self.model: mujoco.MjModel | None = None
        self.data: mujoco.MjData | None = None
        self._renderer: mujoco.Renderer | None = None
        self._map_renderer: mujoco.Renderer | None = None
        self.scenario: Scenario | None = None
        self.seed: int | None = None

    # ------------------------------------------------------------------ lifecycle
    def reset(self, seed: int = 0) -> "Simulator":
        """Build the world for ``seed`` and put the robot at the scenario's start."""
        self.close()
        self.seed = int(seed)
        scn = generate(self.scenario_name, self.seed, self.sim_cfg)
        self.scenario = scn
        robot_xml = robot_mjcf(scn).encode("utf-8")
        apron = apron_heights(scn.terrain, self.sim_cfg.apron_m) if self.sim_cfg.apron_m > 0 else None
        xml = build_mjcf(scn, self.sim_cfg, self.rig, apron=apron)
        m = mujoco.MjModel.from_xml_string(xml, assets={"robot.xml": robot_xml})
        rng = np.random.default_rng([self.seed, 7])
        # heightfield data (normalised 0..1 as MuJoCo stores it)
        h = scn.terrain.heights
        hid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_HFIELD, "terrain")
        self._set_hfield(m, hid, h)
        if apron is not None:
            self._set_hfield(m, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_HFIELD, "apron"), apron[0])
        # textures
        tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TEXTURE, "ground")
        self._set_texture(m, tid, ground_texture(rng, int(m.tex_width[tid])))
        for name, (base, contrast, scale) in _MATERIALS.items():
            tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TEXTURE, f"tex_{name}")
            w = int(m.tex_width[tid])
            tex = noise_texture(rng, base, w, contrast, scale)
            if name == "brick":
                tex = _bricks(tex)
            self._set_texture(m, tid, np.concatenate([tex] * 6, axis=0))
        self._place_cameras(m)
        self.model = m
        self.data = mujoco.MjData(m)
        self._classify_geoms()
        self._robot_qadr = int(m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "root")])
        self._robot_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "base_link")
        self._gyro = m.sensor("gyro").adr[0]
        self._vel = m.sensor("velocity").adr[0]
        self._integ = np.zeros(2)
        self._last_cmd = np.zeros(2)  # (v, ω) of the last control period
        self._touching: set[tuple[int, int]] = set()
        self.collisions: list[dict] = []
        self._warn0 = np.zeros(len(self.data.warning), dtype=int)
        self.gps = GpsReceiver(self.frame, np.random.default_rng([self.seed, 11]), self.sim_cfg)
        self._heading_rng = np.random.default_rng([self.seed, 13])
        self._image_rng = np.random.default_rng([self.seed, 17])
        self.odometry = WheelOdometry(np.random.default_rng([self.seed, 19]), self.sim_cfg)
        x, y, yaw = scn.start
        self.place_robot(x, y, yaw)
        return self

    def close(self) -> None:
        for r in (self._renderer, self._map_renderer):
            if r is not None:
                r.close()
        self._renderer = self._map_renderer = None

    def __enter__(self) -> "Simulator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _require(self) -> None:
        if self.model is None:
            raise RuntimeError("call reset(seed=...) first")

    @staticmethod
    def _set_hfield(m, hid: int, h: np.ndarray) -> None:
        """Heights (m) into heightfield ``hid``'s data, which MuJoCo keeps normalised to 0..1."""
        adr, n = int(m.hfield_adr[hid]), int(m.hfield_nrow[hid] * m.hfield_ncol[hid])
        if h.size != n:
            raise ValueError(f"heightfield {hid}: expected {n} heights, got {h.size}")
        m.hfield_data[adr: adr + n] = ((h - h.min()) / max(float(np.ptp(h)), 0.01)).ravel().astype(np.float32)

    @staticmethod
    def _set_texture(m, tid: int, img: np.ndarray) -> None:
        adr, n = int(m.tex_adr[tid]), int(m.tex_width[tid] * m.tex_height[tid] * m.tex_nchannel[tid])
        flat = np.ascontiguousarray(img[..., : int(m.tex_nchannel[tid])]).ravel()
        if flat.size != n:
            raise ValueError(f"texture {tid}: expected {n} values, got {flat.size}")
        m.tex_data[adr: adr + n] = flat

    def _place_cameras(self, m) -> None:
        """Stereo cameras from the rig: height above ground, pitch down, left at +B/2, right at −B/2."""
        cam = self.config.camera
        p = float(cam.pitch_rad)
        xcam = np.array([0.0, -1.0, 0.0])
        ycam = np.array([math.sin(p), 0.0, math.cos(p)])
        zcam = np.cross(xcam, ycam)
        q = quat_from_matrix(np.column_stack([xcam, ycam, zcam]))
        fovy = math.degrees(2.0 * math.atan(self.rig.height / (2.0 * self.rig.fy)))
        for name, side in (("left", 1.0), ("right", -1.0)):
            cid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, name)
            m.cam_pos[cid] = [self.sim_cfg.camera_x_m, side * self.rig.baseline_m / 2, cam.height_m - WHEEL_RADIUS_M]
            m.cam_quat[cid] = q
            m.cam_fovy[cid] = fovy

    def _classify_geoms(self) -> None:
        m = self.model
        kinds = {g.name: (_KIND[g.kind], g.owner) for g in self.scenario.geoms}
        self.geom_kind = np.full(m.ngeom, -1, dtype=np.int16)
        self.geom_owner = np.full(m.ngeom, -1, dtype=np.int32)
        robot_root = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "base_link")
        for i in range(m.ngeom):
            name = m.geom(i).name
            if name in ("terrain", "apron"):
                self.geom_kind[i] = GROUND
            elif name in kinds:
                self.geom_kind[i], self.geom_owner[i] = kinds[name]
            elif m.body_rootid[m.geom_bodyid[i]] == robot_root:
                self.geom_kind[i] = ROBOT

    # ------------------------------------------------------------------ robot
    @property
    def time_s(self) -> float:
        return float(self.data.time)

    @property
    def stamp_ns(self) -> int:
        return int(round(self.data.time * 1e9))

    def pose(self) -> tuple[float, float, float]:
        """True robot pose in the map frame: (x, y, yaw), m and rad."""
        self._require()
        q = self.data.qpos[self._robot_qadr: self._robot_qadr + 7]
        w, x, y, z = q[3:7]
        yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        return float(q[0]), float(q[1]), yaw

    def position(self) -> np.ndarray:
        return self.data.qpos[self._robot_qadr: self._robot_qadr + 3].copy()

    def place_robot(self, x: float, y: float, yaw: float) -> None:
        """Put the robot at rest on the ground at (x, y) facing ``yaw``, wheels on the terrain."""
        self._require()
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise ValueError(f"robot pose must be finite, got ({x}, {y}, {yaw})")
        half = self.scenario.terrain.half_size_m
        if abs(x) > half - 1 or abs(y) > half - 1:
            raise ValueError(f"robot position ({x:.2f}, {y:.2f}) is outside the site (|x|, |y| < {half - 1} m)")
        t = self.scenario.terrain
        c, s = math.cos(yaw), math.sin(yaw)
        pts = np.array([[WHEELBASE_M / 2, TRACK_M / 2], [WHEELBASE_M / 2, -TRACK_M / 2], [-WHEELBASE_M / 2, TRACK_M / 2], [-WHEELBASE_M / 2, -TRACK_M / 2]])
        wx = x + c * pts[:, 0] - s * pts[:, 1]
        wy = y + s * pts[:, 0] + c * pts[:, 1]
        wz = np.asarray(t.height(wx, wy))
        # plane z = a + b·fwd + c·left through the wheel contacts (least squares)
        A = np.column_stack([np.ones(4), pts])
        a, bf, bl = np.linalg.lstsq(A, wz, rcond=None)[0]
        pitch = -math.atan(bf)
        roll = math.atan(bl)
        R = rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)
        pos = np.array([x, y, a]) + R @ np.array([0, 0, WHEEL_RADIUS_M + 0.003])
        d = self.data
        d.qpos[self._robot_qadr: self._robot_qadr + 3] = pos
        d.qpos[self._robot_qadr + 3: self._robot_qadr + 7] = quat_from_matrix(R)
        d.qvel[:] = 0
        d.ctrl[:] = 0
        self._integ = np.zeros(2)
        self._last_cmd = np.zeros(2)
        mujoco.mj_forward(self.model, d)

    def step(self, v: float, alpha: float, duration_s: float | None = None) -> StepInfo:
        """Drive with speed ``v`` (m/s) towards direction ``alpha`` (rad) for ``duration_s`` (default one control period).

        The duration is rounded to whole control periods (``sim.control_period_s``); commands
        beyond the robot's limits are clipped (speed ±``max_speed_mps``, yaw rate ±``max_yaw_rate_radps``).
        Returns the new contacts with obstacles and people (see :attr:`collisions` for all of them).
        """
        self._require()
        if not (math.isfinite(v) and math.isfinite(alpha)):
            raise ValueError(f"command (v, alpha) must be finite, got ({v}, {alpha})")
        cfg = self.sim_cfg
        duration_s = cfg.control_period_s if duration_s is None else float(duration_s)
        if not (duration_s >= 0 and math.isfinite(duration_s)):
            raise ValueError(f"duration_s must be >= 0, got {duration_s}")
        v = float(np.clip(v, -cfg.max_speed_mps, cfg.max_speed_mps))
        w = float(np.clip(alpha / cfg.turn_time_constant_s, -cfg.max_yaw_rate_radps, cfg.max_yaw_rate_radps))
        m, d = self.model, self.data
        n_sub = max(1, int(round(cfg.control_period_s / m.opt.timestep)))
        n_ctrl = int(round(duration_s / cfg.control_period_s))
        info = StepInfo(time_s=0.0)
        for _ in range(n_ctrl):
            vm, wm = float(d.sensordata[self._vel]), float(d.sensordata[self._gyro + 2])
            dt = cfg.control_period_s
            # a command that becomes zero resets that axis's integral, which then holds the base still
            # (on a slope too): what it wound up while the base lagged a turn (skid-steer friction)
            # kept the wheels going after the command stopped (0.5 m and 0.2 rad after a teleoperated
            # turn was let go), as a real drive's speed loop does not
            stopped = (np.array([v, w]) == 0.0) & (self._last_cmd != 0.0)
            self._integ[stopped] = 0.0
            self._last_cmd = np.array([v, w])
            self._integ = np.clip(self._integ + np.array([v - vm, w - wm]) * dt, -3.0, 3.0)
            if v == 0.0 and abs(vm) > HOLD_SPEED_MPS:
                # stopping, the speed integral is where the base stood: anchored while the base still
                # rolls, it drove the base back to where the stop came (0.2 m after a downhill turn)
                self._integ[0] = 0.0
            kp, ki = (4.0, 20.0) if v == 0.0 else (1.0, 1.0)  # stopped, it brakes: held on a slope, not rolling back
            vc = v + kp * (v - vm) + ki * self._integ[0]
            wp, wi = (8.0, 0.0) if v == 0.0 and w == 0.0 else (4.0, 6.0)  # no slope turns it: no integral to unwind
            wc = 3.0 * w + wp * (w - wm) + wi * self._integ[1]
            vl, vr = (vc - wc * TRACK_M / 2) / WHEEL_RADIUS_M, (vc + wc * TRACK_M / 2) / WHEEL_RADIUS_M
            d.ctrl[:] = [vl, vr, vl, vr]
            mujoco.mj_step(m, d, nstep=n_sub)
            info.collisions += self._check_contacts()
        info.time_s = self.time_s
        info.warnings = self.warnings()
        return info

    def _check_contacts(self) -> list[dict]:
        d = self.data
        now: set[tuple[int, int]] = set()
        for k in range(d.ncon):
            c = d.contact[k]
            g1, g2 = int(c.geom1), int(c.geom2)
            k1, k2 = self.geom_kind[g1], self.geom_kind[g2]
            if (k1 == ROBOT) == (k2 == ROBOT):
                continue
            other = g2 if k1 == ROBOT else g1
            if self.geom_kind[other] in (OBSTACLE, PERSON):
                now.add((int(self.geom_kind[other]), int(self.geom_owner[other])))
        events = []
        for kind, owner in sorted(now - self._touching):
            ev = {"time_s": self.time_s, "with": "person" if kind == PERSON else "obstacle", "index": owner}
            if kind == OBSTACLE:
                ev["kind"] = self.scenario.obstacles[owner]["kind"] if 0 <= owner < len(self.scenario.obstacles) else "?"
            events.append(ev)
        self._touching = now
        self.collisions += events
        return events

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings raised since reset, by name (empty when there were none)."""
        out = {}
        for i, wst in enumerate(self.data.warning):
            if wst.number > self._warn0[i]:
                out[mujoco.mjtWarning(i).name] = int(wst.number - self._warn0[i])
        return out

    def gps_fix(self) -> GpsFix:
        """A noisy GPS fix of the robot's GPS antenna now."""
        self._require()
        x, y, yaw = self.pose()
        p = self.data.site("gps").xpos
        vel = float(self.data.sensordata[self._vel])
        return self.gps.fix(self.stamp_ns, float(p[0]), float(p[1]), float(p[2]), vel, yaw)

    def heading(self) -> float:
        """Compass heading (yaw from east, rad, ENU) with noise of ``heading_sigma_rad``."""
        yaw = self.pose()[2] + float(self._heading_rng.normal(0, self.sim_cfg.heading_sigma_rad))
        return math.atan2(math.sin(yaw), math.cos(yaw))

    def observe(self, images: bool = True) -> dict:
        """What the robot's sensors report now: time, GPS fix (and its NMEA), heading, body rates, stereo pair."""
        from sarbot.sim.gps import format_gga, format_rmc

        fix = self.gps_fix()
        obs = {
            "stamp_ns": self.stamp_ns,
            "gps": fix,
            "nmea": [format_gga(fix), format_rmc(fix)],
            "heading_rad": self.heading(),
            "odom": self.odometry.update(*self.pose()),  # (x, y, yaw) in the odom frame since the first observation
            "speed_mps": float(self.data.sensordata[self._vel]),
            "yaw_rate_radps": float(self.data.sensordata[self._gyro + 2]),
        }
        if images:
            obs["left"], obs["right"] = self.render_stereo()
        return obs

    # ------------------------------------------------------------------ rendering
    def renderer(self) -> mujoco.Renderer:
        if self._renderer is None:
            self._renderer = self._new_renderer(self.rig.height, self.rig.width)
        return self._renderer

    def _new_renderer(self, height: int, width: int) -> mujoco.Renderer:
        # MuJoCo sizes a renderer's offscreen buffer (multisampled, cleared and resolved on every
        # render) from the model's offwidth/offheight when it is made: make each one just as big as it
        # needs rather than all as big as the 1024-px site map
        g = self.model.vis.global_
        g.offwidth, g.offheight = width, height
        return gl.renderer(self.model, height, width)

    def render(self, camera: str = "left", mode: str = "rgb") -> np.ndarray:
        """One image of ``camera`` ('left', 'right'): ``rgb`` (H, W, 3) uint8 RGB, ``depth`` (H, W) float32 m
        along the optical axis, or ``segmentation`` (H, W) int32 geom id (−1 = nothing)."""
        self._require()
        if camera not in ("left", "right"):
            raise ValueError(f"camera must be 'left' or 'right', got {camera!r}")
        r = self.renderer()
        if mode == "rgb":
            r.disable_depth_rendering()
            r.disable_segmentation_rendering()
        elif mode == "depth":
            r.disable_segmentation_rendering()
            r.enable_depth_rendering()
        elif mode == "segmentation":
            r.disable_depth_rendering()
            r.enable_segmentation_rendering()
        else:
            raise ValueError(f"mode must be 'rgb', 'depth' or 'segmentation', got {mode!r}")
        groups = self.model.geom_group.copy()
        try:
            self.model.geom_group[self._culled(camera)] = _CULLED_GROUP
            r.update_scene(self.data, camera=camera)
        finally:
            self.model.geom_group[:] = groups
        img = r.render()
        if mode == "segmentation":
            ids = img[..., 0].astype(np.int32)
            ids[img[..., 1] != int(mujoco.mjtObj.mjOBJ_GEOM)] = -1
            return ids
        return img.copy()

    def _culled(self, camera: str) -> np.ndarray:
        """Geoms (bool, ngeom) whose bounding sphere lies more than ``sim.render_cull_margin_m``
        outside ``camera``'s view frustum: leaving them out changes no pixel (the margin covers
        shadows cast into view) and saves most of the software renderer's vertex work."""
        margin = self.sim_cfg.render_cull_margin_m
        m, d = self.model, self.data
        if margin is None:
            return np.zeros(m.ngeom, dtype=bool)
        cid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        R = d.cam_xmat[cid].reshape(3, 3)  # columns: camera x (right), y (up), z (backwards) in world
        c = (d.geom_xpos - d.cam_xpos[cid]) @ R
        x, y, depth = c[:, 0], c[:, 1], -c[:, 2]
        ty = math.tan(math.radians(m.cam_fovy[cid]) / 2.0)
        tx = ty * self.rig.width / self.rig.height
        r = m.geom_rbound + margin
        # a sphere is outside a frustum plane through the optical centre with unit normal n when
        # n·c > r; the side planes' normals are (±1, 0, −t)/√(1+t²) in (x, y, depth)
        out = (depth < -r) | (np.abs(x) - tx * depth > r * math.hypot(1.0, tx)) \
            | (np.abs(y) - ty * depth > r * math.hypot(1.0, ty))
        out &= m.geom_rbound > 0  # planes and height fields have no bounding sphere (rbound 0): always drawn
        return out

    def render_stereo(self) -> tuple[np.ndarray, np.ndarray]:
        """Left and right images, 8-bit BGR (OpenCV order), with sensor noise of ``image_noise_sigma``
        (grey levels, independent per pixel and camera; from the seed, so a run repeats exactly)."""
        pair = []
        for cam in ("left", "right"):
            img = self.render(cam, "rgb")[..., ::-1]
            sigma = self.sim_cfg.image_noise_sigma
            if sigma > 0:
                noise = self._image_rng.normal(0.0, sigma, img.shape[:2])[..., None]  # luminance noise
                img = np.clip(img + noise, 0, 255).astype(np.uint8)
            pair.append(np.ascontiguousarray(img))
        return pair[0], pair[1]

    def render_map(self, size_px: int = 1024) -> np.ndarray:
        """Top-down orthographic RGB view of the whole site, north up; pixel (u, v) ↔ map (x, y) via :meth:`map_pixel`."""
        self._require()
        if self._map_renderer is None:
            self._map_renderer = self._new_renderer(size_px, size_px)
        r = self._map_renderer
        r.update_scene(self.data, camera="topdown")
        return r.render().copy()

    def map_pixel(self, x, y, size_px: int = 1024):
        """Pixel (u, v) of map point(s) (x, y) in :meth:`render_map`'s image."""
        half = self.scenario.terrain.half_size_m
        u = (np.asarray(x) + half) / (2 * half) * size_px - 0.5
        v = (half - np.asarray(y)) / (2 * half) * size_px - 0.5
        return u, v

    def camera_pose(self, camera: str = "left") -> tuple[np.ndarray, np.ndarray]:
        """World position (3,) and rotation (3, 3) of the optical frame (x right, y down, z forward)."""
        cid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        pos = self.data.cam_xpos[cid].copy()
        R = self.data.cam_xmat[cid].reshape(3, 3) @ np.diag([1.0, -1.0, -1.0])
        return pos, R

    def project(self, points: np.ndarray, camera: str = "left") -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N, 2) and depths z (N,) of map points (N, 3) in ``camera``."""
        pos, R = self.camera_pose(camera)
        pc = (np.asarray(points, dtype=np.float64) - pos) @ R
        z = pc[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.rig.fx * pc[:, 0] / z + self.rig.cx
            v = self.rig.fy * pc[:, 1] / z + self.rig.cy
        return np.column_stack([u, v]), z


def _bricks(tex: np.ndarray) -> np.ndarray:
    """Draw mortar lines of a running-bond brick pattern on a square texture."""
    out = tex.copy()
    n = tex.shape[0]
    row = max(4, n // 16)
    for r0 in range(0, n, row):
        out[r0: r0 + 1] = (out[r0: r0 + 1] * 0.6).astype(np.uint8)
        off = (row if (r0 // row) % 2 else 0)
        for c0 in range(off, n, 2 * row):
            out[r0: r0 + row, c0: c0 + 1] = (out[r0: r0 + row, c0: c0 + 1] * 0.6).astype(np.uint8)
    return out
