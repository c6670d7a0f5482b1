"""run_episode(): a Python callable as the model through whole episodes (hand-written fixture
replies, NOT model output), a callable that raises, provider specs as on the CLI, the record,
and two episodes in two Python threads."""

import sys
import threading

import pytest

import instructflow as ifl
from conftest import FIXTURES, FixtureModel


def run(scene, fixture, **kw):
    model = FixtureModel(fixture)
    result = ifl.run_episode(scene, model=model, seed=7, budget=40, **kw)
    return result, model


def test_collision_repair_through_a_whole_episode(covered, tmp_path):
    r, model = run(covered, "collision_repair.fixture.jsonl", out_dir=tmp_path)
    assert isinstance(r, ifl.EpisodeResult)
    assert r.success and r.status == "success", r.reason
    assert r.feedback_rounds == 1
    assert model.roles() == ["planner", "codegen", "constraints", "planner", "codegen"]
    # The callable saw chat messages and the sampling options with the role tag.
    role, messages, options = model.calls[0]
    assert messages[0]["role"] in ("system", "user") and isinstance(messages[-1]["content"], str)
    assert "temperature" in options and options["episode"]
    assert r.model == "python:FixtureModel" and r.method == "instructflow"
    record = r.record
    assert ifl.missing_record_fields(record) == []
    assert record["result"]["success"] is True and len(record["rounds"]) == 2
    assert record["llm"] == "python:FixtureModel" and record["task"] == "unstack"
    assert r.record_path and ifl.read_record(r.record_path) == record


def test_success_in_round_zero(uncovered):
    r, model = run(uncovered, "success_round0.fixture.jsonl", model_name="my-local-model")
    assert r.success and r.feedback_rounds == 0 and r.record_path is None
    assert model.roles() == ["planner", "codegen"]
    assert r.model == "python:my-local-model"


def test_the_sampler_reaches_the_instructflow_loop(covered):
    r, model = run(covered, "collision_repair.fixture.jsonl", sampler="guided")
    assert r.success and r.feedback_rounds == 1, r.reason
    assert r.method == "instructflow~sampler=guided"  # as the key of a bench store
    assert r.record["method"] == r.method
    assert r.record["options"]["sampler"] == "guided"
    with pytest.raises(ifl.InputError, match="sampler: unknown sampler"):
        ifl.run_episode(covered, model=model, sampler="annealing")


def test_a_callable_that_raises_is_a_provider_error(covered):
    def broken(messages, options):
        raise ValueError("the local model crashed")

    r = ifl.run_episode(covered, model=broken, seed=7, budget=40)
    assert not r.success and r.status == "llm_error"
    assert "ValueError: the local model crashed" in r.reason
    assert ifl.missing_record_fields(r.record) == []


def test_a_callable_returning_no_text_is_a_provider_error(covered):
    r = ifl.run_episode(covered, model=lambda m, o: 42, seed=7, budget=40)
    assert r.status == "llm_error" and "expected str" in r.reason


def test_keyboard_interrupt_in_the_callable_is_raised_again(covered):
    def interrupted(messages, options):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        ifl.run_episode(covered, model=interrupted, seed=7, budget=40)


def test_a_provider_spec_as_on_the_cli(covered, tmp_path):
    fixture = FIXTURES / "collision_repair.fixture.jsonl"
    spec = f"command:{sys.executable} tests/data/fixtures/serve_fixture.py {fixture} {tmp_path}"
    r = ifl.run_episode(covered, model=spec, seed=7, budget=40, cache=False)
    assert r.success and r.feedback_rounds == 1 and r.model == spec


def test_bad_arguments_are_input_errors(covered):
    with pytest.raises(ifl.InputError, match="instructflow"):
        ifl.run_episode(covered, model=lambda m, o: "", method="no-such-method")
    with pytest.raises(ifl.InputError):
        ifl.run_episode(covered, model=3)
    with pytest.raises(ifl.InputError):
        ifl.run_episode(covered, model="nonsense-spec")
    with pytest.raises(ifl.InputError):
        ifl.run_episode(covered, model=lambda m, o: "", reasoning="psychic")


def _comparable(record):
    # Timings and the accounting's latencies are the only machine-dependent fields.
    drop = {"metrics", "timing", "timings", "tokens", "latency_ms"}

    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in drop and "seconds" not in k}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x

    return strip(record)


def test_two_episodes_in_two_python_threads(covered, uncovered):
    alone = [run(covered, "collision_repair.fixture.jsonl")[0],
             run(uncovered, "success_round0.fixture.jsonl")[0]]
    results = [None, None]
    errors = []

    def work(i, scene, fixture):
        try:
            results[i] = run(scene, fixture)[0]
        except BaseException as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(0, covered, "collision_repair.fixture.jsonl")),
               threading.Thread(target=work, args=(1, uncovered, "success_round0.fixture.jsonl"))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert [r.success for r in results] == [True, True]
    assert [r.feedback_rounds for r in results] == [1, 0]
    for together, before in zip(results, alone):
        assert _comparable(together.record) == _comparable(before.record)
