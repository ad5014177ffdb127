"""``sarbot station``'s background flags: a bad one stops it at once with one line naming the flag."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sarbot.cli import main
from sarbot.config import StationConfig
from sarbot.station.background import station_background


@pytest.fixture
def picture(tmp_path):
    path = tmp_path / "site.png"
    cv2.imwrite(str(path), np.full((100, 200, 3), 80, np.uint8))
    return path


@pytest.mark.parametrize("flags, says", [
    (["--background", "{missing}", "--background-bounds=-10,-5,10,5"], "--background: no file "),
    (["--background", "{notpng}", "--background-bounds=-10,-5,10,5"], "--background "),
    (["--background", "{png}"], "--background needs --background-bounds WEST,SOUTH,EAST,NORTH"),
    (["--background-bounds=-10,-5,10,5"], "--background-bounds needs --background"),
    (["--background", "{png}", "--background-bounds=-10,-5,10"], "--background-bounds must be WEST,SOUTH,EAST,NORTH"),
    (["--background", "{png}", "--background-bounds=10,-5,-10,5"], "--background-bounds must have west < east"),
    (["--background", "{png}", "--background-bounds", "a,b,c,d"], "--background-bounds must be WEST,SOUTH,EAST,NORTH"),
])
def test_bad_background_flags_give_one_clear_line(flags, says, picture, tmp_path, capsys):
    notpng = tmp_path / "notes.png"
    notpng.write_text("not a picture")
    flags = [f.format(missing=tmp_path / "nope.png", notpng=notpng, png=picture) for f in flags]
    db = tmp_path / "station.db"
    assert main(["station", "--port", "0", "--db", str(db), "--token", "test-token-1", *flags]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and says in err and "Traceback" not in err, err
    assert not db.exists()  # stopped before anything started


def test_the_background_from_the_flags_or_the_config(picture, capsys):
    bg = station_background(str(picture), "-10,-5,10,5", StationConfig())
    assert (bg.width_px, bg.height_px, bg.bounds, bg.media_type) == (200, 100, (-10.0, -5.0, 10.0, 5.0), "image/png")
    assert bg.metres_per_px == (0.1, 0.1)
    st = StationConfig(background=str(picture), background_bounds=(0.0, 0.0, 40.0, 20.0))
    assert station_background(None, None, st).bounds == (0.0, 0.0, 40.0, 20.0)
    assert station_background(None, "-10,-5,10,5", st).bounds == (-10.0, -5.0, 10.0, 5.0)  # the flag wins
    assert station_background(None, None, StationConfig()) is None
    with pytest.raises(ValueError, match="station.background: no file"):
        station_background(None, None, StationConfig(background="/nonexistent.png", background_bounds=(0, 0, 1, 1)))
