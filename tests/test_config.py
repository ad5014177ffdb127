import pytest

from sarbot.config import Config, ConfigError, config_from_dict, dump_config, load_config


def test_defaults_are_valid_and_round_trip(tmp_path):
    path = tmp_path / "sarbot.yaml"
    path.write_text(dump_config(Config()))
    assert load_config(path) == Config()


def test_unknown_key_is_named():
    with pytest.raises(ConfigError, match=r"traversability\.roughnes_px: unknown key"):
        config_from_dict({"traversability": {"roughnes_px": 3}})


def test_bad_value_names_key_and_value():
    with pytest.raises(ConfigError, match=r"stereo: .*multiple of 16.*"):
        config_from_dict({"stereo": {"num_disparities": 50}})


def test_band_distances_must_be_ordered():
    with pytest.raises(ConfigError, match="free_distance_m must be larger"):
        config_from_dict({"traversability": {"stop_distance_m": 5.0, "free_distance_m": 2.0}})


def test_the_goal_must_slow_down_inside_the_reach_radius_not_before_it():
    with pytest.raises(ConfigError, match=r"slow_distance_m \(0.5\) must be below navigation.reach_radius_m \(0.4\)"):
        config_from_dict({"navigation": {"reach_radius_m": 0.4}})
    assert config_from_dict({"navigation": {"reach_radius_m": 0.4}, "control": {"goal": {"slow_distance_m": 0.3}}})


def test_the_look_again_distance_must_lie_beyond_where_the_camera_sees_the_ground():
    with pytest.raises(ConfigError, match=r"look_again_m \(1.5\) must be 0 \(off\) or beyond mission.map_clear_from_m \(2.0\)"):
        config_from_dict({"control": {"safety": {"look_again_m": 1.5}}})
    with pytest.raises(ConfigError, match=r"look_again_m \(2.3\) must be 0"):
        config_from_dict({"mission": {"map_clear_from_m": 2.5}})
    assert config_from_dict({"control": {"safety": {"look_again_m": 0}}}).control.safety.look_again_m == 0
    assert config_from_dict({"mission": {"map_clear_from_m": 1.5}, "control": {"safety": {"look_again_m": 1.8}}})


def test_not_yaml_and_not_mapping(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("stereo: [unclosed")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(bad)
    bad.write_text("- a\n- b\n")
    with pytest.raises(ConfigError, match="expected a mapping"):
        load_config(bad)


def test_missing_file():
    with pytest.raises(ConfigError, match="cannot read config"):
        load_config("/nonexistent/sarbot.yaml")


def test_the_tracker_takes_its_own_network_threshold_and_no_second_look_unless_asked():
    from sarbot.config import VictimsConfig

    c = VictimsConfig(stages=["network", "network_verifier", "lying_cascade"], network={"threshold": 0.7, "track_threshold": 0.5})
    assert c.tracking_stages() == ["network", "lying_cascade"] and c.network.track_threshold == 0.5
    assert VictimsConfig(stages=c.stages, track={"skip": []}).tracking_stages() == c.stages
    with pytest.raises(ValueError, match="network must come before it"):
        VictimsConfig(stages=c.stages, track={"skip": ["network"]})


def test_a_recording_finishes_early_only_below_where_it_thins():
    with pytest.raises(ConfigError, match=r"record_close_below_mib \(600\) must not exceed record_thin_below_mib \(512\)"):
        config_from_dict({"mission": {"record_close_below_mib": 600}})
    assert config_from_dict({"mission": {"record_thin_below_mib": 0, "record_close_below_mib": 0}})
