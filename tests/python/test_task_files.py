"""Own task files (docs/own-tasks.md) in the API: instructflow.task_file gives a Scene that
carries the file's goal and predicates; check, solve and run_episode judge by them. The plans,
program and replies used are hand-written fixtures, not model output."""

import json

import pytest

import instructflow as ifl
from conftest import FIXTURES

TASKS = "examples/tasks"


def test_a_task_file_scene_carries_the_files_goal():
    s = ifl.task_file(f"{TASKS}/sort-into-bowls.toml")
    assert s.task == "sort-into-bowls" and s.domain == "blocks"
    assert s.goal == "Put every block into the bowl of its colour"
    assert s.info["budget"]["paper_samples"] == 500
    assert '"object_5": RavenObject(category="block", color="yellow"' in s.state_text()


def test_check_judges_by_the_files_predicates():
    s = ifl.task_file(f"{TASKS}/sort-into-bowls.toml")
    good = json.load(open(f"{TASKS}/sort-into-bowls.plan.json"))["plan"]
    r = ifl.check(s, good)
    assert not r.violations and r.goal.met, r.goal.reason
    wrong = json.load(open(f"{TASKS}/sort-into-bowls.wrong.plan.json"))["plan"]
    r = ifl.check(s, wrong)
    assert not r.goal.met
    assert "Inside(object_3, object_0) is false" in r.goal.reason


def test_solve_samples_an_own_program_on_a_task_file():
    s = ifl.task_file(f"{TASKS}/sort-into-bowls.toml", seed=2)
    r = ifl.solve(s, open(f"{TASKS}/sort-into-bowls.program.py").read())
    assert r.feasible and r.budget == 500
    assert r.execution is not None and r.execution.goal.met, r.execution.goal.reason


def test_generated_task_file_scenes_follow_the_seed():
    a = ifl.task_file(f"{TASKS}/two-towers.toml", seed=1)
    b = ifl.task_file(f"{TASKS}/two-towers.toml", seed=1)
    c = ifl.task_file(f"{TASKS}/two-towers.toml", seed=2)
    assert a.state_text() == b.state_text() != c.state_text()


def test_an_episode_on_a_task_file(tmp_path):
    # The bench fixture's stateless replies: the first reply of each role, every time.
    replies = {}
    for line in (FIXTURES / "bench_sort.fixture.jsonl").read_text().splitlines():
        entry = json.loads(line)
        replies.setdefault(entry["role"], entry["reply"])
    s = ifl.task_file(f"{TASKS}/sort-into-bowls.toml", seed=1)
    r = ifl.run_episode(s, model=lambda messages, options: replies[options["role"]],
                        max_rounds=1, budget=50, out_dir=tmp_path)
    assert r.success and r.status == "success", r.reason
    assert r.record["task"] == "sort-into-bowls"
    assert r.record["goal"] == "Put every block into the bowl of its colour"


def test_a_malformed_task_file_is_a_located_input_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "t"\ndomain = "blocks"\ngoal = "g"\n[[scene.objects]]\n'
                   'name = "object_0"\ncategory = "block"\ncolor = "red"\n'
                   'position = [0.9, -0.5, 0.02]\n')
    with pytest.raises(ifl.InputError) as e:
        ifl.task_file(bad)
    assert str(bad) in str(e.value) and "off the table" in str(e.value)
    with pytest.raises(ifl.InputError):
        ifl.task_file(tmp_path / "missing.toml")
