"""Bad inputs to the core (issue 20), hand-written: the config file and the top-level command line,
NMEA sentences, message payloads and the console's commands.

Each case ends in one of: ``clear`` (refused: one line naming the file, flag, key or field and what
was wrong; for a command an exit code other than 0), ``unclear`` (refused, but in several lines or
without naming it), ``traceback`` (an exception nobody turned into a reason), ``silent`` (accepted,
with the wrong value or to no effect) or ``hang``. Every case must end ``clear``. Case ids start with
the module ("config-", "cli-", "nmea-", "msgs-", "station-commands-") so they can be counted per
module (docs/faults.md, "Bad input: config, messages, NMEA, waypoints, console commands").
:func:`run_case` is what the test runs; it runs under another tree's code too (how the cases ended
before the fixes was measured so).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import signal
import subprocess
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import pytest

HANG_S = 10


@dataclass
class Case:
    id: str
    run: Callable[[Path], tuple[str, str]]  # (outcome, what was said)
    note: str = ""


CASES: list[Case] = []


def _one_line(text: str) -> bool:
    return len([ln for ln in text.splitlines() if ln.strip()]) == 1


# ------------------------------------------------------------------------ the command line

def _main(argv: list[str]) -> tuple[int | None, str, str]:
    from sarbot.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(argv)
        except SystemExit as e:  # argparse
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


def _judge_cli(rc, out: str, err: str, names: str, expect: str, argparse_: bool = False) -> tuple[str, str]:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    if "Traceback" in err:
        return "traceback", err.strip().splitlines()[-1]
    if rc in (0, None):
        return "silent", f"exit {rc}: {out.strip()[:120]!r}"
    if argparse_:
        ok = lines and lines[0].startswith("usage:") and "error:" in lines[-1] and rc == 2
        return ("clear" if ok else "unclear"), lines[-1] if lines else ""
    if len(lines) != 1:
        return "unclear", " | ".join(lines)[:300]
    if names not in lines[0] or expect.lower() not in lines[0].lower():
        return "unclear", lines[0][:300]
    return "clear", lines[0][:300]


def cli(id: str, argv: str, names: str = "", expect: str = "", setup: Callable[[Path], None] | None = None,
        argparse_: bool = False, note: str = "") -> None:
    """A case: ``sarbot ARGV`` ({tmp} is the case's folder, {cfg} its config file) ends in one line
    naming ``names`` and saying ``expect``."""
    def run(tmp: Path) -> tuple[str, str]:
        if setup is not None:
            setup(tmp)
        fmt = {"tmp": str(tmp), "cfg": str(tmp / "c.yaml")}
        try:
            rc, out, err = _main([a.format(**fmt) for a in argv.split()])
        except Exception:  # noqa: BLE001 - escaped main: what the user sees is a traceback
            return "traceback", traceback.format_exc().strip().splitlines()[-1]
        return _judge_cli(rc, out, err, names.format(**fmt), expect, argparse_)

    CASES.append(Case(id, run, note))


def _write(content: str | bytes, name: str = "c.yaml") -> Callable[[Path], None]:
    def setup(tmp: Path) -> None:
        p = tmp / name
        p.write_bytes(content if isinstance(content, bytes) else content.encode())
    return setup


def config(id: str, content: str | bytes, names: str, expect: str, note: str = "") -> None:
    """``sarbot --config FILE config check`` on a file with ``content``; the line names the file and ``names``."""
    def run(tmp: Path) -> tuple[str, str]:
        _write(content)(tmp)
        path = str(tmp / "c.yaml")
        try:
            rc, out, err = _main(["--config", path, "config", "check"])
        except Exception:  # noqa: BLE001
            return "traceback", traceback.format_exc().strip().splitlines()[-1]
        outcome, said = _judge_cli(rc, out, err, path, expect)
        if outcome == "clear" and names not in said:
            return "unclear", said
        return outcome, said

    CASES.append(Case("config-" + id, run, note))


# the file itself
cli("config-missing", "--config {tmp}/none.yaml config check", "{tmp}/none.yaml", "cannot read config")
cli("config-directory", "--config {cfg} config check", "{cfg}", "is a directory",
    setup=lambda t: (t / "c.yaml").mkdir())
cli("config-fifo", "--config {cfg} config check", "{cfg}", "not a regular file",
    setup=lambda t: os.mkfifo(t / "c.yaml"), note="before: blocked opening the pipe")
cli("config-dev-zero", "--config /dev/zero config check", "/dev/zero", "not a regular file",
    note="before: read without end")
cli("config-not-a-directory", "--config {tmp}/file/c.yaml config check", "{tmp}/file/c.yaml", "Not a directory",
    setup=_write("x", "file"))


def _permission_denied(tmp: Path) -> None:
    """The config cannot be opened (as root no mode bits refuse it: the open is made to fail as it would)."""
    real = Path.open

    def deny(self, *a, **k):
        if self.name == "c.yaml":
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, *a, **k)

    _write("camera: {}\n")(tmp)
    Path.open = deny
    _UNDO.append(lambda: setattr(Path, "open", real))


_UNDO: list[Callable[[], None]] = []
cli("config-permission-denied", "--config {cfg} config check", "{cfg}", "Permission denied", setup=_permission_denied)
config("empty", "", "", "is empty", note="before: the defaults, silently (a truncated file)")
config("whitespace-only", "\n   \n\n", "", "is empty")
config("not-utf8", b"camera:\n  width: \xff\xfe\n", "", "not UTF-8")
config("random-bytes", bytes(range(256)) * 4, "", "not UTF-8")
config("too-large", "#" * 80 + "\n" * 1 + ("# padding\n" * 120_000), "", "larger than")
# YAML
config("yaml-unclosed", "stereo: [unclosed\n", "line 2", "not valid YAML")
config("yaml-tab", "camera:\n\twidth: 3\n", "line 2", "not valid YAML")
config("yaml-two-documents", "camera: {}\n---\nstereo: {}\n", "", "not valid YAML")
config("yaml-bad-float-tag", "camera:\n  fx: !!float abc\n", "", "not valid YAML")
config("yaml-python-tag", "camera: !!python/object/apply:os.system ['true']\n", "", "not valid YAML")
config("yaml-nested-deep", "camera: " + "[" * 1500 + "]" * 1500 + "\n", "", "nested")
config("yaml-alias-bomb", "a: &a [1,1,1,1,1,1,1,1,1,1]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a]\n"
       "c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b]\nd: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c]\n"
       "e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]\ncamera:\n  cx: *f\n", "", "more than")
config("yaml-alias-loop", "control:\n  fusion:\n    weights: &w {go_to_goal: *w}\n", "control.fusion.weights.go_to_goal",
       "refers to itself")
config("top-level-list", "- camera\n- stereo\n", "", "expected a mapping")
config("top-level-scalar", "42\n", "", "expected a mapping")
config("section-null", "camera:\n", "camera", "expected a mapping")
config("section-list", "camera: [1, 2]\n", "camera", "expected a mapping")
# keys
config("unknown-section", "cameras:\n  width: 3\n", "cameras", "unknown key")
config("unknown-key-typo", "traversability:\n  roughnes_px: 3\n", "traversability.roughnes_px", "did you mean roughness_px")
config("unknown-key-nested", "victims:\n  network:\n    treshold: 0.5\n", "victims.network.treshold", "unknown key")
config("key-not-text", "camera:\n  1: 2\n", "camera", "not a name")
config("many-unknown-keys", "".join(f"key{i}: 1\n" for i in range(12)), "key0", "and 7 more")
# types
config("bool-for-float", "traversability:\n  roughness_m: true\n", "traversability.roughness_m", "expected a number",
       note="the issue's case: before, 1.0")
config("text-for-float", "traversability:\n  roughness_m: '1'\n", "traversability.roughness_m", "expected a number")
config("inf-for-finite", "traversability:\n  roughness_m: .inf\n", "traversability.roughness_m", "finite",
       note="the issue's case")
config("nan-for-finite", "camera:\n  cx: .nan\n", "camera.cx", "finite")
config("minus-inf-for-finite", "navigation:\n  datum_alt_m: -.inf\n", "navigation.datum_alt_m", "finite")
config("nan-exponent", "control:\n  fusion:\n    p: .nan\n", "control.fusion.p", "finite")
config("bool-for-int", "camera:\n  width: true\n", "camera.width", "expected an integer")
config("fraction-for-int", "camera:\n  width: 640.5\n", "camera.width", "expected an integer")
config("float-for-int", "camera:\n  width: 640.0\n", "camera.width", "expected an integer")
config("text-for-bool", "stereo:\n  pad_left: 'yes'\n", "stereo.pad_left", "true or false")
config("int-for-bool", "stereo:\n  pad_left: 1\n", "stereo.pad_left", "true or false")
config("bool-for-text", "mission:\n  robot_name: no\n", "mission.robot_name", "expected text")
config("binary-for-text", "mission:\n  robot_name: !!binary aGk=\n", "mission.robot_name", "not a config value")
config("date-for-number", "navigation:\n  datum_lat_deg: 2024-01-01\n", "navigation.datum_lat_deg", "date")
config("bool-for-union", "stereo:\n  num_disparities: true\n", "stereo.num_disparities", "an integer or 'auto'")
config("text-for-list", "victims:\n  stages: network\n", "victims.stages", "expected a list")
config("tuple-too-short", "navigation:\n  localization:\n    gps_antenna_m: [0.1]\n",
       "navigation.localization.gps_antenna_m", "expected 2 values")
config("tuple-of-text", "navigation:\n  localization:\n    gps_antenna_m: [a, b]\n",
       "navigation.localization.gps_antenna_m[0]", "expected a number")
# ranges and mismatches
config("out-of-range", "control:\n  fusion:\n    lambda: 2\n", "control.fusion.lambda", "less than or equal to 1")
config("negative", "camera:\n  fx: -1\n", "camera.fx", "greater than 0")
config("literal", "stereo:\n  mode: fast\n", "stereo.mode", "'sgbm'")
config("pattern", "mission:\n  robot_name: 'a b'\n", "mission.robot_name", "pattern")
config("token-too-short", "station:\n  token: abc\n", "station.token", "at least 8")
config("stage-unknown", "victims:\n  stages: [network, radar]\n", "victims.stages[1]", "expected 'network'")
config("mismatch-distances", "traversability:\n  stop_distance_m: 5\n  free_distance_m: 2\n", "traversability",
       "free_distance_m must be larger")
config("mismatch-across-sections", "navigation:\n  reach_radius_m: 0.4\n", "control.goal.slow_distance_m",
       "must be below navigation.reach_radius_m")
config("mismatch-background", "station:\n  background: site.png\n", "station", "go together")
config("bounds-nan", "station:\n  background: a.png\n  background_bounds: [0, 0, .nan, 1]\n",
       "station.background_bounds[2]", "finite")
config("stages-order", "victims:\n  stages: [box_head, network]\n", "victims", "network must come before it")
config("weights-unknown", "control:\n  fusion:\n    weights: {dance: 1}\n", "control.fusion", "unknown behaviour")

# every command validates the config at start
_BAD = "traversability:\n  roughness_m: true\n"
cli("cli-config-sim-list", "--config {cfg} sim list", "{cfg}", "traversability.roughness_m", setup=_write(_BAD),
    note="the issue's case: before, the scenarios listed, exit 0")
cli("cli-config-control-strategies", "--config {cfg} control strategies", "{cfg}", "traversability.roughness_m",
    setup=_write(_BAD))
cli("cli-config-not-yaml-sim-list", "--config {cfg} sim list", "{cfg}", "not valid YAML", setup=_write("a: [\n"))
cli("cli-config-missing-replay", "--config {tmp}/none.yaml replay --info {tmp}/none.mcap", "{tmp}/none.yaml",
    "cannot read config")
cli("cli-config-after-subcommand", "config check --config {cfg}", "{cfg}", "traversability.roughness_m",
    setup=_write(_BAD))
# argparse's own errors keep their usage line
cli("cli-argparse-type", "sim waypoints --seed abc", argparse_=True)
cli("cli-argparse-unknown-command", "frobnicate", argparse_=True)
cli("cli-argparse-no-command", "", argparse_=True)
cli("cli-argparse-config-without-file", "--config", argparse_=True)


def _failing_command(make_error: Callable[[Path], None]) -> Callable[[Path], None]:
    """``sarbot sim list`` doing a file operation that fails for real (an OSError nobody checked for)."""
    def setup(tmp: Path) -> None:
        import sarbot.cli.sim as sim_cli

        real = sim_cli._list
        sim_cli._list = lambda args: make_error(tmp)
        _UNDO.append(lambda: setattr(sim_cli, "_list", real))
    return setup


def _mkdir_in_sys(tmp: Path) -> None:
    Path("/sys/sarbot-bad-input").mkdir()  # EPERM even as root


def _mkdir_under_a_file(tmp: Path) -> None:
    (tmp / "file").write_text("x")
    (tmp / "file" / "out").mkdir()


def _write_to_a_full_disk(tmp: Path) -> None:
    with open("/dev/full", "w") as f:
        f.write("x" * 100_000)


cli("cli-oserror-permission", "sim list", "/sys/sarbot-bad-input", "Operation not permitted",
    setup=_failing_command(_mkdir_in_sys))
cli("cli-oserror-not-a-directory", "sim list", "{tmp}/file/out", "Not a directory",
    setup=_failing_command(_mkdir_under_a_file))
cli("cli-oserror-disk-full", "sim list", "", "No space left on device", setup=_failing_command(_write_to_a_full_disk))


def _stdout_to_full_disk(tmp: Path) -> tuple[str, str]:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p.endswith("src"))}
    with open("/dev/full", "w") as full:
        try:
            p = subprocess.run([sys.executable, "-c", "import sys; from sarbot.cli import main; sys.exit(main())",
                                "config", "show"], stdout=full, stderr=subprocess.PIPE, text=True, env=env, timeout=60)
        except subprocess.TimeoutExpired:
            return "hang", ""
    return _judge_cli(p.returncode, "", p.stderr, "", "No space left on device")


CASES.append(Case("cli-stdout-disk-full", _stdout_to_full_disk, "sarbot config show > /dev/full"))


# ------------------------------------------------------------------------ NMEA

def _cs(body: str) -> str:
    c = 0
    for ch in body:
        c ^= ord(ch)
    return f"${body}*{c:02X}"


_GGA = "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"
_RMC = "GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"


def _field(body: str, i: int, value: str) -> str:
    f = body.split(",")
    f[i] = value
    return _cs(",".join(f))


def nmea(id: str, sentence, expect: str, note: str = "") -> None:
    def run(tmp: Path) -> tuple[str, str]:
        from sarbot.navigation.nmea import parse_nmea

        try:
            fix = parse_nmea(sentence)
        except ValueError as err:
            text = str(err)
            return ("clear" if _one_line(text) and expect.lower() in text.lower() else "unclear"), text[:300]
        except Exception:  # noqa: BLE001
            return "traceback", traceback.format_exc().strip().splitlines()[-1]
        return "silent", f"valid={fix.valid} lat={fix.lat_deg} lon={fix.lon_deg} speed={fix.speed_mps} course={fix.course_rad}"

    CASES.append(Case("nmea-" + id, run, note))


nmea("lat-minutes-75", _field(_GGA, 2, "4875.038"), "minutes", "the issue's case")
nmea("lat-91", _field(_GGA, 2, "9107.038"), "at most 90")
nmea("lon-181", _field(_GGA, 4, "18131.000"), "at most 180")
nmea("lon-minutes-60", _field(_GGA, 4, "01160.000"), "minutes")
nmea("lat-negative", _field(_GGA, 2, "-4807.038"), "latitude")
nmea("lat-nan", _field(_GGA, 2, "nan"), "latitude")
nmea("hemisphere", _field(_GGA, 3, "X"), "hemisphere")
nmea("time-hour-99", _field(_GGA, 1, "996519"), "time", "before: an AttributeError out of parse_nmea")
nmea("quality-text", _field(_GGA, 6, "x"), "fix quality", "before: read as no fix")
nmea("quality-9", _field(_GGA, 6, "9"), "fix quality")
nmea("hdop-negative", _field(_GGA, 8, "-0.9"), "HDOP")
nmea("hdop-nan", _field(_GGA, 8, "nan"), "HDOP")
nmea("altitude-inf", _field(_GGA, 9, "inf"), "altitude")
nmea("altitude-feet", _field(_GGA, 10, "F"), "altitude")
nmea("gga-too-few-fields", _cs("GPGGA,123519,4807.038,N,01131.000,E,1,08"), "fields, expected 14")
nmea("gga-too-many-fields", _cs(_GGA + ",,,"), "fields, expected 14")
nmea("rmc-speed-minus-5", _field(_RMC, 7, "-5"), "speed", "the issue's case")
nmea("rmc-speed-huge", _field(_RMC, 7, "99999"), "speed")
nmea("rmc-course-999", _field(_RMC, 8, "999"), "course", "the issue's case")
nmea("rmc-course-negative", _field(_RMC, 8, "-10"), "course")
nmea("rmc-status-b", _field(_RMC, 2, "B"), "status", "before: read as no fix")
nmea("rmc-date", _field(_RMC, 9, "320394"), "date")
nmea("rmc-too-few-fields", _cs("GPRMC,123519,A,4807.038,N,01131.000,E"), "fields, expected 11")
nmea("non-ascii", _cs(_GGA + "\u00e9"), "non-ASCII")
nmea("control-character", _cs(_GGA.replace("123519", "12\x0019")), "control characters")
nmea("no-dollar", _cs(_GGA)[1:], "'$' first")
nmea("bad-checksum", _cs(_GGA)[:-2] + "00", "bad checksum")
nmea("no-checksum", "$" + _GGA, "checksum")
nmea("truncated", _cs(_GGA)[:30], "checksum")
nmea("too-long", "$" + "A" * 300, "at most 120")
nmea("not-text", b"$GPGGA", "must be a str")
nmea("empty", "", "empty")


# ------------------------------------------------------------------------ messages

def msg_case(id: str, typ_name: str, payload: Callable[[], bytes], json_: bool = False, note: str = "") -> None:
    def run(tmp: Path) -> tuple[str, str]:
        from sarbot import msgs

        typ = getattr(msgs, typ_name)
        try:
            data = payload()
        except msgs.MessageError as err:  # the payload cannot even be built: refused at construction
            return ("clear" if _one_line(str(err)) else "unclear"), str(err)[:300]
        try:
            m = (msgs.decode_json if json_ else msgs.decode)(data, typ)
        except msgs.MessageError as err:
            return ("clear" if _one_line(str(err)) else "unclear"), str(err)[:300]
        except BaseException:  # noqa: BLE001 - RecursionError and the like
            return "traceback", traceback.format_exc().strip().splitlines()[-1][:300]
        return "silent", repr(m)[:200]

    CASES.append(Case("msgs-" + id, run, note))


def _raw(msg) -> dict:
    import msgspec

    from sarbot import msgs
    return msgspec.msgpack.decode(msgs.encode(msg))


def _pack(d) -> bytes:
    import msgspec
    return msgspec.msgpack.encode(d)


def _fix(**kw):
    from sarbot import msgs
    return _pack({**_raw(msgs.GnssFix(stamp_ns=1, sentence="RMC", valid=True, lat_deg=50.0, lon_deg=4.0)), **kw})


def _grid(**kw):
    import numpy as np

    from sarbot import msgs
    return _pack({**_raw(msgs.OccupancyGrid(stamp_ns=1, cells=np.zeros((2, 2), np.uint8), resolution_m=0.5,
                                            origin_m=(0.0, 0.0))), **kw})


def _stereo_camera(**kw):
    import numpy as np

    from sarbot import msgs
    cam = msgs.CameraInfo(8, 6, 5.0, 5.0, 3.5, 2.5, 0.12)
    raw = _raw(msgs.StereoFrame(stamp_ns=1, left=np.zeros((6, 8), np.uint8), right=np.zeros((6, 8), np.uint8), camera=cam))
    raw["camera"] = {**raw["camera"], **kw}
    return _pack(raw)


def _deep(n: int, json_: bool = False):
    import numpy as np

    from sarbot import msgs
    raw = _raw(msgs.ObstaclePoints(stamp_ns=1, points_m=np.zeros((2, 2))))
    if json_:
        import msgspec
        return msgspec.json.encode({**raw, "points_m": "HOLE"}).replace(b'"HOLE"', b"[" * n + b"]" * n)
    return _pack({**raw, "points_m": "HOLE"}).replace(_pack("HOLE"), b"\x91" * n + b"\x90")


def _goal():
    from sarbot import msgs
    return msgs.Goal(stamp_ns=4, x_m=1.0, y_m=2.0, yaw_rad=0.3, target_x_m=4.0, target_y_m=5.0)


msg_case("array-nested-deep", "ObstaclePoints", lambda: _deep(5000), note="before: RecursionError out of decode")
msg_case("array-nested-deep-json", "ObstaclePoints", lambda: _deep(5000, True), json_=True,
         note="before: RecursionError out of decode_json")
msg_case("gnss-speed-negative", "GnssFix", lambda: _fix(speed_mps=-2.5))
msg_case("gnss-course-out-of-range", "GnssFix", lambda: _fix(course_rad=17.4))
msg_case("gnss-hdop-negative", "GnssFix", lambda: _fix(hdop=-1.0))
msg_case("gnss-time-of-day", "GnssFix", lambda: _fix(time_utc_s=1e9))
msg_case("camera-fx-inf", "StereoFrame", lambda: _stereo_camera(fx=math.inf))
msg_case("camera-baseline-inf", "StereoFrame", lambda: _stereo_camera(baseline_m=math.inf))
msg_case("grid-resolution-inf", "OccupancyGrid", lambda: _grid(resolution_m=math.inf))
msg_case("grid-origin-nan", "OccupancyGrid", lambda: _grid(origin_m=[math.nan, 0.0]))
msg_case("goal-nan", "Goal", lambda: _pack({**_raw(_goal()), "x_m": math.nan}))
msg_case("goal-bool-for-float", "Goal", lambda: _pack({**_raw(_goal()), "x_m": True}))
msg_case("goal-text-for-float", "Goal", lambda: _pack({**_raw(_goal()), "x_m": "1.0"}))
msg_case("goal-on-joystick-topic", "Joystick", lambda: _pack(_raw(_goal())))
msg_case("goal-version-2", "Goal", lambda: _pack({**_raw(_goal()), "type": "sarbot.Goal/2"}))
msg_case("goal-truncated", "Goal", lambda: _pack(_raw(_goal()))[:-3])
msg_case("goal-stamp-negative", "Goal", lambda: _pack({**_raw(_goal()), "stamp_ns": -1}))
msg_case("random-bytes", "Pose", lambda: bytes(range(255, 0, -3)))
msg_case("array-shape-huge", "ObstaclePoints",
         lambda: _pack({**_raw(__import__("sarbot.msgs").msgs.ObstaclePoints(stamp_ns=1, points_m=__import__("numpy").zeros((0, 2)))),
                        "points_m": {"dtype": "float64", "shape": [0, 2**64 - 1], "data": b""}}))
msg_case("array-bytes-short", "ObstaclePoints",
         lambda: _pack({**_raw(__import__("sarbot.msgs").msgs.ObstaclePoints(stamp_ns=1, points_m=__import__("numpy").zeros((0, 2)))),
                        "points_m": {"dtype": "float64", "shape": [2, 2], "data": b"\0" * 8}}))


# ------------------------------------------------------------------------ the console's commands

def _limits():
    from sarbot.station import commands as cmds
    return cmds.Limits(v_max_mps=1.0, alpha_max_rad=math.pi, strategies=("combined", "weighted-sum"),
                       lambda_strategies=("combined",), max_waypoints=10, max_range_m=300.0)


def command(id: str, obj, expect: str, note: str = "") -> None:
    def run(tmp: Path) -> tuple[str, str]:
        from sarbot.navigation.geodesy import LocalFrame
        from sarbot.station import commands as cmds

        try:
            cmd = cmds.parse_command(obj, _limits(), LocalFrame(50.0, 4.0))
        except cmds.CommandError as err:
            text = str(err)
            good = _one_line(text) and len(text) <= 300 and expect.lower() in text.lower()
            return ("clear" if good else "unclear"), text[:300]
        except Exception:  # noqa: BLE001
            return "traceback", traceback.format_exc().strip().splitlines()[-1][:300]
        return "silent", repr(cmd)[:200]

    CASES.append(Case("station-commands-" + id, run, note))


command("joystick-too-fast", {"type": "joystick", "v_mps": 1.5, "alpha_rad": 0}, "expected 0 to 1 m/s")
command("joystick-backwards", {"type": "joystick", "v_mps": -0.5, "alpha_rad": 0}, "expected 0 to 1 m/s")
command("joystick-alpha", {"type": "joystick", "v_mps": 0.5, "alpha_rad": 4.0}, "alpha_rad")
command("joystick-nan", {"type": "joystick", "v_mps": math.nan, "alpha_rad": 0}, "finite")
command("joystick-inf", {"type": "joystick", "v_mps": 0.5, "alpha_rad": -math.inf}, "finite")
command("joystick-huge-int", {"type": "joystick", "v_mps": 10**400, "alpha_rad": 0}, "finite",
        "before: OverflowError")
command("joystick-text", {"type": "joystick", "v_mps": "0.5", "alpha_rad": 0}, "must be a number")
command("joystick-bool", {"type": "joystick", "v_mps": True, "alpha_rad": 0}, "must be a number")
command("joystick-missing", {"type": "joystick", "alpha_rad": 0}, "missing")
command("waypoints-far", {"type": "waypoints", "waypoints": [{"east_m": 400, "north_m": 0}]}, "within 300 m")
command("waypoints-lat-95", {"type": "waypoints", "waypoints": [{"lat_deg": 95, "lon_deg": 4}]}, "lat_deg")
command("waypoints-lon-nan", {"type": "waypoints", "waypoints": [{"lat_deg": 50, "lon_deg": math.nan}]}, "finite")
command("waypoints-too-many", {"type": "waypoints", "waypoints": [{"east_m": i, "north_m": 0} for i in range(11)]},
        "at most 10")
command("waypoints-empty", {"type": "waypoints", "waypoints": []}, "non-empty")
command("waypoints-duplicate", {"type": "waypoints", "waypoints": [{"east_m": 1, "north_m": 1}] * 2}, "apart",
        "before: accepted (the robot refuses the list later)")
command("waypoints-keys-mixed", {"type": "waypoints", "waypoints": [{1: 2, "a": 3}]}, "needs lat_deg",
        "before: TypeError sorting the keys")
command("waypoints-not-objects", {"type": "waypoints", "waypoints": [[50, 4]]}, "must be an object")
command("type-huge-string", {"type": "x" * 1_000_000}, "unknown command type", "before: the megabyte in the reason")
command("type-list", {"type": ["joystick"]}, "unknown command type")
command("mode-unknown", {"type": "mode", "mode": "turbo"}, "not a mode")
command("estop-text", {"type": "estop", "engaged": "yes"}, "true or false")
command("fusion-unknown", {"type": "fusion", "strategy": "majority"}, "unknown strategy")
command("fusion-lam", {"type": "fusion", "strategy": "combined", "lam": 1.5}, "lam")
command("decision-id-huge", {"type": "decision", "victim_id": 2**70, "decision": "confirmed"}, "victim_id",
        "before: accepted, the store's integer overflowed")
command("decision-unknown", {"type": "decision", "victim_id": 1, "decision": "maybe"}, "not a decision")
command("not-an-object", [1, 2], "JSON object")
command("ping-inf", {"type": "ping", "t": math.inf}, "finite")


def _ws_case(id: str, frames: list, expect: str, note: str = "", replay: bool = False) -> None:
    """Frames sent on one WebSocket: the last is answered ``refused`` with ``expect`` (logged), nothing of
    it reached the bus, and a ping afterwards is still answered (the link stays up)."""
    def run(tmp: Path) -> tuple[str, str]:
        import logging
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from starlette.testclient import TestClient

        from sarbot.navigation.geodesy import LocalFrame
        from sarbot.station.bridge import StationBridge
        from sarbot.station.server import make_app
        from sarbot.station.store import VictimStore
        from tests.station.fake_robot import FakeBus

        bus, store = FakeBus(), VictimStore(tmp / "station.db")
        bridge = StationBridge(bus, store, resync_s=60.0, frame=LocalFrame(50.0, 4.0), limits=_limits(),
                               control_period_s=60.0)
        log = io.StringIO()
        handler = logging.StreamHandler(log)
        logging.getLogger("sarbot").addHandler(handler)
        client = TestClient(make_app(bridge, "bad-input-token", push_s=60.0))
        try:
            with client.websocket_connect("/ws?token=bad-input-token") as ws:
                ws.receive_json()

                def reply():
                    while True:
                        m = ws.receive_json()
                        if m["type"] in ("ack", "refused", "pong"):
                            return m

                def send(f):
                    ws.send_bytes(f) if isinstance(f, bytes) else ws.send_text(f)

                for f in frames[:-1]:
                    send(f)
                    reply()
                before = len(bus.published)
                send(frames[-1])
                last = reply()
                ws.send_text(json.dumps({"type": "ping", "t": 1.0}))
                alive = reply()["type"] == "pong"
        except Exception as err:  # noqa: BLE001 - the connection went down
            return "traceback", f"the link went down: {type(err).__name__}: {err}"[:300]
        finally:
            logging.getLogger("sarbot").removeHandler(handler)
            client.close()
            bridge.close()
            store.close()
        if last["type"] != "refused" or len(bus.published) != before:
            return "silent", f"{last['type']}, {len(bus.published) - before} published"
        logged = expect.lower() in log.getvalue().lower()
        good = alive and logged and expect.lower() in last["reason"].lower()
        return ("clear" if good else "unclear"), last["reason"][:300]

    CASES.append(Case("station-commands-" + id, run, note))


_JOY = {"type": "joystick", "v_mps": 0.2, "alpha_rad": 0.1, "id": 5}
_ws_case("ws-json-nested-deep", ["[" * 30_000 + "]" * 30_000], "must be JSON", "before: the connection ended")
_ws_case("ws-not-json", ["{oops"], "must be JSON")
_ws_case("ws-binary-frame", [b"\x00\x01"], "JSON text message")
_ws_case("ws-nul", ["\x00"], "must be JSON")
_ws_case("ws-too-large", ["x" * 70_000], "at most 64 KiB")
_ws_case("ws-replayed-frame", [json.dumps(_JOY), json.dumps(_JOY)], "again or out of order",
         "before: carried out twice")
_ws_case("ws-older-frame", [json.dumps(_JOY), json.dumps({**_JOY, "id": 4})], "again or out of order",
         "before: carried out")
_ws_case("ws-joystick-out-of-range", [json.dumps({**_JOY, "v_mps": 9})], "expected 0 to 1 m/s")


def _wrong_token(tmp: Path) -> tuple[str, str]:
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from starlette.testclient import TestClient

    from sarbot.navigation.geodesy import LocalFrame
    from sarbot.station.bridge import StationBridge
    from sarbot.station.server import make_app
    from sarbot.station.store import VictimStore
    from tests.station.fake_robot import FakeBus

    bus, store = FakeBus(), VictimStore(tmp / "station.db")
    bridge = StationBridge(bus, store, resync_s=60.0, frame=LocalFrame(50.0, 4.0), limits=_limits(), control_period_s=60.0)
    client = TestClient(make_app(bridge, "bad-input-token"))
    try:
        r = client.post("/api/command?token=wrong-token", json={"type": "estop", "engaged": True})
        try:
            deep = client.post("/api/command?token=bad-input-token", content=b"[" * 50_000 + b"]" * 50_000)
        except Exception as err:  # noqa: BLE001 - the test client raises what the server raised
            return "traceback", f"deep JSON posted: {type(err).__name__}"
    finally:
        client.close()
        bridge.close()
        store.close()
    if bus.published:
        return "silent", "published"
    if deep.status_code >= 500:
        return "traceback", f"deep JSON posted: HTTP {deep.status_code}"
    return ("clear" if r.status_code == 401 and deep.status_code == 400 else "unclear"), f"{r.status_code}, {deep.status_code}"


CASES.append(Case("station-commands-wrong-token-and-deep-post", _wrong_token, "before: deep JSON posted was HTTP 500"))


# ------------------------------------------------------------------------ running a case

class _Hang(BaseException):  # not caught by a case's own except Exception
    pass


def run_case(case: Case, tmp: Path) -> tuple[str, str]:
    """The case's outcome under a time limit (a blocked open or an endless read is a ``hang``)."""
    def alarm(signum, frame):
        raise _Hang()

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(HANG_S)
    try:
        return case.run(tmp)
    except _Hang:
        return "hang", f"no end after {HANG_S} s"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
        while _UNDO:
            _UNDO.pop()()


def test_case_ids_are_unique_and_each_belongs_to_a_module():
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids))
    assert all(i.split("-")[0] in ("config", "cli", "nmea", "msgs", "station") for i in ids)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_ends_in_one_clear_line(case: Case, tmp_path):
    outcome, said = run_case(case, tmp_path)
    assert outcome == "clear", f"{outcome}: {said}"


@pytest.mark.parametrize("text, key, want", [
    ("control:\n  fusion:\n    p: .inf\n", ("control", "fusion", "p"), math.inf),  # infinity is meant there
    ("victims:\n  train:\n    min_acceptance: 1e-7\n", ("victims", "train", "min_acceptance"), 1e-7),  # not text
    ("traversability:\n  roughness_m: 1\n", ("traversability", "roughness_m"), 1.0),  # an integer is a number
    ("traversability:\n  roughness_m: null\n", ("traversability", "roughness_m"), None),
    ("# every key at its default\n", ("camera", "width"), 640),  # comments only: the defaults
])
def test_good_files_still_load(tmp_path, text, key, want):
    from sarbot.config import load_config

    p = tmp_path / "c.yaml"
    p.write_text(text)
    v = load_config(p)
    for k in key:
        v = getattr(v, k)
    assert v == want and type(v) is type(want)
