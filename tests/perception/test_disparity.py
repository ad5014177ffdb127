import numpy as np
import pytest

from sarbot.config import StereoConfig
from sarbot.perception.disparity import (
    DisparityMatcher,
    compute_disparity,
    num_disparities,
    read_kitti_disparity,
    write_kitti_disparity,
)
from sarbot.perception.synthetic import shifted_pair


@pytest.mark.parametrize("row_step", [1, 2])
@pytest.mark.parametrize("shift", [7, 23])
def test_shifted_image_gives_its_shift(shift, row_step):
    left, right = shifted_pair((120, 200), shift, seed=shift)
    disp = compute_disparity(left, right, StereoConfig(num_disparities=48, row_step=row_step))
    inner = disp[10:-10, 60:-10]  # away from the left border, where no match exists
    assert np.isfinite(inner).mean() > 0.95
    assert np.nanmedian(inner) == pytest.approx(shift, abs=0.1)
    assert np.nanmean(np.abs(inner - shift) <= 0.5) > 0.95


def test_left_border_is_matched_where_a_partner_exists():
    left, right = shifted_pair((80, 160), 10, seed=1)
    disp = compute_disparity(left, right, StereoConfig(num_disparities=32))
    assert disp.dtype == np.float32 and disp.shape == left.shape
    # A disparity d at column u needs a partner at u − d ≥ 0 in the right image.
    u = np.arange(disp.shape[1])[None, :]
    assert np.all(np.isnan(disp) | (disp <= u))
    assert np.isnan(disp[:, :5]).all()
    # OpenCV alone leaves the first num_disparities columns unmatched; padded, they match.
    assert np.nanmedian(disp[:, 14:32]) == pytest.approx(10.0, abs=0.1)
    unpadded = compute_disparity(left, right, StereoConfig(num_disparities=32, pad_left=False))
    assert np.isnan(unpadded[:, :30]).all()


def test_auto_range_from_camera():
    assert num_disparities(StereoConfig(), fx_baseline=59.1) == 64
    assert num_disparities(StereoConfig(), fx_baseline=384.0) == 128  # capped
    assert num_disparities(StereoConfig(num_disparities=32), fx_baseline=384.0) == 32
    with pytest.raises(ValueError, match="needs the camera"):
        DisparityMatcher(StereoConfig())


def test_bad_pairs_are_rejected():
    m = DisparityMatcher(StereoConfig(num_disparities=16))
    good = np.zeros((40, 80), np.uint8)
    with pytest.raises(ValueError, match="not rectified to the same size: left is 80x40, right is 81x40"):
        m.compute(good, np.zeros((40, 81), np.uint8))
    with pytest.raises(ValueError, match="must be uint8"):
        m.compute(good.astype(np.float32), good)
    with pytest.raises(ValueError, match="empty"):
        m.compute(np.zeros((0, 80), np.uint8), good)
    with pytest.raises(ValueError, match=r"\(rows, cols, 3\)"):
        m.compute(np.zeros((40, 80, 4), np.uint8), good)
    with pytest.raises(ValueError, match="needs more than"):
        m.compute(np.zeros((40, 20), np.uint8), np.zeros((40, 20), np.uint8))


def test_kitti_disparity_png_round_trip(tmp_path):
    disp = np.array([[np.nan, 1.5, 100.25], [0.0, 3.0, np.nan]], np.float32)
    write_kitti_disparity(tmp_path / "d.png", disp)
    back = read_kitti_disparity(tmp_path / "d.png")
    assert np.array_equal(np.isnan(back), [[True, False, False], [True, False, True]])
    assert back[0, 1] == 1.5 and back[0, 2] == 100.25 and back[1, 1] == 3.0


def test_corrupt_disparity_file(tmp_path):
    (tmp_path / "d.png").write_bytes(b"not a png")
    with pytest.raises(ValueError, match="cannot read disparity image"):
        read_kitti_disparity(tmp_path / "d.png")


def test_low_texture_pixels_are_marked_when_asked():
    left, right = shifted_pair((80, 200), 8, seed=2)
    left[:, 120:] = 128  # a blank wall in both views
    right[:, 112:] = 128
    plain = compute_disparity(left, right, StereoConfig(num_disparities=32))
    gated = compute_disparity(left, right, StereoConfig(num_disparities=32, texture_threshold=2.0))
    blank = (slice(10, -10), slice(140, 190))
    assert np.isfinite(plain[blank]).mean() > 0.5  # SGM smears its neighbours over the blank part
    assert np.isnan(gated[blank]).all()
    textured = (slice(10, -10), slice(50, 100))
    assert np.nanmedian(gated[textured]) == pytest.approx(8.0, abs=0.1)
