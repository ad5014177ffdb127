import pytest

from sarbot.victims.synthetic import make_yolo_dataset


@pytest.fixture(scope="session")
def synth_dataset(tmp_path_factory):
    return make_yolo_dataset(tmp_path_factory.mktemp("victims") / "ds", n_images=24)
