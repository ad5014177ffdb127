"""Checks of what a user hands the victims commands, and outputs written so that no half of one is left.

Every check raises ``ValueError`` with one line: the flag or file, what was wrong with it and what
was expected (``sarbot.cli.main`` prints it as ``sarbot: error: ...`` and exits 2). Outputs are
checked before any work (a folder, an existing file without ``--overwrite``, a folder that
cannot be written to) and written to a temporary name beside them, then renamed
(:func:`atomic_path`), so an interrupted or failed run leaves the old file or none.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np

IMAGE_OUT_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff")


def first_line(err: BaseException | str, limit: int = 160) -> str:
    """The first non-empty line of an error's text (OpenCV's and ONNX Runtime's run over several), shortened."""
    text = str(err).strip()
    line = next((ln.strip() for ln in text.splitlines() if ln.strip()), "") or type(err).__name__
    return line if len(line) <= limit else line[: limit - 3] + "..."


def _range(kind: str, lo, hi, lo_open: bool = False, hi_open: bool = False) -> str:
    if lo is not None and hi is not None:
        if kind == "a whole number":
            return f"{kind} in {lo}..{hi}"
        return f"{kind} in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
    if lo is not None:
        return f"{kind} {'>' if lo_open else '>='} {lo:g}"
    if hi is not None:
        return f"{kind} {'<' if hi_open else '<='} {hi:g}"
    return kind


def whole(flag: str, value, lo: int | None = None, hi: int | None = None, expected: str | None = None) -> int | None:
    """``value`` (an int or None) checked to lie in ``lo..hi``: "FLAG must be ..., got VALUE"; None stays None."""
    if value is None:
        return None
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise ValueError(f"{flag} must be {expected or _range('a whole number', lo, hi)}, got {value}")
    return int(value)


def number(flag: str, value, lo: float | None = None, hi: float | None = None, lo_open: bool = False,
           hi_open: bool = False, expected: str | None = None) -> float | None:
    """``value`` (a float or None) checked to be finite and within the bounds (open where told); None stays None."""
    if value is None:
        return None
    if not math.isfinite(value):
        raise ValueError(f"{flag} must be {expected or _range('a finite number', lo, hi, lo_open, hi_open)}, got {value}")
    if (lo is not None and (value <= lo if lo_open else value < lo)) or (hi is not None and (value >= hi if hi_open else value > hi)):
        raise ValueError(f"{flag} must be {expected or _range('a number', lo, hi, lo_open, hi_open)}, got {value:g}")
    return float(value)


def _name(flag: str | None, what: str, path) -> str:
    return f"{flag} {path}" if flag else f"{what} {path}"


def input_file(path, what: str, flag: str | None = None, expected: str | None = None,
               missing: type[Exception] = FileNotFoundError) -> Path:
    """``path`` checked to be a readable, non-empty file (``what`` it should be, ``flag`` that named it;
    a missing one raises ``missing``)."""
    p = Path(path)
    want = expected or what
    name = _name(flag, what, p)
    if not p.exists():
        raise missing(f"{name}: no such file; expected {want}")
    if p.is_dir():
        raise ValueError(f"{name}: is a folder; expected {want}")
    try:
        with open(p, "rb") as fp:
            head = fp.read(1)
    except OSError as err:
        raise ValueError(f"{name}: cannot be read ({err.strerror}); expected {want}") from None
    if not head:
        raise ValueError(f"{name}: is empty; expected {want}")
    return p


def input_dir(path, what: str, flag: str | None = None, expected: str | None = None) -> Path:
    """``path`` checked to be a folder."""
    p = Path(path)
    want = expected or what
    name = _name(flag, what, p)
    if not p.exists():
        raise FileNotFoundError(f"{name}: no such folder; expected {want}")
    if not p.is_dir():
        raise ValueError(f"{name}: is a file, not a folder; expected {want}")
    return p


def read_text(path, what: str, flag: str | None = None) -> str:
    """A UTF-8 text file's text, a byte-order mark at its start dropped (an undecodable one an error naming it)."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise ValueError(f"{_name(flag, what, p)}: not UTF-8 text; expected {what} as text") from None
    except OSError as err:
        if p.is_dir():
            raise ValueError(f"{_name(flag, what, p)}: is a folder; expected {what}") from None
        raise ValueError(f"{_name(flag, what, p)}: cannot be read ({err.strerror}); expected {what}") from None


def read_json(path, what: str, kind: type = dict, flag: str | None = None):
    """The JSON in a file, which must be a ``kind`` (dict: an object, list: an array)."""
    p = input_file(path, what, flag)
    try:
        data = json.loads(read_text(p, what, flag))
    except json.JSONDecodeError as err:
        raise ValueError(f"{_name(flag, what, p)}: not JSON ({err.msg} at line {err.lineno}); expected {what}") from None
    if not isinstance(data, kind):
        want = {dict: "a JSON object {...}", list: "a JSON array [...]"}.get(kind, kind.__name__)
        got = type(data).__name__ if not isinstance(data, (list, dict)) else ("an empty " if not data else "") + \
            ("array" if isinstance(data, list) else "object")
        raise ValueError(f"{_name(flag, what, p)}: holds {got}; expected {what}: {want}")  # noqa: TRY004 - a user's file
    return data


def _existing_ancestor(p: Path) -> Path:
    a = p.absolute().parent
    while not a.exists():
        a = a.parent
    return a


def probe_writable(folder: Path, name: str, want: str) -> None:
    """Whether a file can be created in ``folder`` (tried: permissions, immutable folders, read-only disks)."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=".sarbot-probe-", dir=folder)
    except OSError as err:
        raise ValueError(f"{name}: folder {folder} cannot be written to ({err.strerror}); expected {want} "
                         "in a folder you can write to") from None
    os.close(fd)
    os.unlink(tmp)


def output_file(path, flag: str, overwrite: bool = False, suffixes: tuple[str, ...] | None = None,
                what: str = "a file name", beside: tuple[str, ...] = ()) -> Path:
    """``path`` checked as a file to write: not a folder, of one of ``suffixes``, new unless ``overwrite``
    (also its ``beside`` files, e.g. ``.json``), in a folder (made later if missing) that can be written to."""
    p = Path(path)
    name = f"{flag} {p}"
    want = what + (f" ({', '.join(suffixes)})" if suffixes else "")
    if str(path).endswith(os.sep) or p.is_dir():
        raise ValueError(f"{name}: is a folder; expected {want}")
    if suffixes and p.suffix.lower() not in suffixes:
        raise ValueError(f"{name}: {'no' if not p.suffix else 'the'} file type{' ' + p.suffix if p.suffix else ''}; expected {want}")
    anc = _existing_ancestor(p)
    if not anc.is_dir():
        raise ValueError(f"{name}: {anc} is a file, not a folder; expected {want} in a folder")
    for q in (p, *(p.with_suffix(s) for s in beside)):
        if q.is_dir():
            raise ValueError(f"{flag} {q}: is a folder; expected {want}")
        if q.exists() and not overwrite:
            raise ValueError(f"{flag} {q}: already exists; expected a new file, or --overwrite to replace it")
    probe_writable(anc, name, want)
    return p


def output_dir(path, flag: str, what: str = "a folder") -> Path:
    """``path`` checked as a folder to write into (made later if missing)."""
    p = Path(path)
    name = f"{flag} {p}"
    if p.exists() and not p.is_dir():
        raise ValueError(f"{name}: is a file; expected {what}")
    anc = p if p.is_dir() else _existing_ancestor(p)
    if not anc.is_dir():
        raise ValueError(f"{name}: {anc} is a file, not a folder; expected {what}")
    probe_writable(anc, name, what)
    return p


@contextmanager
def atomic_path(path, mkdir: bool = True) -> Iterator[Path]:
    """A temporary path beside ``path`` (same suffix, so writers that go by it still do) to write to;
    renamed to ``path`` when the block ends without an error, removed otherwise."""
    p = Path(path)
    if mkdir:
        p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.stem}.", suffix=f".tmp{p.suffix}", dir=p.parent)
    os.close(fd)
    tmp = Path(tmp)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file (mkstemp makes it private)
        os.replace(tmp, p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_bytes(path, data: bytes) -> None:
    """Write ``data`` to ``path`` via :func:`atomic_path`."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fp:
        fp.write(data)
        fp.flush()
        os.fsync(fp.fileno())


@contextmanager
def quiet_opencv() -> Iterator[None]:
    """OpenCV's own log lines (a file it cannot open or parse) kept off stderr: its error reaches the caller as one line."""
    import cv2

    try:
        level = cv2.utils.logging.getLogLevel()
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)
    except AttributeError:  # an OpenCV without its logging module
        yield
        return
    try:
        yield
    finally:
        cv2.utils.logging.setLogLevel(level)


def read_image(path, what: str = "image", flag: str | None = None, flags: int | None = None):
    """An image read by OpenCV (BGR by default), or an error naming it: missing, a folder, empty, not an image."""
    import cv2

    p = input_file(path, what, flag, expected=f"{what} (PNG, JPEG, ...)")
    with quiet_opencv():
        img = cv2.imread(str(p), cv2.IMREAD_COLOR if flags is None else flags)
    if img is None or img.size == 0:
        raise ValueError(f"{_name(flag, what, p)}: not an image OpenCV can read (corrupt, truncated or another format); "
                         "expected a PNG or JPEG image")
    return img


def read_camera(path, flag: str | None = None):
    """A stereo rig's camera YAML (``calib.yaml``), or one line naming it: missing, a folder, empty, not YAML, wrong keys."""
    from sarbot.perception.camera import StereoCamera

    p = input_file(path, "calibration", flag, expected="the camera YAML 'sarbot sim export-victims' writes (calib.yaml)")
    try:
        return StereoCamera.from_yaml(p)
    except ValueError as err:
        raise ValueError(f"{first_line(err)} (expected the camera YAML 'sarbot sim export-victims' writes)") from None


def load_npz(path: Path, keys: tuple[str, ...], read: tuple[str, ...] | None = None) -> dict:
    """The arrays of an NPZ cache, which must hold ``keys``: those named in ``read`` (None: all), the rest left
    unread; ValueError naming the file when it is a folder, empty, not an NPZ or without those arrays."""
    import zipfile

    want = "an NPZ this command wrote with --samples, or a new file name (it is then written)"
    input_file(path, "samples file", "--samples", expected=want)
    try:
        with np.load(path, allow_pickle=False) as z:
            missing = [k for k in keys if k not in z.files]
            if missing:
                raise ValueError(f"--samples {path}: not a samples file of this command (no {', '.join(missing)}); expected {want}")
            return {k: z[k] for k in (z.files if read is None else read)}
    except (OSError, EOFError, zipfile.BadZipFile) as e:
        raise ValueError(f"--samples {path}: not a samples file (not an NPZ: {first_line(e)}); expected {want}") from None
    except ValueError as e:
        if str(e).startswith("--samples"):
            raise
        raise ValueError(f"--samples {path}: not a samples file (not an NPZ: {first_line(e)}); expected {want}") from None
