"""The catalog and scenes: tasks, describe, scene generation, loading, JSON round trip."""

import json

import pytest

import instructflow as ifl
from conftest import COVERED_SCENE


def test_smoke_example_of_the_docs():
    # docs/python.md's first example, as written.
    s = ifl.scene("unstack", seed=3)  # s.state_text() is the text a model sees
    r = ifl.check("unstack", seed=3, plan=[{"name": "pick", "params": [0.0, -0.5, 0.3]}])
    assert s.state_text().startswith("RavenBelief(")
    assert isinstance(r, ifl.CheckResult)
    assert r.task == "unstack" and r.seed == 3
    assert r.executed_actions == 1
    assert isinstance(r.goal, ifl.Goal) and isinstance(r.goal.reason, str) and r.goal.reason


def test_catalog_lists_every_domain():
    names = ifl.task_names()
    assert "unstack" in names and "star" in names
    assert len(names) == len(set(names))
    blocks = ifl.tasks("blocks")
    assert blocks and all(t["domain"] == "blocks" for t in blocks)
    assert set(ifl.task_names("paper")) < set(names)
    assert "paper" in ifl.suites() and "all" in ifl.suites()
    d = ifl.describe("unstack")
    assert d["name"] == "unstack" and d["domain"] == "blocks" and d["tabletop"] is True
    assert d["goal"] and d["budget"]["paper_samples"] == 1000
    assert ifl.describe("star")["tabletop"] is False
    assert ifl.methods()[0] == "instructflow" and "proc3s" in ifl.methods()


def test_unknown_task_is_an_input_error_naming_the_valid_ones():
    with pytest.raises(ifl.InputError) as e:
        ifl.scene("no-such-task", seed=1)
    assert isinstance(e.value, ValueError) and isinstance(e.value, ifl.Error)
    assert "unstack" in str(e.value)
    with pytest.raises(ValueError):
        ifl.describe("nope")
    with pytest.raises(ifl.InputError):
        ifl.tasks("nope")


def test_scenes_are_seeded():
    a, b, c = ifl.scene("unstack", seed=3), ifl.scene("unstack", seed=3), ifl.scene("unstack", 4)
    assert a.state_text() == b.state_text()
    assert a.state_text() != c.state_text()
    assert (a.task, a.domain, a.seed) == ("unstack", "blocks", 3)
    assert a.goal == ifl.describe("unstack")["goal"]
    assert "unstack" in repr(a)


def test_scene_json_round_trip_and_files(tmp_path):
    s = ifl.scene("unstack", seed=5)
    data = s.to_json()
    assert isinstance(data, dict) and data["objects"]
    back = ifl.scene_from_json("unstack", data)
    assert back.state_text() == s.state_text()
    assert ifl.scene_from_json("unstack", json.dumps(data)).state_text() == s.state_text()
    path = tmp_path / "scene.json"
    path.write_text(s.to_json_text())
    assert ifl.load_scene("unstack", path).state_text() == s.state_text()
    covered = ifl.load_scene("unstack", COVERED_SCENE)
    assert "object_5" in covered.state_text() and covered.seed == 0
    assert "def " in covered.program_api() or "class " in covered.program_api()
    assert covered.initial_state()


def test_drawing_scene_state_text():
    s = ifl.scene("star", seed=1)
    assert s.domain == "drawing" and s.state_text().startswith("TurtleState(")
    assert ifl.scene_from_json("star", s.to_json()).state_text() == s.state_text()


def test_bad_scene_input_is_located(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"objects": [')
    with pytest.raises(ifl.InputError) as e:
        ifl.load_scene("unstack", bad)
    assert "bad.json" in str(e.value)
    with pytest.raises(ifl.InputError) as e:
        ifl.scene_from_json("unstack", {"objects": [{"name": 3}]})
    assert "scene" in str(e.value)
    with pytest.raises(ifl.Error):
        ifl.load_scene("unstack", tmp_path / "missing.json")
