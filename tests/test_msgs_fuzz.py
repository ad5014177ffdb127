"""Every message type of the topic map decoded from hostile bytes (issue 20): random bytes, every
truncation of a valid encoding, valid messages with one field (or a nested one) replaced by a random
value, on the bus (MessagePack) and in JSON. Decoding ends in a :class:`~sarbot.msgs.MessageError`
or in a message that passes its own checks (a finite number wherever they want one, the same message
again after another round trip); never another exception. The bus drops and counts what does not
decode, whatever the decoder raises."""

from __future__ import annotations

import math
import socket
import time

import msgspec
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sarbot import msgs as m
from tests.test_msgs import _equal, examples

EXAMPLES = examples()
TYPES = sorted(set(m.TOPICS.values()), key=lambda t: t.__name__)
BY_TYPE = {t: [e for e in EXAMPLES if type(e) is t] for t in TYPES}
SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _finite_fields(typ: type[m.Message]) -> set[str]:
    """The float fields of ``typ`` its checks want finite: a NaN there is refused at construction."""
    ex = BY_TYPE[typ][0]
    out = set()
    for name in ex.__struct_fields__:
        v = getattr(ex, name)
        if isinstance(v, float) and not isinstance(v, bool):
            try:
                msgspec.structs.replace(ex, **{name: math.nan})
            except m.MessageError:
                out.add(name)
    return out


FINITE = {t: _finite_fields(t) for t in TYPES}


def _accepted(msg: m.Message, typ: type[m.Message]) -> None:
    """What a message that decoded must be: of the type, finite where its checks want it, built again
    from its own fields without a complaint, the same after another round trip on the bus and in JSON."""
    assert type(msg) is typ
    for name in FINITE[typ]:
        v = getattr(msg, name)
        assert v is None or math.isfinite(v), (typ.__name__, name, v)  # None: an optional value left out
    typ(**{f: getattr(msg, f) for f in msg.__struct_fields__})  # the checks again: no MessageError
    assert _equal(m.decode(m.encode(msg), typ), msg)
    if not _non_finite(msg):  # JSON (msgspec's) writes inf and NaN as null, which a float field refuses
        assert _equal(m.decode_json(m.encode_json(msg), typ), msg)


def _non_finite(v) -> bool:
    """Whether a float in ``v`` (a message, nested structs, tuples, dicts; not arrays) is inf or NaN."""
    if isinstance(v, float):
        return not math.isfinite(v)
    if isinstance(v, msgspec.Struct):
        return any(_non_finite(getattr(v, f)) for f in v.__struct_fields__)
    if isinstance(v, (tuple, list)):
        return any(_non_finite(x) for x in v)
    if isinstance(v, dict):
        return any(_non_finite(x) for x in v.values())
    return False


def _decode(data: bytes, typ: type[m.Message], json: bool = False) -> str:
    try:
        msg = (m.decode_json if json else m.decode)(data, typ)
    except m.MessageError as err:
        assert str(err), "a MessageError says why"
        return "refused"
    _accepted(msg, typ)
    return "accepted"


# ------------------------------------------------------------------------ random and truncated bytes

@SETTINGS
@given(typ=st.sampled_from(TYPES), data=st.binary(max_size=512))
def test_random_bytes_of_every_type_decode_or_raise_message_error(typ, data):
    _decode(data, typ)


@SETTINGS
@given(typ=st.sampled_from(TYPES), data=st.one_of(st.binary(max_size=256), st.text(max_size=256).map(str.encode)))
def test_random_json_of_every_type_decodes_or_raises_message_error(typ, data):
    _decode(data, typ, json=True)


@pytest.mark.parametrize("msg", EXAMPLES, ids=lambda x: type(x).__name__)
def test_every_truncation_of_a_valid_message_is_refused(msg):
    for enc, json in ((m.encode(msg), False), (m.encode_json(msg), True)):
        for cut in range(len(enc)):
            assert _decode(enc[:cut], type(msg), json) == "refused", (cut, enc[:cut])


@pytest.mark.parametrize("typ", TYPES, ids=lambda t: t.__name__)
def test_every_message_on_another_topic_is_refused(typ):
    """A payload of one type on another's topic: its tag does not match, it does not decode."""
    for other in EXAMPLES:
        if type(other) is not typ:
            assert _decode(m.encode(other), typ) == "refused"


# ------------------------------------------------------------------------ fields replaced

_DTYPES = ["uint8", "uint16", "int32", "int64", "float32", "float64", "bool", "complex64", "object", "<f8", ""]


@st.composite
def _arrays(draw):
    """What an array's {dtype, shape, data} may claim, consistent or not."""
    dtype = draw(st.sampled_from(_DTYPES))
    shape = draw(st.lists(st.one_of(st.integers(0, 8), st.integers(-3, 2**64 - 1), st.booleans()), max_size=6))
    size = np.dtype(dtype).itemsize if dtype in _DTYPES[:7] else 1
    n = math.prod(s for s in shape if isinstance(s, int) and 0 <= s < 64) * size
    data = draw(st.one_of(st.just(bytes(min(n, 4096))), st.binary(max_size=64), st.text(max_size=16)))
    if draw(st.booleans()) and dtype.startswith("float") and len(data) == n and n:
        data = np.full(n // size, draw(st.sampled_from([math.nan, math.inf, -math.inf])), dtype).tobytes()
    out = {"dtype": dtype, "shape": shape, "data": data}
    if draw(st.booleans()):
        out.pop(draw(st.sampled_from(sorted(out))))
    if draw(st.booleans()):
        out["extra"] = 1
    return out


_SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-2**63, 2**64 - 1), st.integers(-10, 10),
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([math.nan, math.inf, -math.inf, -0.0, 1e308]),
    st.text(max_size=40), st.text(min_size=200, max_size=2000), st.binary(max_size=40),
)
_VALUES = st.recursive(_SCALARS | _arrays(),
                       lambda inner: st.lists(inner, max_size=5) | st.dictionaries(st.text(max_size=12), inner, max_size=5),
                       max_leaves=12)


def _paths(raw, prefix=()):
    """Every key path into a decoded (raw) message: fields, nested structs' fields, list items."""
    yield prefix
    if isinstance(raw, dict):
        for k, v in raw.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(raw, list):
        for i, v in enumerate(raw[:3]):
            yield from _paths(v, prefix + (i,))


def _replace(raw, path, value):
    if not path:
        return value
    out = dict(raw) if isinstance(raw, dict) else list(raw)
    out[path[0]] = _replace(out[path[0]], path[1:], value)
    return out


@SETTINGS
@given(idx=st.integers(0, len(EXAMPLES) - 1), pick=st.integers(0, 10_000), value=_VALUES, drop=st.booleans())
def test_a_field_replaced_by_anything_decodes_to_a_checked_message_or_is_refused(idx, pick, value, drop):
    msg = EXAMPLES[idx]
    typ = type(msg)
    raw = msgspec.msgpack.decode(m.encode(msg))
    paths = [p for p in _paths(raw) if p]
    path = paths[pick % len(paths)]
    if drop and isinstance(path[-1], str):  # a field left out
        node = raw
        for p in path[:-1]:
            node = node[p]
        mutated = _replace(raw, path[:-1], {k: v for k, v in node.items() if k != path[-1]})
    else:
        mutated = _replace(raw, path, value)
    data = msgspec.msgpack.encode(mutated)
    _decode(data, typ)
    try:
        text = msgspec.json.encode(mutated)
    except (TypeError, msgspec.EncodeError):  # bytes, non-finite floats: not JSON
        return
    _decode(text, typ, json=True)


@SETTINGS
@given(idx=st.integers(0, len(EXAMPLES) - 1), pos=st.integers(0, 10_000), byte=st.integers(0, 255),
       n=st.integers(1, 4))
def test_corrupted_bytes_of_a_valid_message_decode_to_a_checked_message_or_are_refused(idx, pos, byte, n):
    msg = EXAMPLES[idx]
    data = bytearray(m.encode(msg))
    for k in range(n):
        data[(pos + 7 * k) % len(data)] = (byte + k) % 256
    _decode(bytes(data), type(msg))


@pytest.mark.parametrize("depth", [100, 10_000, 200_000])
def test_arrays_nested_thousands_deep_are_refused(depth):
    """Before: a RecursionError out of decode (the array's {dtype, shape, data} is decoded as any value)."""
    raw = msgspec.msgpack.decode(m.encode(m.ObstaclePoints(stamp_ns=1, points_m=np.zeros((2, 2)))))
    marker = msgspec.msgpack.encode("HOLE-HOLE")
    data = msgspec.msgpack.encode({**raw, "points_m": "HOLE-HOLE"}).replace(marker, b"\x91" * depth + b"\x90")
    assert _decode(data, m.ObstaclePoints) == "refused"
    text = msgspec.json.encode({**raw, "points_m": "HOLE-HOLE"}).replace(b'"HOLE-HOLE"', b"[" * depth + b"]" * depth)
    assert _decode(text, m.ObstaclePoints, json=True) == "refused"


@pytest.mark.parametrize("kwargs, match", [
    (dict(speed_mps=-1.0), "speed_mps"), (dict(course_rad=7.0), "course_rad"), (dict(course_rad=-0.1), "course_rad"),
    (dict(hdop=-0.5), "hdop"), (dict(time_utc_s=90000.0), "time_utc_s"), (dict(num_satellites=-1), "num_satellites"),
])
def test_a_gnss_fix_out_of_range_is_refused(kwargs, match):
    with pytest.raises(m.MessageError, match=match):
        m.GnssFix(stamp_ns=0, sentence="RMC", valid=True, lat_deg=1.0, lon_deg=2.0, **kwargs)


@pytest.mark.parametrize("build", [
    lambda: m.CameraInfo(8, 6, math.inf, 5.0, 3.5, 2.5, 0.12),
    lambda: m.CameraInfo(8, 6, 5.0, 5.0, 3.5, 2.5, math.inf),
    lambda: m.OccupancyGrid(stamp_ns=0, cells=np.zeros((2, 2), np.uint8), resolution_m=math.inf, origin_m=(0.0, 0.0)),
    lambda: m.OccupancyGrid(stamp_ns=0, cells=np.zeros((2, 2), np.uint8), resolution_m=0.5, origin_m=(math.nan, 0.0)),
], ids=["camera-fx-inf", "camera-baseline-inf", "grid-resolution-inf", "grid-origin-nan"])
def test_infinite_camera_and_grid_geometry_is_refused(build):
    with pytest.raises(m.MessageError, match="finite"):
        build()


# ------------------------------------------------------------------------ the bus drops and counts

def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_the_bus_drops_and_counts_whatever_the_decoder_raises(monkeypatch):
    from sarbot.bus import Bus

    port = _free_port()
    a = Bus("fuzz", listen=[f"tcp/127.0.0.1:{port}"])
    b = Bus("fuzz", connect=[f"tcp/127.0.0.1:{port}"])
    try:
        got = []
        b.subscribe("operator/joystick", got.append)
        time.sleep(0.5)
        rng = np.random.default_rng(20)
        payloads = [rng.bytes(int(n)) for n in rng.integers(0, 200, 30)]
        payloads += [m.encode(EXAMPLES[3])[:k] for k in (0, 5, 20)]  # a Goal, truncated, on the joystick's topic
        for p in payloads:
            a.publish_raw("operator/joystick", p)
        real = m.decode

        def broken(data, typ):  # a decoder bug: not a MessageError
            if data == b"boom":
                raise RuntimeError("decoder bug")
            return real(data, typ)

        monkeypatch.setattr(m, "decode", broken)
        a.publish_raw("operator/joystick", b"boom")
        a.publish("operator/joystick", m.Joystick(stamp_ns=5, v_mps=0.2, alpha_rad=0.1))
        end = time.monotonic() + 10
        while time.monotonic() < end and not got:
            time.sleep(0.05)
        time.sleep(0.2)
        assert len(got) == 1 and got[0].v_mps == 0.2
        assert b.dropped["operator/joystick"] == len(payloads) + 1
        assert b.received["operator/joystick"] == 1
        assert "RuntimeError" in b.last_error["operator/joystick"] or "Joystick" in b.last_error["operator/joystick"]
    finally:
        b.close()
        a.close()
