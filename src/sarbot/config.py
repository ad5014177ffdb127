"""sarbot's one configuration file: typed defaults, loaded from YAML, validated at start.

Every section is a pydantic model with ``extra="forbid"``, so a misspelt key is an
error that names the key and the section, not a silently ignored setting.
Units are SI and radians unless the key name says otherwise (``_px``, ``_deg``).

Subsystems add their section here as a field of :class:`Config`; the section's
model lives beside the code that uses it when it is only used there.
"""

from __future__ import annotations

import difflib
import json
import math
import re
import stat
from pathlib import Path
from typing import Any, Literal, get_args

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator


class Section(BaseModel):
    """Base of every config section: unknown keys are errors, values are frozen. A file's values are
    checked strictly (:func:`config_from_dict`): no ``true`` for a number, no ``"1"`` for a float, no
    ``.inf``/``.nan`` where a finite number is meant."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class CameraConfig(Section):
    """Default stereo rig (the simulator's, SPEC §6) when no calibration file is given.

    Intrinsics of the rectified left camera in pixels, image origin top-left;
    ``baseline_m`` is the distance between the optical centres (right camera at -x
    of the left one in the camera frame). ``height_m`` and ``pitch_rad`` (positive
    = looking down) are the nominal mounting, used only as priors and for metric
    roughness when no ground line gives them.
    """

    width: int = Field(640, gt=0)
    height: int = Field(480, gt=0)
    fx: float = Field(492.8, gt=0)  # 66° horizontal FOV at 640 px
    fy: float = Field(492.8, gt=0)
    cx: float = 319.5
    cy: float = 239.5
    baseline_m: float = Field(0.12, gt=0)
    height_m: float = Field(1.0, gt=0)
    pitch_rad: float = Field(0.26, ge=-1.57, le=1.57)


class StereoConfig(Section):
    """OpenCV semi-global matcher (``cv2.StereoSGBM``) parameters.

    ``num_disparities`` must be a positive multiple of 16, or ``"auto"``: enough for
    the nearest depth of interest, ceil16(fx·B / ``min_depth_m``), at most
    ``max_auto_disparities`` (64 for the default rig, 128 for KITTI). ``block_size``
    odd. P1/P2 are the factors of ``block_size**2`` (OpenCV's recommended scaling).
    """

    min_disparity: int = 0
    num_disparities: int | Literal["auto"] = "auto"
    min_depth_m: float = Field(1.0, gt=0.0)
    max_auto_disparities: int = Field(128, ge=16)
    block_size: int = Field(5, ge=1, le=11)
    p1_factor: int = Field(8, ge=0)
    p2_factor: int = Field(32, ge=0)
    uniqueness_ratio: int = Field(10, ge=0, le=100)
    speckle_window_size: int = Field(100, ge=0)
    speckle_range: int = Field(2, ge=0)
    disp12_max_diff: int = 1
    pre_filter_cap: int = Field(63, ge=1, le=63)
    mode: Literal["sgbm", "3way", "hh", "hh4"] = "3way"
    # Match every n-th row only (the pair is first averaged down vertically), then
    # repeat rows back to full size. Epipolar lines are rows, so this keeps the
    # horizontal — disparity — resolution while the matcher does 1/n of the work.
    row_step: int = Field(2, ge=1, le=4)
    # Match the left image's first num_disparities columns too (OpenCV skips them).
    pad_left: bool = True
    # Pixels whose left-image neighbourhood (block_size × block_size) has an
    # intensity standard deviation below this (grey levels) get no disparity: SGM
    # would otherwise smear its neighbours' disparity over sky and blank walls.
    texture_threshold: float = Field(0.0, ge=0.0)

    @model_validator(mode="after")
    def _check(self) -> "StereoConfig":
        if self.num_disparities != "auto" and (self.num_disparities <= 0 or self.num_disparities % 16):
            raise ValueError(f"num_disparities must be 'auto' or a positive multiple of 16, got {self.num_disparities}")
        if self.block_size % 2 == 0:
            raise ValueError(f"block_size must be odd, got {self.block_size}")
        if self.p2_factor < self.p1_factor:
            raise ValueError(f"p2_factor ({self.p2_factor}) must be >= p1_factor ({self.p1_factor})")
        return self


class GroundLineConfig(Section):
    """Hough search for the ground line in the v-disparity image (SPEC §1).

    A cell of I_V votes if it holds at least ``min_cell_votes`` pixels and at least
    ``row_fraction`` of its row's largest cell. Segments are kept only if they are
    consistent with a ground plane: disparity grows downwards with a slope that
    implies a camera height in ``[min_camera_height_m, max_camera_height_m]``, and a
    horizon that implies a pitch within ``max_pitch_deviation_rad`` of the nominal one.
    """

    min_cell_votes: int = Field(3, ge=1)
    row_fraction: float = Field(0.15, ge=0.0, le=1.0)
    hough_threshold: int = Field(30, ge=1)
    min_length_px: int = Field(40, ge=2)
    max_gap_px: int = Field(12, ge=0)
    theta_step_deg: float = Field(0.5, gt=0.0, le=5.0)
    # Ground is within this of the camera's nominal pitch (0 when unknown): the
    # terrain's own slope plus the robot's pitching.
    max_pitch_deviation_rad: float = Field(0.35, gt=0.0)
    # With a known mounting height (camera.height_m), the line's implied height stays
    # within ×/÷ this of it.
    height_tolerance: float = Field(1.4, gt=1.0)
    min_camera_height_m: float = Field(0.2, gt=0.0)
    max_camera_height_m: float = Field(3.0, gt=0.0)
    refine_tolerance_px: float = Field(2.0, gt=0.0)
    min_rows: int = Field(20, ge=2)
    # Ground surface (beyond the chapter, see perception/ground.py): the line tilted
    # for camera roll, and bent to follow terrain that leaves the plane by up to
    # profile_max_offset_m in height (0 = not bent).
    tilt: bool = True
    profile_max_offset_m: float = Field(0.25, ge=0.0)
    profile_min_offset_px: float = Field(1.0, ge=0.0)
    profile_min_support: int = Field(40, ge=1)
    # Temporal smoothing between frames (beyond the chapter), off by default.
    smoothing: float = Field(0.0, ge=0.0, lt=1.0)
    max_jump_px: float = Field(8.0, gt=0.0)

    @model_validator(mode="after")
    def _check(self) -> "GroundLineConfig":
        if self.max_camera_height_m <= self.min_camera_height_m:
            raise ValueError("max_camera_height_m must be larger than min_camera_height_m")
        return self


class TraversabilityConfig(Section):
    """Classification around the ground line and the per-column obstacle function.

    Roughness (the chapter's single robot parameter) is either ``roughness_m``, the
    largest step in metres the robot drives over (default 0.2 m), or, when
    ``roughness_m`` is null, ``roughness_px``: a fixed half-width of the ground band
    in v-disparity space (disparity pixels, as in the chapter). Metres are converted
    per row: a point at disparity d on a row with ground disparity d_g
    stands h = H·(1 − d_g/d) above the ground plane (H the camera height from the
    line). ``min_band_px`` keeps the metric band from shrinking below the matcher's
    noise at long range.
    """

    roughness_px: float = Field(4.0, gt=0.0)
    roughness_m: float | None = Field(0.2, gt=0.0)
    min_band_px: float = Field(1.5, ge=0.0)
    # Obstacle function f(α): nearest obstacle per column, mapped to [0, 1].
    stop_distance_m: float = Field(0.8, gt=0.0)
    free_distance_m: float = Field(6.0, gt=0.0)
    min_obstacle_pixels: int = Field(8, ge=1)
    inflate_m: float = Field(0.45, ge=0.0)
    # Sloping terrain: obstacle pixels less than slope_release_m above the ground
    # surface, on a surface that rises at most slope_release_max_rad above the ground
    # plane (read from the growth of their disparity down the image), are ground rising,
    # not an upright obstacle (slope_release_m 0 = off). The sim's robot drives slopes up
    # to 0.40 rad (sim.max_slope_rad).
    slope_release_m: float = Field(0.3, ge=0.0)
    slope_release_max_rad: float = Field(0.35, gt=0.0, lt=1.5)
    # No ground line in a frame: still label obstacles against the nominal mounting
    # (camera.height_m, camera.pitch_rad) when it is known; f(α) stays 0 (blocked).
    nominal_fallback: bool = True
    # the traversability node trusts a frame only when this share of the pixels of the image's lower half
    # (the ground ahead) has a disparity: simulated frames on the site had 0.88-0.96 (320x240 and 160x120),
    # random bytes 0.13-0.49 (up to 0.49 at 160x120), a frozen right image 0.30-0.38 (docs/faults.md);
    # below it the frame is blocked
    min_valid_fraction: float = Field(0.7, ge=0.0, le=1.0)
    # ... counting only its textured pixels (intensity std over trust_texture_window_px squared of at least
    # trust_texture_std grey levels):
    # sky and blank surfaces match in no stereo, and a robot pitched up on a bank has sky in the lower
    # half (field seed 217: 35 % sky, 0.93 of the rest matched; random bytes 0.10, a frozen right image
    # 0.32); with less than min_textured_fraction of it textured the frame is not trusted either
    trust_texture_std: float = Field(2.0, ge=0.0)
    trust_texture_window_px: int = Field(7, ge=3, le=31)  # odd: a window centred on its pixel
    min_textured_fraction: float = Field(0.3, ge=0.0, le=1.0)
    ground: GroundLineConfig = GroundLineConfig()

    @model_validator(mode="after")
    def _check(self) -> "TraversabilityConfig":
        if self.free_distance_m <= self.stop_distance_m:
            raise ValueError("free_distance_m must be larger than stop_distance_m")
        if self.trust_texture_window_px % 2 == 0:
            raise ValueError(f"trust_texture_window_px must be odd (a window centred on its pixel), got {self.trust_texture_window_px}")
        return self


BEHAVIOUR_NAMES = ("obey_joystick", "avoid_obstacles", "go_to_goal")


class GridConfig(Section):
    """The decision grid of the behaviours: v ∈ [0, v_max_mps] × α ∈ [−alpha_max_rad, alpha_max_rad].

    α is the steering direction relative to the robot's heading (rad, positive =
    left, REP 103); ``n_v`` × ``n_alpha`` samples including both ends.
    """

    v_max_mps: float = Field(1.0, gt=0.0)
    alpha_max_rad: float = Field(3.141592653589793, gt=0.0, le=3.141592653589793)  # π: the goal may lie behind
    n_v: int = Field(41, ge=2)
    n_alpha: int = Field(61, ge=3)


class JoystickConfig(Section):
    """Obey joystick (eq. 4.5): a Gaussian around the stick's (v, α), max 1."""

    sigma_v_mps: float = Field(0.15, gt=0.0)
    sigma_alpha_rad: float = Field(0.15, gt=0.0)
    timeout_s: float = Field(0.5, gt=0.0)


class AvoidConfig(Section):
    """Stereo obstacle avoidance (eq. 4.6): o = f(α) / (1 + |v·f(α)/c|).

    ``c_mps`` is the printed c (a speed: larger = weaker speed penalty);
    ``prior_outside_fov`` is f for directions the camera does not see.
    """

    c_mps: float = Field(5.0, gt=0.0)
    prior_outside_fov: float = Field(0.5, ge=0.0, le=1.0)
    timeout_s: float = Field(0.5, gt=0.0)


class GoalConfig(Section):
    """Go to goal (eqs. 4.7–4.9): o = 1/(1 + ((α−θ)/β)²) · o^v(v)."""

    beta_rad: float = Field(0.5, gt=0.0)
    slow_distance_m: float = Field(0.5, ge=0.0)  # below navigation.reach_radius_m (checked), else it stops short
    timeout_s: float = Field(1.0, gt=0.0)


class WeightIntervalConfig(Section):
    """An operator's interval [low, high] for one behaviour's weight (Steuer)."""

    low: float = Field(0.0, ge=0.0, le=1.0)
    high: float = Field(1.0, ge=0.0, le=1.0)

    @model_validator(mode="after")
    def _check(self) -> "WeightIntervalConfig":
        if self.high < self.low:
            raise ValueError(f"high ({self.high}) must be >= low ({self.low})")
        return self


def _default_weights() -> dict[str, float]:
    return {"obey_joystick": 0.4, "avoid_obstacles": 0.35, "go_to_goal": 0.25}


def _default_intervals() -> dict[str, WeightIntervalConfig]:
    return {
        "obey_joystick": WeightIntervalConfig(low=0.2, high=0.6),
        "avoid_obstacles": WeightIntervalConfig(low=0.2, high=0.6),
        "go_to_goal": WeightIntervalConfig(low=0.1, high=0.5),
    }


class FusionConfig(Section):
    """Behaviour fusion (chapter §4.5.3, SPEC §3); ``strategy`` is chosen by name.

    ``weights`` are the operator's weights (renormalised onto the simplex over the
    active behaviours); ``intervals`` the operator's weight intervals (interval
    weights and the combined method); ``p`` the goal-programming exponent
    (``inf`` allowed; the combined method needs 1 < p < ∞); ``ideal`` the ideal
    point o*; ``lam`` (YAML key ``lambda``, the chapter's symbol; ``lam`` in Python, where
    ``lambda`` is a keyword) the combined method's λ ∈ [0, 1];
    ``history`` the reliability window h in ticks, ``reliability_gain`` the step
    of the iterative activity update, activities start at ``initial_activity``;
    ``reliability_spread_*`` normalise the spread of the preferred v and α (the
    c_j of eq. 4.10: σ_j = min(1, std_j / spread_j)).
    """

    model_config = ConfigDict(extra="forbid", frozen=True, validate_by_alias=True, validate_by_name=True,
                              serialize_by_alias=True)

    strategy: Literal["weighted-sum", "interval-weights", "goal-programming", "reliability", "combined"] = "combined"
    weights: dict[str, float] = Field(default_factory=_default_weights)
    intervals: dict[str, WeightIntervalConfig] = Field(default_factory=_default_intervals)
    p: float = Field(2.0, ge=1.0)
    ideal: dict[str, float] = Field(default_factory=dict)
    lam: float = Field(0.5, ge=0.0, le=1.0, alias="lambda")
    history: int = Field(10, ge=2)
    reliability_gain: float = Field(0.2, gt=0.0, le=1.0)
    initial_activity: float = Field(0.5, ge=0.0, le=1.0)
    reliability_spread_mps: float = Field(0.5, gt=0.0)  # std of the preferred v that means "no trust"
    reliability_spread_rad: float = Field(0.5, gt=0.0)  # std of the preferred α that means "no trust"

    @model_validator(mode="after")
    def _check(self) -> "FusionConfig":
        for what, mapping in (("weights", self.weights), ("intervals", self.intervals), ("ideal", self.ideal)):
            unknown = sorted(set(mapping) - set(BEHAVIOUR_NAMES))
            if unknown:
                raise ValueError(f"{what}: unknown behaviour(s) {unknown}; expected names from {list(BEHAVIOUR_NAMES)}")
        if any(w < 0 for w in self.weights.values()):
            raise ValueError(f"weights must be >= 0, got {self.weights}")
        if any(not 0.0 <= o <= 1.0 for o in self.ideal.values()):
            raise ValueError(f"ideal values must lie in [0, 1], got {self.ideal}")
        lows = sum(self.intervals[n].low for n in BEHAVIOUR_NAMES if n in self.intervals)
        highs = sum(self.intervals[n].high if n in self.intervals else 1.0 for n in BEHAVIOUR_NAMES)
        if lows > 1.0 + 1e-9 or highs < 1.0 - 1e-9:
            raise ValueError(f"intervals admit no weights on the simplex (sum of lows {lows:.3g} must be <= 1 <= sum of highs {highs:.3g})")
        return self


class SafetyConfig(Section):
    """Safety layer beyond the chapter (SPEC §3).

    Speed cap v ≤ sqrt(2·decel_mps2·(d − stop_distance_m)) with d the nearest
    obstacle (m, from the robot centre) among the columns within ``window_rad`` of
    the chosen α; ``v_unknown_mps`` caps directions the camera does not see or
    when the obstacle data are older than ``obstacle_timeout_s``; a command older
    than ``command_timeout_s`` gives zero speed. The current heading is checked as
    well as α (the base moves along its heading while it turns). Obstacle points
    remembered until the robot has driven ``memory_distance_m`` further, within
    ``memory_radius_m`` (seen earlier, perhaps
    now beside or behind the camera's view) cap the speed too when they lie in the
    corridor of half-width ``corridor_half_width_m`` along the heading or along α.
    """

    decel_mps2: float = Field(0.6, gt=0.0)
    stop_distance_m: float = Field(0.9, ge=0.0)  # from the centre: the front (0.6 m out) stops 0.3 m short
    window_rad: float = Field(0.12, ge=0.0)
    v_unknown_mps: float = Field(0.3, ge=0.0)
    command_timeout_s: float = Field(0.3, gt=0.0)
    obstacle_timeout_s: float = Field(0.5, gt=0.0)
    # obstacles seen before and now outside the view (a short memory in the map frame)
    corridor_half_width_m: float = Field(0.45, ge=0.0)  # half the 0.8 m wide footprint and 5 cm (0.5 held it in doorways a tight plan passes)
    memory_distance_m: float = Field(20.0, ge=0.0)  # forget after driving this far (odometry drift)
    memory_radius_m: float = Field(4.0, gt=0.0)
    memory_cell_m: float = Field(0.25, gt=0.0)  # one remembered point per cell of this size
    # held still by an obstacle ahead, the robot turns in place towards its goal when nothing seen or
    # remembered is this near its centre (turning sweeps the 1.2 x 0.8 m footprint's corners, 0.72 m out)
    turn_clearance_m: float = Field(0.8, ge=0.0)
    backup_speed_mps: float = Field(0.2, ge=0.0)  # nearer than that, it backs off this fast (0: never)
    backup_time_s: float = Field(2.0, ge=0.0)  # ... for this long once begun
    # ... or, held by an obstacle it remembers, until that is this far ahead (from the centre), where the
    # camera sees the ground again (beyond mission.map_clear_from_m, 2 m: checked) and so sees it or sees it gone: from
    # 0.9 m, 0.4 m back left it in the blind zone, and a phantom from a pitched frame held the robot
    # rocking back and forth before it for 30 s (field 221). 0: backup_time_s only
    look_again_m: float = Field(2.3, ge=0.0)
    # a view it cannot read (columns unknown) with a remembered obstacle this near ahead (from the centre)
    # is taken as too close to see (stereo needs stereo.min_depth_m, 1 m from the camera): it backs off as
    # above instead of standing for good in front of a wall (passages seed 26); otherwise it stands
    blind_backoff_m: float = Field(1.5, ge=0.0)
    memory_min_hits: int = Field(3, ge=1)  # frames that must put a point in a cell before it counts (stereo speckles stopped the robot)
    memory_max_hits: int = Field(12, ge=1)  # ... and where its evidence stops growing (as mission.map_max_hits)
    # every reported victim is an obstacle disc of this radius round its report for the safety layer
    # too (a body lying flat is below the roughness, so stereo does not stop the robot before it; field
    # seed 1: turning round a keep-out disc the robot drove onto a supine victim); 1.2 m: half a body
    # (0.85 m) and some of the report's error (0.6-1.2 m mean) — with 0.8 m the robot's corner touched
    # a body's end 1.4 m from its report (field 21)
    person_clearance_m: float = Field(1.2, ge=0.0)


class ControlConfig(Section):
    """Behaviour-based control (SPEC §3): grid, the three behaviours, fusion, safety."""

    grid: GridConfig = GridConfig()
    joystick: JoystickConfig = JoystickConfig()
    avoid: AvoidConfig = AvoidConfig()
    goal: GoalConfig = GoalConfig()
    fusion: FusionConfig = FusionConfig()
    safety: SafetyConfig = SafetyConfig()
    turn_time_constant_s: float = Field(0.6, gt=0.0)  # base turns towards α with ω = α / τ
    max_turn_rate_radps: float = Field(1.2, gt=0.0)


class PlannerConfig(Section):
    """A* on the ENU occupancy grid of obstacles already seen (SPEC §4).

    Cells closer than ``inflate_m`` to an obstacle are blocked; within
    ``inflate_m + margin_m`` they cost up to ``margin_cost`` extra per metre.
    The go-to-goal target is the first path point at least ``lookahead_m`` ahead. Every reported
    victim blocks and costs like an obstacle of radius ``victim_clearance_m`` around its report
    (a body is up to 1.8 m long and the report about 1 m off): the robot plans around people.
    """

    resolution_m: float = Field(0.25, gt=0.0)
    inflate_m: float = Field(0.55, ge=0.0)
    # no path with inflate_m: plan again with this (the robot is 0.8 m wide): doorways narrowed by stereo noise
    tight_inflate_m: float | None = Field(0.45, ge=0.0)
    # a path at this inflation shorter by squeeze_saving_m than the one at inflate_m is taken instead:
    # the map's doorway, narrowed by the pose's GPS noise (marks of one wall end ±0.5 m apart), is tried
    # and the live stereo view threads it or shows it shut (passages 26: a 1.7 m gap, 1.0 m open on
    # the map, went round a 60 m detour). None: never
    squeeze_inflate_m: float | None = Field(0.3, ge=0.0)
    squeeze_saving_m: float = Field(6.0, gt=0.0)
    margin_m: float = Field(0.6, ge=0.0)
    margin_cost: float = Field(4.0, ge=0.0)
    lookahead_m: float = Field(1.5, gt=0.0)
    replan_period_s: float = Field(1.0, gt=0.0)
    size_m: float = Field(80.0, gt=0.0)
    # the path keeps this round each reported victim (plus inflate_m): 1.5 m, the safety disc's 1.2 m and more
    victim_clearance_m: float = Field(1.5, ge=0.0)
    # paths stay within this of the box of the waypoints and the start (a geofence): round a wall's
    # end, A* took the robot out of the site (passages seeds 12 and 1, with 10 m here)
    geofence_margin_m: float = Field(5.0, gt=0.0)
    # and within this of where the robot was when the waypoints came: room to turn and back off there,
    # no more (with 5 m round a start 4 m in from the site's edge, passages 18 drove off the site)
    geofence_start_margin_m: float = Field(2.0, gt=0.0)


class LocalizationConfig(Section):
    """The pose filter (``navigation.localization.PoseFilter``): what it assumes of its sensors.

    GPS fixes scatter by ``gps_sigma_m`` (per axis, white noise and slow bias together) at
    the antenna, ``gps_antenna_m`` (forward, left) from base_link; the compass by
    ``heading_sigma_rad``. Odometry errs by ``odom_trans_sigma`` of each distance, by
    ``odom_yaw_sigma_per_m`` rad per metre and ``odom_yaw_sigma_per_rad`` of each turn, plus
    ``slip_sigma_m`` per step. A fix or heading with squared Mahalanobis distance above
    ``gate_chi2`` is rejected; ``max_rejections`` rejected fixes in a row over at least
    ``restart_after_s`` restart the filter.
    """

    # the sim's differential GPS: sqrt(0.2² + 0.3²) ≈ 0.36 m (with a standalone receiver's 0.5 and 0.8: 1.0)
    gps_sigma_m: float = Field(0.4, gt=0.0)
    gps_antenna_m: tuple[float, float] = (-0.3, 0.0)
    heading_sigma_rad: float = Field(0.03, gt=0.0)
    odom_trans_sigma: float = Field(0.05, ge=0.0)
    odom_yaw_sigma_per_m: float = Field(0.02, ge=0.0)
    odom_yaw_sigma_per_rad: float = Field(0.1, ge=0.0)
    slip_sigma_m: float = Field(0.02, ge=0.0)
    gate_chi2: float = Field(13.8, gt=0.0)  # 99.9 % for 2 degrees of freedom
    max_rejections: int = Field(5, ge=1)
    # ... and only once the rejections have gone on this long (s, the fixes' stamps): a GPS jump shorter
    # than this is ridden out on odometry (after 5 rejected fixes, 1 s, a 50 m jump moved the pose 50 m)
    restart_after_s: float = Field(20.0, ge=0.0)
    # a slow GPS drift passes the gate fix by fix: the GPS's displacement over drift_window_s against
    # odometry's (navigation.localization.GpsOdometryCheck); a gap beyond drift_threshold_m + drift_per_m
    # x the distance driven stops the fixes (dead reckoning) until they agree again for drift_trust_after_s.
    # drift_window_s 0: no check. Chosen on simulated drives (scripts/gps_drift_check.py, docs/faults.md)
    drift_window_s: float = Field(20.0, ge=0.0)
    drift_threshold_m: float = Field(3.0, gt=0.0)
    drift_per_m: float = Field(0.05, ge=0.0)
    drift_trust_after_s: float = Field(5.0, ge=0.0)


class NavigationConfig(Section):
    """GPS and waypoints (SPEC §4): the ENU datum, waypoint checks, the planner.

    The map frame is ENU at the datum (x east, y north, z up; REP 105).
    """

    datum_lat_deg: float = Field(50.8440, ge=-90.0, le=90.0)
    datum_lon_deg: float = Field(4.3960, ge=-180.0, le=180.0)
    datum_alt_m: float = 0.0
    max_radius_m: float = Field(2000.0, gt=0.0)
    # the robot counts a waypoint reached when its own pose is this close: tighter than the score's
    # mission.waypoint_radius_m (1.5 m) because its pose is off by the GPS's bias (~1 m with the
    # standalone receiver it was chosen with, on field seed 0; ~0.4 m with the default differential one)
    reach_radius_m: float = Field(0.75, gt=0.0)
    min_separation_m: float = Field(0.5, ge=0.0)
    # a waypoint the robot came no closer to by give_up_progress_m (along its path) in give_up_s is
    # given up and the next one taken: held before an obstacle, one stalled waypoint ended the mission
    give_up_s: float = Field(25.0, gt=0.0)
    give_up_progress_m: float = Field(1.0, gt=0.0)
    # held: driving itself, the robot moved less than held_move_m in held_s (the safety layer holds it
    # before something, or it rocks between two ways round): the path held_block_ahead_m ahead is taken
    # as blocked (a keep-out disc of held_block_radius_m, forgotten after held_forget_s, when the
    # waypoint changes, or as the oldest of more than held_max_blocks) and replanned, so it goes another
    # way before the waypoint is given up; more discs round a robot that stands on boxed it in, and
    # every waypoint left was given up as unreachable
    held_s: float = Field(8.0, gt=0.0)
    held_move_m: float = Field(0.5, gt=0.0)
    held_block_ahead_m: float = Field(1.2, gt=0.0)
    held_block_radius_m: float = Field(0.3, gt=0.0)
    held_forget_s: float = Field(120.0, gt=0.0)
    held_max_blocks: int = Field(3, ge=1)
    planner: PlannerConfig = PlannerConfig()
    localization: LocalizationConfig = LocalizationConfig()


class SimConfig(Section):
    """The simulated crisis site (SPEC §6): world, robot, GPS, rendering and exports.

    The stereo rig is the ``camera`` section; the GPS datum is ``navigation``'s. The robot
    turns towards a commanded direction α with yaw rate ω = α / ``turn_time_constant_s``
    (clipped to ``max_yaw_rate_radps``). Ground with a slope above ``max_slope_rad`` is an
    obstacle in the ground truth; debris lower than ``low_obstacle_m`` counts as ground.
    """

    scenario: Literal["field", "rubble", "passages"] = "field"
    seed: int = Field(0, ge=0)
    size_m: float = Field(50.0, ge=30.0, le=200.0)
    timestep_s: float = Field(0.002, gt=0.0, le=0.01)
    control_period_s: float = Field(0.02, gt=0.0, le=0.2)
    max_speed_mps: float = Field(1.0, gt=0.0, le=3.0)
    max_yaw_rate_radps: float = Field(1.0, gt=0.0)
    turn_time_constant_s: float = Field(0.6, gt=0.0)
    camera_x_m: float = 0.48  # stereo rig ahead of base_link
    # multisampling of the offscreen renders (MuJoCo's default 4): with 0 a stereo pair renders 2-3x
    # faster on the CPU (more so under the sun's shadows) but edges alias
    render_samples: int = Field(4, ge=0, le=16)
    shadow_size: int = Field(1024, ge=0, le=8192)
    shadow_clip: float = Field(0.25, gt=0.0, le=1.0)  # shadow-map half-size around the robot / site size
    mesh_slices: int = Field(12, ge=6, le=64)  # tessellation of round geoms (MuJoCo's default 28)
    # Camera renders skip geoms whose bounding sphere lies more than this outside the camera's view
    # frustum (software GL is vertex-bound on the site's ~440 geoms); the margin keeps whatever can
    # cast a shadow into view (walls up to 2.6 m at the lowest sun, 0.45 rad: 5.4 m). null: draw all.
    render_cull_margin_m: float | None = Field(6.0, ge=0.0)
    terrain_spacing_m: float = Field(0.5, gt=0.0, le=2.0)
    ground_texture_m: float = Field(4.0, gt=0.0)  # one ground texture tile spans this many metres
    # ground beyond the site's edge (a camera near the edge would see the sky below the horizon)
    apron_m: float = Field(30.0, ge=0.0)  # 0: none
    # the GPS receiver's error per horizontal axis: white noise of gps_sigma_m on each fix plus a bias
    # wandering with spread gps_bias_sigma_m and correlation time gps_bias_tau_s. The defaults are a
    # differential GPS's, as the chapter's robot carries (95 % of fixes within 0.9 m); a standalone
    # receiver is about 0.5 m and 0.8 m with gps_differential false (docs/robot.md, "The GPS receiver")
    gps_sigma_m: float = Field(0.2, ge=0.0)
    gps_bias_sigma_m: float = Field(0.3, ge=0.0)
    gps_bias_tau_s: float = Field(60.0, gt=0.0)
    gps_differential: bool = True  # what the fixes say they are: GGA fix quality 2 (DGPS) or 1 (GPS)
    heading_sigma_rad: float = Field(0.02, ge=0.0)
    odom_trans_sigma: float = Field(0.03, ge=0.0)  # wheel odometry: relative error of each distance
    odom_yaw_sigma_per_m: float = Field(0.01, ge=0.0)  # ... yaw error per metre driven (rad/m)
    odom_yaw_sigma_per_rad: float = Field(0.05, ge=0.0)  # ... and per radian turned
    max_slope_rad: float = Field(0.40, gt=0.0, lt=1.57)
    low_obstacle_m: float = Field(0.10, ge=0.0)  # debris lower than this is ground in the ground truth
    image_noise_sigma: float = Field(0.0, ge=0.0, le=50.0)  # camera noise, grey levels (8-bit); off by default
    min_victim_pixels: int = Field(60, ge=1)
    export_spacing_m: float = Field(1.0, gt=0.0)  # distance driven between exported frames
    no_person_share: float = Field(0.2, ge=0.0, lt=1.0)


class VictimsTrainConfig(Section):
    """The cascade trainer's parameters (``sarbot victims train``; flags override), names as traincascade's.

    Window ``width`` × ``height`` px (a lying body is wide); ``mode`` the Haar set
    (BASIC, CORE, ALL); ``boost_type`` GAB (Gentle) or DAB (Discrete); per stage
    hit rate ≥ ``min_hit_rate`` and false alarm ≤ ``max_false_alarm`` with at most
    ``max_weak_count`` stumps, ``num_neg`` mined negatives (at most ``max_per_image``
    from one image, scanned at ``mine_scale_factor`` steps of ``mine_step`` px) and
    ``features_per_stage`` features drawn from the set. Boxes smaller than
    ``min_box_width_px`` × ``min_box_height_px``, or less than ``min_box_aspect`` times as wide as
    tall, are not used as positives; ``jitter`` shifted/scaled copies are added per box.
    """

    width: int = Field(40, ge=6)
    height: int = Field(12, ge=6)
    mode: Literal["BASIC", "CORE", "ALL"] = "BASIC"
    boost_type: Literal["GAB", "DAB"] = "GAB"
    stages: int = Field(15, ge=1)
    min_hit_rate: float = Field(0.995, gt=0.5, le=1.0)
    max_false_alarm: float = Field(0.5, gt=0.0, lt=1.0)
    max_weak_count: int = Field(100, ge=1)
    num_neg: int = Field(4000, ge=1)
    features_per_stage: int = Field(10000, ge=1)
    mine_scale_factor: float = Field(1.25, gt=1.0)
    mine_step: int = Field(2, ge=1)
    max_per_image: int = Field(40, ge=1)
    bins: int = Field(256, ge=0)  # histogram boosting with this many bins per feature; 0 = exact thresholds (sorted values)
    mine_with_opencv: bool = True  # scan backgrounds with cv2.CascadeClassifier (exactly our decisions, faster)
    min_acceptance: float = Field(1e-6, ge=0.0)  # stop (successfully) once the cascade accepts fewer background windows
    jitter: int = Field(3, ge=0)
    min_box_width_px: float = Field(30.0, ge=0.0)
    min_box_height_px: float = Field(8.0, ge=0.0)
    # 0: any shape; e.g. 1.3 for a lying cascade fed real "victim" boxes of every pose (only bodies across the view)
    min_box_aspect: float = Field(0.0, ge=0.0)
    seed: int = Field(0, ge=0)
    jobs: int = Field(2, ge=1)

    @property
    def window(self) -> tuple[int, int]:
        """The cascade window (width, height) px."""
        return (self.width, self.height)

    def cascade_params(self) -> dict:
        """The boosting parameters a cascade XML records."""
        return {"boost_type": self.boost_type, "min_hit_rate": self.min_hit_rate, "max_false_alarm": self.max_false_alarm,
                "weight_trim_rate": 1.0, "max_weak_count": self.max_weak_count}


VictimStage = Literal["network", "network_verifier", "lying_cascade", "person_cascade", "box_head", "upper_body"]


class VictimsNetworkConfig(Section):
    """Stage ``network``: the centre-point network (:mod:`sarbot.victims.learned.cnn`) looks first.

    ``model``: ONNX file (MODEL.json beside it), null = the shipped one. A box is kept from peak
    heat ``threshold`` (0–1; null: the model's own, else 0.3); the tracker's detector from
    ``track_threshold`` (it confirms over frames, so it takes weaker sightings; null: the model's
    ``track_threshold``, else 0.3). With ``box_head`` or ``network_verifier`` after it (the default
    chain), that stage gets the victim boxes from its own candidate heat on and keeps them by its own
    threshold, in both detectors: the two thresholds then decide for people standing only. ``gate``:
    the lying-body cascade searches only where the victim heat reaches this (two cells around); null: everywhere.
    """

    model: str | None = None
    threshold: float | None = Field(None, gt=0.0, lt=1.0)
    track_threshold: float | None = Field(None, gt=0.0, lt=1.0)
    gate: float | None = Field(0.2, gt=0.0, lt=1.0)


class VictimsBoxHeadConfig(Section):
    """Stage ``box_head``: the network's second stage (:mod:`sarbot.victims.learned.roi`). At full
    resolution it looks at each of the network's victim boxes and the cascade's, keeps those from
    victim probability ``threshold`` on and places their boxes, looking ``passes`` times (each at
    the box placed before). ``model``: ONNX (HEAD.json beside it), null = the shipped one (for the
    shipped network only); null threshold/passes: the model's own."""

    model: str | None = None
    threshold: float | None = Field(None, gt=0.0, lt=1.0)
    passes: int | None = Field(None, ge=1, le=4)


class VictimsNetworkVerifierConfig(Section):
    """Stage ``network_verifier`` (instead of ``box_head``): boosted trees on HOG + colour
    (:mod:`sarbot.victims.learned.verify`, target network) look again at the network's victim boxes
    from the model's candidate heat on and keep those scoring ``threshold`` (null: the model's).
    ``model``: FileStorage XML, null = the shipped one (for the shipped network only)."""

    model: str | None = None
    threshold: float | None = None


class VictimsVerifierConfig(Section):
    """The lying-body cascade's verifier: a second look at each merged window (FileStorage XML
    ``model``, null = the shipped one, for the shipped cascade only); kept from ``threshold``
    (null: the model's), or from ``threshold_with_network`` when the network looks first (null: ``threshold``)."""

    model: str | None = None
    threshold: float | None = None
    threshold_with_network: float | None = 0.0


class VictimsLyingCascadeConfig(Section):
    """Stage ``lying_cascade`` (chapter §4.3): the head-left lying-body Haar cascade ``model`` (XML,
    null = the shipped one), run on the image and its mirror (head-right). Only its first
    ``stages`` stages and windows with ``min_neighbors`` neighbours are kept (null: the
    verifier's, which says what it was trained on; without one all stages and 3). Without the
    verifier's box regression the body box is the window's width and width / ``box_aspect`` high.
    ``verifier``: null = none (every window of the cascade's stages)."""

    model: str | None = None
    stages: int | None = Field(None, ge=1)
    min_neighbors: int | None = Field(None, ge=0)
    box_aspect: float = Field(5.0, gt=0.0)
    verifier: VictimsVerifierConfig | None = VictimsVerifierConfig()


class VictimsPersonVerifierConfig(VictimsVerifierConfig):
    """The person cascade's verifier (as :class:`VictimsVerifierConfig`); beside the network it keeps the
    model's own threshold too (``threshold_with_network`` null: the lying verifier's 0 is on its scale)."""

    threshold_with_network: float | None = None


class VictimsPersonCascadeConfig(VictimsLyingCascadeConfig):
    """Stage ``person_cascade``: a second Haar cascade ``model`` (XML, null = the shipped one, trained
    on real photos and simulated people) for fallen people of any pose seen nearer and from higher
    than the lying cascade's low view; its positives were mirrored, so it searches the image once and
    its boxes are ``other-pose``. The rest as ``lying_cascade`` (its ``verifier`` null = the shipped
    one for the shipped cascade only); ``box_aspect`` is its window's, square."""

    box_aspect: float = Field(1.0, gt=0.0)
    verifier: VictimsPersonVerifierConfig | None = VictimsPersonVerifierConfig()


class VictimsUpperBodyConfig(Section):
    """Stage ``upper_body``: OpenCV's stock upper-body cascade (sitting, crouching, standing people),
    on the image shrunk by ``downscale``; windows with ``min_neighbors`` neighbours kept."""

    min_neighbors: int = Field(3, ge=0)
    downscale: float = Field(2.0, ge=1.0, le=4.0)


class VictimsSearchConfig(Section):
    """How both cascades scan: ``scale_factor`` between window sizes (as ``detectMultiScale``);
    ``octave_pyramid``: each octave on the halved image (a 2-px step at every size; false: OpenCV's
    own pyramid); no window narrower than ``min_width_px`` (full-image px)."""

    scale_factor: float = Field(1.2, gt=1.0, le=2.0)
    octave_pyramid: bool = True
    min_width_px: int = Field(30, ge=0)


class VictimsStereoConfig(Section):
    """Stereo-guided search (``guided``): each window size is searched only on the rows whose
    disparities fit a body ``body_min_m``..``body_max_m`` across that wide, up to ``max_depth_m``;
    with ``disparity_check`` a detection is kept only if its own disparity makes it that wide.
    Without the disparity map the ground line stands in."""

    guided: bool = True
    body_min_m: float = Field(0.8, gt=0.0)
    body_max_m: float = Field(2.2, gt=0.0)
    max_depth_m: float = Field(30.0, gt=0.0)
    disparity_check: bool = True

    @model_validator(mode="after")
    def _check(self) -> "VictimsStereoConfig":
        if self.body_max_m <= self.body_min_m:
            raise ValueError("body_max_m must be larger than body_min_m")
        return self


class VictimsTrackConfig(Section):
    """Tracking: a victim is reported when seen in ``k`` of the last ``n`` frames within ``gate_m``
    of its track (wider far away: 3·Z²·σ_d/(fx·B) with σ_d = ``disparity_sigma_px``); only
    detections of ``kinds`` nearer than ``max_depth_m`` are placed (a person standing is no
    victim). The tracker's detector runs ``victims.stages`` without the stages in ``skip`` (it
    confirms over frames instead) and with the network's ``track_threshold``."""

    k: int = Field(3, ge=1)
    n: int = Field(5, ge=1)
    gate_m: float = Field(1.5, gt=0.0)
    disparity_sigma_px: float = Field(0.25, ge=0.0)
    max_depth_m: float = Field(25.0, gt=0.0)
    kinds: list[Literal["head-left", "head-right", "other-pose", "upper-body", "standing"]] = \
        ["head-left", "head-right", "other-pose", "upper-body"]
    skip: list[VictimStage] = ["network_verifier"]

    @model_validator(mode="after")
    def _check(self) -> "VictimsTrackConfig":
        if self.k > self.n:
            raise ValueError(f"k ({self.k}) must be <= n ({self.n})")
        return self


class VictimsConfig(Section):
    """Victim detection (SPEC §2): the detector's chain of ``stages`` (in order; each configured
    in its own section), how the cascades scan, stereo-guidance, tracking, cascade training.

    Each stage adds the people the ones before did not see; ``box_head`` (or ``network_verifier``)
    takes the second look at the network's victim boxes (and ``box_head`` at the cascade's too),
    so both need ``network`` before them.
    """

    stages: list[VictimStage] = ["network", "lying_cascade", "box_head", "upper_body"]
    network: VictimsNetworkConfig = VictimsNetworkConfig()
    network_verifier: VictimsNetworkVerifierConfig = VictimsNetworkVerifierConfig()
    lying_cascade: VictimsLyingCascadeConfig = VictimsLyingCascadeConfig()
    person_cascade: VictimsPersonCascadeConfig = VictimsPersonCascadeConfig()
    box_head: VictimsBoxHeadConfig = VictimsBoxHeadConfig()
    upper_body: VictimsUpperBodyConfig = VictimsUpperBodyConfig()
    search: VictimsSearchConfig = VictimsSearchConfig()
    stereo: VictimsStereoConfig = VictimsStereoConfig()
    track: VictimsTrackConfig = VictimsTrackConfig()
    train: VictimsTrainConfig = VictimsTrainConfig()

    @model_validator(mode="after")
    def _check(self) -> "VictimsConfig":
        self.check_stages(self.stages, "stages")
        self.check_stages(self.tracking_stages(), "stages without track.skip")
        return self

    def tracking_stages(self) -> list[str]:
        """The stages of the tracker's detector: :attr:`stages` without ``track.skip``."""
        return [s for s in self.stages if s not in self.track.skip]

    @staticmethod
    def check_stages(stages: list[str], key: str = "stages") -> None:
        """ValueError unless a detector chain names each stage once and has ``network`` before the
        stages that look again at its boxes (``box_head`` or ``network_verifier``, not both) and
        ``lying_cascade`` and ``person_cascade`` before ``box_head`` (which looks at their boxes too)."""
        if len(set(stages)) != len(stages):
            raise ValueError(f"{key} names a stage twice: {stages}")
        second = [s for s in ("box_head", "network_verifier") if s in stages]
        if len(second) > 1:
            raise ValueError(f"{key}: box_head and network_verifier both take the second look at the network's boxes; name one")
        for s in second:
            if "network" not in stages or stages.index("network") > stages.index(s):
                raise ValueError(f"{key}: {s} looks at the network's boxes, so network must come before it")
        for cascade in ("lying_cascade", "person_cascade"):
            if "box_head" in stages and cascade in stages and stages.index(cascade) > stages.index("box_head"):
                raise ValueError(f"{key}: box_head looks at the {cascade.replace('_', ' ')}'s boxes too, so {cascade} must come before it")


class MissionConfig(Section):
    """One robot's mission as the nodes run it (``sarbot run``): the simulated sensors' rates and the
    nodes' rates (Hz of simulated time; in lockstep each runs on whole physics ticks of
    ``sim.control_period_s``, so choose rates that divide the tick rate), when a headless mission
    stops, how it is scored, and the robot's name on the bus (keys ``sarbot/<robot_name>/<topic>``).

    A mission stops when every waypoint is reached, after ``time_limit_s`` of simulated time, or when
    the robot is stuck: it stayed within ``stuck_distance_m`` of one place for the last ``stuck_time_s``. A victim
    counts as found when a report lies within ``match_radius_m`` of it (as ``sarbot eval tracking``).
    """

    robot_name: str = Field("robot", pattern=r"^[A-Za-z0-9_-]+$")
    camera_rate_hz: float = Field(10.0, gt=0.0, le=60.0)
    gps_rate_hz: float = Field(5.0, gt=0.0, le=20.0)
    compass_rate_hz: float = Field(10.0, gt=0.0, le=100.0)
    odometry_rate_hz: float = Field(25.0, gt=0.0, le=100.0)
    localization_rate_hz: float = Field(25.0, gt=0.0, le=100.0)
    navigation_rate_hz: float = Field(10.0, gt=0.0, le=100.0)
    control_rate_hz: float = Field(10.0, gt=0.0, le=100.0)
    grid_period_s: float = Field(2.0, gt=0.0)  # navigation/grid is big: published at this low rate
    state_period_s: float = Field(1.0, gt=0.0)  # mission/state at least this often (and on every change)
    time_limit_s: float = Field(600.0, gt=0.0)
    stuck_time_s: float = Field(30.0, gt=0.0)
    stuck_distance_m: float = Field(0.5, ge=0.0)
    match_radius_m: float = Field(2.0, gt=0.0)
    # the score's waypoint: reached when the true path passes within this radius (the robot itself
    # drives on until its own pose is within navigation.reach_radius_m, less, to absorb its GPS error)
    waypoint_radius_m: float = Field(1.5, gt=0.0)
    # obstacle points go on the navigation map only within this range of the robot (stereo depth error
    # grows with the square of the range) and once a cell was hit in this many camera frames
    map_range_m: float = Field(6.0, gt=0.0)
    map_min_hits: int = Field(2, ge=1)
    # a cell hit in this many frames (net of misses) is confirmed: a squeeze through a doorway
    # (navigation.planner.squeeze_inflate_m) plans round confirmed cells only
    map_confirm_hits: int = Field(8, ge=1)
    # a cell's evidence stops growing here (clamped, as occupancy maps clamp their log-odds): a doorway
    # seen aslant in many frames, its gap filled by stereo, had 40-odd hits and 80 frames of looking
    # through it would have cleared it (passages 217); from here 8 frames unconfirm it, 20 clear it
    map_max_hits: int = Field(12, ge=1)
    # a camera frame that sees free ground along a column's ray (up to its nearest obstacle, within
    # map_range_m) takes map_miss_weight of a hit off each cell there, from map_clear_from_m ahead of
    # base_link on (nearer, the camera does not see the ground); a cell below map_min_hits leaves the
    # map again. Seeing free counts less than a hit: a small obstacle is not in every frame's columns
    map_clear_from_m: float = Field(2.0, ge=0.0)
    map_miss_weight: float = Field(0.5, ge=0.0)
    # what places a frame's obstacles on the map and in control's obstacle memory: "odometry", the
    # position dead-reckoned from the wheels (the map as a whole shifted by its offset from the pose,
    # sarbot.navigation.reckoning: a doorway's frames agree however the GPS wanders; the memory is
    # read at that position too), or "pose", each frame's own pose (GPS error and all)
    map_anchor: Literal["odometry", "pose"] = "odometry"
    progress_period_s: float = Field(10.0, gt=0.0)  # a progress line on stderr every this much simulated time
    # the traversability node sends obstacle ground points within this range of the camera, at most this many
    obstacle_points_range_m: float = Field(15.0, gt=0.0)
    obstacle_points_max: int = Field(300, ge=0)
    # the victims node places a frame's detections with the pose nearest the frame, if at most this old
    victim_pose_age_s: float = Field(0.5, ge=0.0)
    snapshot_width_px: int = Field(160, ge=16, le=1024)  # JPEG crop in each victim report, at most this wide
    # a sensor message stamped more than this ahead of a node's clock or behind it is dropped and counted
    # (traversability, localization: a clock step, a late frame); 0.5 s is control.safety.obstacle_timeout_s,
    # beyond which a camera frame could not drive the robot anyway
    stamp_tolerance_s: float = Field(0.5, gt=0.0)
    # a sensor that gave nothing usable for this long is reported degraded; for the camera the traversability
    # node then says "blind" each camera period (f 0, nearest unknown), which stops the robot; a pose this old
    # makes the navigation node give no goal (localization down: the robot stops)
    sensor_timeout_s: float = Field(1.0, gt=0.0)
    # the live robot (sarbot robot, sarbot run) keeps its victims tracker in this SQLite file, so a restarted
    # robot goes on with the same victims and ids (sarbot.victims.state); null or "": not kept. Headless
    # missions and benchmarks never keep one (they stay reproducible)
    victims_state_path: str | None = "sarbot-robot-victims.db"
    # a recording (--record) leaves out the images and viewer channels when the disk's free space falls
    # under record_thin_below_mib, and finishes its file (a complete log) under record_close_below_mib
    record_thin_below_mib: float = Field(512.0, ge=0.0)
    record_close_below_mib: float = Field(64.0, ge=0.0)

    @model_validator(mode="after")
    def _record_thresholds(self):
        if self.record_close_below_mib > self.record_thin_below_mib:
            raise ValueError(f"record_close_below_mib ({self.record_close_below_mib:g}) must not exceed "
                             f"record_thin_below_mib ({self.record_thin_below_mib:g})")
        return self


class StationConfig(Section):
    """The operator's station (``sarbot station``, ``sarbot run``): where its page is served, the
    token it needs (null: ``$SARBOT_TOKEN``, else a new random one each start), the SQLite file that
    keeps the victim reports, and how often it asks the robot for every report again.

    The map's background (no tiles from outside: crisis sites have no internet): ``background``, a
    top-down picture of the site (PNG or JPEG: a drone or aerial photo, north up), and
    ``background_bounds``, where its edges lie in the map frame (west, south, east, north; metres, ENU
    at the datum); both or neither (null: the map has no picture under it). ``sarbot run`` draws the
    simulated site's own top-down picture, ``site_picture_px`` square, unless a background is given."""

    host: str = "127.0.0.1"
    port: int = Field(8080, ge=0, le=65535)
    token: str | None = Field(None, min_length=8)
    db_path: str = "sarbot-station.db"
    resync_s: float = Field(2.0, gt=0.0)
    background: str | None = None
    background_bounds: tuple[float, float, float, float] | None = None
    site_picture_px: int = Field(1024, ge=64, le=4096)

    @model_validator(mode="after")
    def _check_background(self) -> "StationConfig":
        if (self.background is None) != (self.background_bounds is None):
            raise ValueError("station.background and station.background_bounds go together: give both or neither")
        if self.background_bounds is not None:
            w, s, e, n = self.background_bounds
            if not all(-1e9 < v < 1e9 for v in self.background_bounds) or not (w < e and s < n):  # NaN fails too
                raise ValueError(f"station.background_bounds must be west < east and south < north (finite metres), "
                                 f"got {list(self.background_bounds)}")
        return self


class Config(Section):
    """The whole sarbot configuration (one YAML file)."""

    camera: CameraConfig = CameraConfig()
    stereo: StereoConfig = StereoConfig()
    traversability: TraversabilityConfig = TraversabilityConfig()
    control: ControlConfig = ControlConfig()
    navigation: NavigationConfig = NavigationConfig()
    sim: SimConfig = SimConfig()
    victims: VictimsConfig = VictimsConfig()
    mission: MissionConfig = MissionConfig()
    station: StationConfig = StationConfig()

    @model_validator(mode="after")
    def _check(self) -> "Config":
        slow, reach = self.control.goal.slow_distance_m, self.navigation.reach_radius_m
        if slow >= reach:  # near the goal go-to-goal prefers v = 0: the robot would stop short of every waypoint
            raise ValueError(f"control.goal.slow_distance_m ({slow}) must be below navigation.reach_radius_m "
                             f"({reach})")
        look, clear = self.control.safety.look_again_m, self.mission.map_clear_from_m
        if 0 < look <= clear:  # backed off only that far, the camera still cannot see the ground under the obstacle
            raise ValueError(f"control.safety.look_again_m ({look}) must be 0 (off) or beyond mission.map_clear_from_m "
                             f"({clear}), from where the camera sees the ground")
        return self


class ConfigError(ValueError):
    """A config file that cannot be read or does not validate. The text is one line naming the file,
    the key by its dotted path (``control.fusion.lambda``, ``station.background_bounds[2]``), what
    was wrong and what was expected."""


# What a config file may be: a few KiB of YAML. Anything larger is not one (or a runaway alias).
MAX_CONFIG_BYTES = 1 << 20
_MAX_VALUES = 100_000  # values in one document, YAML aliases counted each time they are used
_MAX_DEPTH = 32
_MAX_ERRORS_SHOWN = 5
# Keys where an infinite value is meant (YAML ``.inf``); everywhere else a number must be finite.
# control.fusion.p = .inf: goal programming with the Chebyshev distance.
_INFINITY_ALLOWED = frozenset({("control", "fusion", "p")})


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader that also reads ``1e-3`` and ``2E5`` as numbers (YAML 1.2; PyYAML's
    YAML 1.1 rules need a dot, ``1.0e-3``, and would make a string of them). Quoted scalars stay
    strings: ``"1"`` is not a number."""


_Loader.add_implicit_resolver("tag:yaml.org,2002:float",
                              re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"), list("-+0123456789"))


def _dotted(path: tuple) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) and not isinstance(p, bool) else (("." if out else "") + str(p))
    return out or "(top level)"


def _show(v: Any) -> str:
    """A value as the YAML user wrote it, short."""
    if v is True or v is False:
        return "true" if v else "false"
    if v is None:
        return "null"
    if isinstance(v, float):
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(v, int):
        s = str(v)
        return s if len(s) <= 30 else s[:12] + f"... ({len(s)} digits)"
    if isinstance(v, str):
        r = repr(v)
        return r if len(r) <= 42 else r[:38] + "...'"
    if isinstance(v, dict):
        return "a mapping"
    if isinstance(v, (list, tuple)):
        return f"a list of {len(v)}"
    return f"a {type(v).__name__}"


def _check_values(data: dict, source: str) -> tuple[list[tuple[tuple, str]], bool]:
    """What pydantic does not see in the raw YAML: non-finite numbers (``.inf``, ``.nan``), keys that
    are not strings, values YAML has but a config has not (dates, binary, sets), alias loops, depth
    and size. Returns the errors (path, text) and whether they keep the document from validation."""
    errors: list[tuple[tuple, str]] = []
    blocking = False
    count = 0

    def walk(v: Any, path: tuple, parents: frozenset) -> None:
        nonlocal blocking, count
        count += 1
        if count > _MAX_VALUES:
            raise ConfigError(f"invalid config {source}: more than {_MAX_VALUES} values (YAML aliases expanded); "
                              f"expected a config of a few hundred keys")
        if len(path) > _MAX_DEPTH:
            errors.append((path, f"nested more than {_MAX_DEPTH} levels deep; expected a config section"))
            blocking = True
            return
        if isinstance(v, (dict, list)):
            if id(v) in parents:
                errors.append((path, "refers to itself (a YAML alias loop); expected a value"))
                blocking = True
                return
            parents = parents | {id(v)}
        if isinstance(v, dict):
            for k, x in v.items():
                if not isinstance(k, str):
                    errors.append((path, f"key {_show(k)} is not a name; expected a key name (text)"))
                    blocking = True
                    continue
                walk(k, path + (k,), parents)  # a key's text must be valid, too
                count -= 1
                walk(x, path + (k,), parents)
        elif isinstance(v, list):
            for i, x in enumerate(v):
                walk(x, path + (i,), parents)
        elif isinstance(v, float):
            if not math.isfinite(v) and not (v == math.inf and path in _INFINITY_ALLOWED):
                errors.append((path, f"expected a finite number, got {_show(v)}"))
        elif isinstance(v, str):
            try:
                v.encode("utf-8")
            except UnicodeEncodeError:
                errors.append((path, f"text {_show(v)} is not valid Unicode; expected text"))
                blocking = True
        elif not (v is None or isinstance(v, (bool, int))):
            errors.append((path, f"a YAML {type(v).__name__} is not a config value; expected a number, "
                                 f"text, true/false, null, a list or a mapping"))
            blocking = True

    walk(data, (), frozenset())
    return errors, blocking


def _section_at(path: tuple) -> type[BaseModel] | None:
    """The config section at ``path`` (a key path into :class:`Config`), if it is one."""
    cls: type[BaseModel] = Config
    for part in path:
        field = next((f for n, f in cls.model_fields.items() if part in (n, f.alias)), None)
        if field is None:
            return None
        models = [t for t in (field.annotation, *get_args(field.annotation))
                  if isinstance(t, type) and issubclass(t, BaseModel)]
        if not models:
            return None
        cls = models[0]
    return cls


def _tuple_length(path: tuple) -> int | None:
    """How many values the tuple-typed key at ``path`` holds (None: not a fixed-length tuple)."""
    section = _section_at(path[:-1]) if path else None
    field = None if section is None else next(
        (f for n, f in section.model_fields.items() if path[-1] in (n, f.alias)), None)
    for t in () if field is None else (field.annotation, *get_args(field.annotation)):
        args = get_args(t)
        if getattr(t, "__origin__", None) is tuple and args and Ellipsis not in args:
            return len(args)
    return None


def _value_at(data: Any, loc: tuple) -> tuple[tuple, Any]:
    """The part of pydantic's ``loc`` that is a key path into ``data`` (without union members' tags),
    and the value there."""
    path, node = (), data
    for part in loc:
        if isinstance(node, dict) and isinstance(part, str) and part in node:
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
        else:
            break
        path += (part,)
    return path, node


_EXPECTED = {"a valid number": "a number", "a valid integer": "an integer", "a valid boolean": "true or false",
             "a valid string": "text", "a valid array": "a list", "a valid tuple": "a list", "a valid list": "a list",
             "an object": "a mapping", "a valid dictionary": "a mapping", "a finite number": "a finite number"}


def _pydantic_errors(err: ValidationError, data: dict) -> list[tuple[tuple, str]]:
    """pydantic's errors as (path, text), one per key: the alternatives of a union merged."""
    expected: dict[tuple, list[str]] = {}
    texts: dict[tuple, str] = {}
    listed: set[tuple] = set()  # sections whose keys were listed once already
    for e in err.errors(include_url=False):
        loc = tuple(e["loc"])
        path, value = _value_at(data, loc)
        msg = re.sub(r"\s*\n\s*", " ", str(e["msg"]))
        ctx = e.get("ctx") or {}
        if e["type"] == "extra_forbidden":
            section = _section_at(path[:-1])
            keys = [f.alias or n for n, f in section.model_fields.items()] if section is not None else []
            near = difflib.get_close_matches(str(path[-1]), keys, n=1)
            if near:
                texts.setdefault(path, f"unknown key (did you mean {near[0]}?)")
            elif path[:-1] in listed or not keys:
                texts.setdefault(path, "unknown key")
            else:
                listed.add(path[:-1])
                shown = ", ".join(keys[:12]) + (", ..." if len(keys) > 12 else "")
                texts.setdefault(path, f"unknown key; expected one of {shown}")
        elif e["type"] == "missing" and isinstance(value, list):  # a tuple given too few values
            n = _tuple_length(path)
            texts.setdefault(path, f"expected {n or 'more'} values, got {_show(value)}")
        elif e["type"] in ("too_long", "too_short") and isinstance(value, list):
            n = _tuple_length(path)
            bound = "at most" if e["type"] == "too_long" else "at least"
            want = n if n is not None else f"{bound} {ctx.get('max_length', ctx.get('min_length'))}"
            texts.setdefault(path, f"expected {want} values, got {_show(value)}")
        elif e["type"] == "value_error":
            texts.setdefault(path, msg.removeprefix("Value error, "))
        elif e["type"] == "missing":
            texts.setdefault(tuple(loc), "missing; expected a value")
        elif msg.startswith("Input should be "):
            want = msg.removeprefix("Input should be ")
            want = _EXPECTED.get(want, want)
            if want.startswith(("greater", "less")):
                want = "a number " + want
            if want not in expected.setdefault(path, []):
                expected[path].append(want)
            texts.setdefault(path, "")
            texts[path] = f"expected {' or '.join(expected[path])}, got {_show(value)}"
        else:
            texts.setdefault(path, f"{msg[:1].lower()}{msg[1:]} (got {_show(value)})")
    return list(texts.items())


def _one_line(errors: list[tuple[tuple, str]], source: str) -> str:
    seen: dict[tuple, str] = {}
    for path, text in errors:
        if any(len(q) > len(path) and q[:len(path)] == path for q, _ in errors):
            continue  # a section's own check of a value already refused beneath it
        if path not in seen or text.startswith("unknown key"):  # an unknown key: what its value is does not matter
            seen[path] = text
    parts = [text if path == () else f"{_dotted(path)}: {text}" for path, text in seen.items()]
    more = len(parts) - _MAX_ERRORS_SHOWN
    if more > 0:
        parts = parts[:_MAX_ERRORS_SHOWN] + [f"and {more} more"]
    return re.sub(r"\s*\n\s*", " ", f"invalid config {source}: " + "; ".join(parts))


def config_from_dict(data: dict[str, Any] | None, source: str = "<dict>") -> Config:
    """Validate a mapping (as read from YAML) into a :class:`Config`, strictly: a number must be a
    number (not ``true``, not ``"1"``; an integer where an integer is meant), finite (except where
    infinity is meant), text must be text, true/false a boolean, and every key known.
    :class:`ConfigError` (one line naming ``source`` and each key path) otherwise."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"invalid config {source}: expected a mapping of sections at the top level, got {_show(data)}")
    errors, blocking = _check_values(data, source)
    if not blocking:
        try:
            # JSON mode: strict, yet YAML's lists are the tuples some keys are (pydantic's strict
            # Python mode would take no list for a tuple)
            cfg = Config.model_validate_json(json.dumps(data), strict=True)
        except ValidationError as err:
            errors += _pydantic_errors(err, data)
        else:
            if not errors:
                return cfg
    raise ConfigError(_one_line(errors, source))


def _yaml_problem(err: Exception) -> str:
    mark = getattr(err, "problem_mark", None)
    problem = getattr(err, "problem", None) or str(err)
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark is not None else ""
    return re.sub(r"\s*\n\s*", " ", where + str(problem))


def load_config(path: str | Path | None = None) -> Config:
    """Load and validate the YAML config at ``path``; ``None`` gives the defaults. A file that cannot be
    read (missing, a directory, not a regular file, unreadable), is larger than
    :data:`MAX_CONFIG_BYTES`, is empty, is not UTF-8 or not YAML, or does not validate
    (:func:`config_from_dict`) raises :class:`ConfigError`: one line naming the file."""
    if path is None:
        return Config()
    path = Path(path)
    try:
        st = path.stat()
        if stat.S_ISDIR(st.st_mode):
            raise ConfigError(f"cannot read config {path}: it is a directory; expected a YAML file")
        if not stat.S_ISREG(st.st_mode):  # a FIFO would block, /dev/zero never end
            raise ConfigError(f"cannot read config {path}: not a regular file (a device, pipe or socket); "
                              f"expected a YAML file")
        with path.open("rb") as f:
            raw = f.read(MAX_CONFIG_BYTES + 1)
    except OSError as err:
        raise ConfigError(f"cannot read config {path}: {err.strerror or err}") from None
    if len(raw) > MAX_CONFIG_BYTES:
        raise ConfigError(f"config {path} is larger than {MAX_CONFIG_BYTES} bytes; expected a YAML config of a few KiB")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ConfigError(f"config {path} is not UTF-8 text (byte 0x{raw[err.start]:02x} at offset {err.start}); "
                          f"expected a YAML file") from None
    if not text.strip():
        raise ConfigError(f"config {path} is empty; expected a mapping of sections (write {{}} for the defaults)")
    try:
        data = yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as err:
        raise ConfigError(f"config {path} is not valid YAML ({_yaml_problem(err)})") from None
    except RecursionError:
        raise ConfigError(f"config {path} is not valid YAML (nested too deeply); expected a config of sections") from None
    except (ValueError, TypeError, OverflowError) as err:  # a bad explicit tag's value, e.g. !!float abc
        raise ConfigError(f"config {path} is not valid YAML ({_yaml_problem(err)})") from None
    return config_from_dict(data, str(path))


def dump_config(config: Config) -> str:
    """The config as YAML, every key with its value (a template for users)."""
    return yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False)
