"""Scenes: loaded and checked as the CLI does; errors carry file, line, column, key, message."""

import pickle

import pytest

import towsim


def test_load_applies_overrides(scene_path):
    s = towsim.Scene.load(scene_path, set={"simulation.duration": 12.5, "waves.height": 1.0})
    assert s.duration == 12.5
    assert s.name == "paper_head_waves"
    assert "height: 1" in s.to_yaml()
    assert s.schedule == [(100.0, -14.5), (200.0, -17.0), (300.0, -18.0)]
    assert s.controller_mode == "pid"


def test_set_accepts_the_cli_strings_and_pairs(scene_path):
    a = towsim.Scene.load(scene_path, set=["simulation.duration=7", "waves.enabled=false"])
    b = towsim.Scene.load(scene_path, set=[("simulation.duration", 7), ("waves.enabled", False)])
    assert a.to_yaml() == b.to_yaml()
    assert a.duration == 7


def test_to_yaml_loads_back_to_the_same_scene(scene_path, short):
    s = towsim.Scene.load(scene_path, set=short)
    again = towsim.Scene.from_yaml(s.to_yaml())
    assert again.to_yaml() == s.to_yaml()
    assert pickle.loads(pickle.dumps(s)).to_yaml() == s.to_yaml()


def test_unknown_key_in_a_file_names_file_line_column_and_key(tmp_path, scene_path, cli):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nwaves:\n  hieght: 1.0\n")
    with pytest.raises(towsim.SceneError) as e:
        towsim.Scene.load(bad)
    err = e.value
    assert (err.file, err.line, err.column, err.key) == (str(bad), 3, 3, "waves.hieght")
    assert "height" in err.message  # the nearest known key is suggested
    # The same text as the CLI's message.
    r = cli("validate", bad, check=False)
    assert r.returncode == 2
    assert r.stderr.strip() == f"towsim: {err}"


def test_bad_override_value_is_a_set_error_without_line(scene_path, cli):
    with pytest.raises(towsim.SceneError) as e:
        towsim.Scene.load(scene_path, set={"waves.height": -1})
    err = e.value
    assert err.file == "--set" and err.line is None and err.column is None
    assert err.key == "waves.height"
    r = cli("validate", scene_path, "--set", "waves.height=-1", check=False)
    assert r.stderr.strip() == f"towsim: {err}"


def test_override_string_without_equals_is_refused_as_the_cli_does(scene_path, cli):
    with pytest.raises(towsim.SceneError) as e:
        towsim.Scene.load(scene_path, set=["waves.height"])
    assert e.value.file == "--set"
    r = cli("validate", scene_path, "--set", "waves.height", check=False)
    assert r.stderr.strip() == f"towsim: {e.value}"


def test_missing_file_and_wrong_argument_types(tmp_path):
    with pytest.raises(towsim.SceneError) as e:
        towsim.Scene.load(tmp_path / "nope.yaml")
    assert e.value.file == str(tmp_path / "nope.yaml") and e.value.line is None
    with pytest.raises(TypeError):
        towsim.Scene.load(tmp_path / "nope.yaml", set="waves.height=1")
    with pytest.raises(TypeError):
        towsim.run(42)


def test_a_scene_that_cannot_be_built_is_a_scene_error(scene_path):
    # Reads fine, but a cable far too short for the vehicle's depth cannot be built.
    s = towsim.Scene.load(scene_path, set={"cable.length": 2})
    with pytest.raises(towsim.SceneError) as e:
        s.validate()
    assert e.value.file == str(scene_path) and e.value.line is None
    assert str(e.value).startswith(f"{scene_path}: ")
