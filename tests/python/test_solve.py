"""solve(): CCSP on a scene with a program run in the sandbox, typed results, threads,
progress, errors, and the GIL released while sampling."""

import threading

import pytest

import instructflow as ifl
from conftest import codegen_reply

PROGRAM = codegen_reply("success_round0.fixture.jsonl")  # hand-written, not model output


def test_a_feasible_program_gives_a_plan_that_is_executed(uncovered):
    r = ifl.solve(uncovered, PROGRAM, seed=7, budget=40)
    assert isinstance(r, ifl.SolveResult)
    assert r.feasible and r.solution_index is not None
    assert r.samples_used == r.solution_index + 1 and r.budget == 40
    assert [a["name"] for a in r.plan] == ["pick", "place"]
    assert {p["name"] for p in r.parameters} == {"x_offset", "y_offset"}
    assert len(r.values) == 2 and all(abs(v) <= 0.01 for v in r.values)
    assert r.feedback == ""
    assert r.execution is not None and r.execution.goal.met and r.success
    assert r.timing["threads"] == 1 and "statistics" in r.raw


def test_an_infeasible_program_reports_ranked_modes(covered):
    r = ifl.solve(covered, PROGRAM, seed=7, budget=20)
    assert not r.feasible and r.plan == [] and r.execution is None and not r.success
    assert r.samples_used == 20
    assert r.modes and isinstance(r.modes[0], ifl.Mode)
    top = r.top_violations(1)[0]
    assert top.kind == "violation" and top.step == 0 and top.action == "pick"
    assert top.count == 20 and "Collision" in top.text
    assert "Collision" in r.feedback
    assert [m.count for m in r.modes] == sorted((m.count for m in r.modes), reverse=True)


def test_results_do_not_depend_on_threads(uncovered):
    one = ifl.solve(uncovered, PROGRAM, seed=3, budget=30, threads=1)
    two = ifl.solve(uncovered, PROGRAM, seed=3, budget=30, threads=2)
    assert one.plan == two.plan and one.values == two.values
    assert one.solution_index == two.solution_index and one.modes == two.modes


def test_progress_is_reported_and_its_exception_re_raised(covered):
    seen = []
    ifl.solve(covered, PROGRAM, seed=1, budget=30, progress=seen.append)
    assert seen and seen[-1]["finished"] and seen[-1]["completed"] == 30
    assert all(p["budget"] == 30 for p in seen)
    assert [p["completed"] for p in seen] == sorted(p["completed"] for p in seen)

    def boom(_):
        raise RuntimeError("progress boom")

    with pytest.raises(RuntimeError, match="progress boom"):
        ifl.solve(covered, PROGRAM, seed=1, budget=10, progress=boom)


def test_a_program_that_does_not_load_is_a_located_input_error(covered):
    with pytest.raises(ifl.InputError) as e:
        ifl.solve(covered, "def gen_plan(initial):\n    return [\n", budget=5)
    assert "program" in str(e.value) and "line" in str(e.value).lower()
    with pytest.raises(ifl.InputError):
        ifl.solve(covered, PROGRAM, budget=5, threads=0)


def test_program_from_a_path(tmp_path, uncovered):
    path = tmp_path / "prog.txt"
    path.write_text(PROGRAM)
    assert ifl.solve(uncovered, path, seed=7, budget=40).plan == \
        ifl.solve(uncovered, PROGRAM, seed=7, budget=40).plan


def test_the_gil_is_released_while_sampling(covered):
    done = threading.Event()
    ticks = 0

    def run():
        try:
            ifl.solve(covered, PROGRAM, seed=2, budget=60)
        finally:
            done.set()

    t = threading.Thread(target=run)
    t.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    # With the GIL held for the whole solve, this thread would not have run at all.
    assert ticks > 20


def _value(result, name):
    return result.values[[p["name"] for p in result.parameters].index(name)]


def test_the_guided_sampler_samples_inside_an_interval_constraint(uncovered):
    # The program samples x_offset in [-0.01, 0.01]; the interval narrows the domain.
    for seed in (3, 7):
        r = ifl.solve(uncovered, PROGRAM, seed=seed, budget=40, sampler="guided",
                      constraints=["x_offset ∈ [0.004, 0.006]"])
        assert r.feasible and r.success
        assert 0.004 <= _value(r, "x_offset") <= 0.006
        assert -0.01 <= _value(r, "y_offset") <= 0.01
    cem = ifl.solve(uncovered, PROGRAM, seed=3, budget=40, sampler="cem",
                    constraints="x_offset < -0.005")  # one formula as a plain string
    assert cem.feasible and _value(cem, "x_offset") < -0.005


def test_bad_sampler_requests_are_input_errors(uncovered):
    with pytest.raises(ifl.InputError, match="sampler: unknown sampler"):
        ifl.solve(uncovered, PROGRAM, budget=5, sampler="annealing")
    with pytest.raises(ifl.InputError, match="constraints: only with sampler guided or cem"):
        ifl.solve(uncovered, PROGRAM, budget=5, constraints=["x_offset > 0"])
    with pytest.raises(ifl.InputError, match=r"constraints\[1\]:1:"):
        ifl.solve(uncovered, PROGRAM, budget=5, sampler="guided",
                  constraints=["x_offset > 0", "x_offset ∈ [0.1"])
