import numpy as np
import pytest

from sarbot.sim.terrain import apron_heights, make_terrain


def test_the_apron_runs_on_from_the_site_edge_and_sinks_under_the_site():
    t = make_terrain(np.random.default_rng(4), size_m=50.0, spacing_m=0.5)
    h, outer = apron_heights(t, margin_m=30.0, spacing_m=2.5)
    assert outer == pytest.approx(55.0)
    coords = -outer + np.arange(h.shape[0]) * 2.5
    X, Y = np.meshgrid(coords, coords)
    on_edge = np.isclose(np.maximum(np.abs(X), np.abs(Y)), 25.0)
    # on the edge the apron has the site's own height: no step where the two meet
    np.testing.assert_allclose(h[on_edge], t.height(X[on_edge], Y[on_edge]), atol=1e-9)
    # beyond it, the height of the nearest edge point
    far = (X > 40) & (np.abs(Y) < 20)
    np.testing.assert_allclose(h[far], t.height(np.full(far.sum(), 25.0), Y[far]), atol=1e-9)
    inside = (np.abs(X) < 24) & (np.abs(Y) < 24)
    assert np.all(h[inside] < t.heights.min() - 1.9)


@pytest.mark.parametrize("kw", [{"margin_m": 0.0}, {"margin_m": 5.0, "spacing_m": -1.0}, {"margin_m": 5.0, "sink_m": 0.0}])
def test_the_apron_refuses_sizes_that_are_not_positive(kw):
    t = make_terrain(np.random.default_rng(0), size_m=30.0, spacing_m=0.5)
    with pytest.raises(ValueError, match="apron"):
        apron_heights(t, **kw)
