"""Random config files (issue 20): random values for random real keys, unknown keys, random YAML and
random bytes. :func:`load_config` gives either a :class:`Config` holding exactly the values the file
says (no ``true`` read as 1.0, no ``"1"`` read as a number, no ``.inf`` or ``.nan`` where a finite
number is meant) or a :class:`ConfigError` of one line naming the file; never another exception."""

from __future__ import annotations

import math

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import BaseModel

from sarbot.config import Config, ConfigError, dump_config, load_config

SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                            HealthCheck.function_scoped_fixture])
DEFAULTS = yaml.safe_load(dump_config(Config()))
INFINITY_OK = {("control", "fusion", "p")}


def _leaves(d, prefix=()):
    for k, v in d.items():
        if isinstance(v, dict) and v:
            yield from _leaves(v, prefix + (k,))
        else:
            yield prefix + (k,), v


LEAVES = sorted(_leaves(DEFAULTS))
PATHS = [p for p, _ in LEAVES]

_VALUE = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6), st.integers(), st.floats(allow_nan=True, allow_infinity=True),
    st.floats(0.01, 100), st.sampled_from([math.inf, -math.inf, math.nan, 0, 1, -1, 0.5, 1.0, 16, 64, 1e-3]),
    st.text(max_size=20), st.sampled_from(["1", "0.5", "auto", "true", "inf", ".inf", "combined", "field", "GAB", ""]),
    st.lists(st.one_of(st.floats(-10, 10), st.text(max_size=5), st.booleans()), max_size=5),
    st.dictionaries(st.text(max_size=6), st.integers(0, 3), max_size=3),
)


def _section_at(path: tuple):
    """The config section (a model) at ``path``, None when ``path`` leads elsewhere (a mapping, a value)."""
    cls = Config
    for part in path:
        field = next((f for n, f in cls.model_fields.items() if part in (n, f.alias)), None)
        t = None if field is None else field.annotation
        models = [] if t is None else [x for x in (t, *getattr(t, "__args__", ())) if isinstance(x, type)
                                       and issubclass(x, BaseModel)]
        if not models or getattr(t, "__origin__", None) is dict:
            return None
        cls = models[0]
    return cls


def _set(doc: dict, path: tuple, value) -> None:
    for k in path[:-1]:
        nxt = doc.get(k)
        if not isinstance(nxt, dict):
            nxt = doc[k] = {}
        doc = nxt
    doc[path[-1]] = value


def _get(cfg, path: tuple):
    v = cfg
    for k in path:
        v = getattr(v, "lam" if k == "lambda" else k) if not isinstance(v, dict) else v[k]
    return v


def _load(tmp_path, text: str | bytes) -> Config | None:
    path = tmp_path / "fuzz.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass"))
    try:
        return load_config(path)
    except ConfigError as err:
        msg = str(err)
        assert "\n" not in msg and str(path) in msg, msg
        return None


def _same(got, want) -> bool:
    """A value in the Config is the one the file gave: its kind (a boolean stays a boolean, text stays
    text, a number a number) and its value."""
    if isinstance(want, bool) or isinstance(got, bool):
        return type(want) is type(got) and want == got
    if isinstance(want, str) or isinstance(got, str):
        return isinstance(want, str) and isinstance(got, str) and want == got
    if want is None or got is None:
        return want is got
    if isinstance(want, (int, float)):
        return isinstance(got, (int, float)) and (got == want or (math.isnan(got) and math.isnan(want)))
    if isinstance(want, list):
        return isinstance(got, (list, tuple)) and len(got) == len(want) and all(map(_same, got, want))
    if isinstance(want, dict):
        got = got if isinstance(got, dict) else got.model_dump(by_alias=True)
        return set(got) == set(want) and all(_same(got[k], want[k]) for k in want)
    return got == want


def _no_silent_change(cfg: Config, changes: dict[tuple, object]) -> None:
    for path, value in changes.items():
        got = _get(cfg, path)
        assert _same(got, value), (path, value, got)
        if isinstance(value, float) and not math.isfinite(value):
            assert path in INFINITY_OK and value == math.inf, (path, value)


@SETTINGS
@given(changes=st.dictionaries(st.sampled_from(PATHS), _VALUE, min_size=1, max_size=4))
def test_random_values_for_real_keys_are_kept_as_given_or_refused_naming_the_key(tmp_path, changes):
    doc: dict = {}
    for path, value in changes.items():
        _set(doc, path, value)
    cfg = _load(tmp_path, yaml.safe_dump(doc))
    if cfg is not None:
        _no_silent_change(cfg, changes)
    else:
        try:
            load_config(tmp_path / "fuzz.yaml")
        except ConfigError as err:
            msg = str(err)
            # the key, or for a check across keys the section (or a key) it is in, is named
            assert any(".".join(p[:k]) in msg for p in changes for k in range(1, len(p) + 1)), msg


@SETTINGS
@given(path=st.sampled_from(PATHS), key=st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12),
       value=_VALUE)
def test_an_unknown_key_is_refused_with_its_dotted_path(tmp_path, path, key, value):
    prefix = path[:-1]
    if key in {p[len(prefix)] for p in PATHS if p[:len(prefix)] == prefix and len(p) > len(prefix)} | {"lam"}:
        return
    doc: dict = {}
    _set(doc, prefix + (key,), value)
    path_file = tmp_path / "fuzz.yaml"
    path_file.write_text(yaml.safe_dump(doc))
    try:
        load_config(path_file)
    except ConfigError as err:
        dotted = ".".join(prefix + (key,))
        if _section_at(prefix) is not None:  # a section: the key by its path
            assert f"{dotted}: unknown key" in str(err), str(err)
        else:  # a mapping of behaviours (control.fusion.weights, ...): the section says which is unknown
            assert ".".join(prefix[:2]) in str(err) and "\n" not in str(err), str(err)
    else:
        raise AssertionError(f"unknown key {prefix + (key,)} accepted")


_YAML_SCALARS = st.sampled_from(["1", "1.5", ".inf", "-.inf", ".nan", "~", "null", "true", "yes", "off", "1e3", "0x10",
                                 "2024-01-01", "!!binary aGk=", "!!float abc", "'1'", '"x"', "[1, 2]", "{a: 1}",
                                 "&a [*a]", "*nope", "!!python/object:os.system x", "- a", "\t1", "1:30", "0o17"])


@SETTINGS
@given(section=st.sampled_from(sorted(DEFAULTS)), key=st.sampled_from(PATHS), scalar=_YAML_SCALARS,
       junk=st.text(max_size=30))
def test_random_yaml_text_loads_or_is_refused_in_one_line(tmp_path, section, key, scalar, junk):
    nested = "".join(f"{'  ' * i}{k}:\n" for i, k in enumerate(key[:-1])) + f"{'  ' * (len(key) - 1)}{key[-1]}: {scalar}\n"
    for text in (nested, f"{section}:\n  {junk}: {scalar}\n", junk, f"{section}: {junk}\n", nested + junk):
        _load(tmp_path, text)


@SETTINGS
@given(data=st.binary(max_size=300))
def test_random_bytes_load_or_are_refused_in_one_line(tmp_path, data):
    _load(tmp_path, data)
