"""check(): every twin violation of every step, execution and the goal verdict."""

import pytest

import instructflow as ifl


def test_picking_the_covered_block_collides(covered):
    # object_4 lies under object_5 and object_6: the fingers hit object_5.
    r = ifl.check(covered, plan=[{"name": "pick", "params": [0.1, -0.5, 0.02]}])
    assert not r.feasible and not r.success
    assert r.violations, r
    v = r.violations[0]
    assert isinstance(v, ifl.Violation)
    assert (v.step, v.action) == (0, "pick")
    assert v.kind == "collision" and "Collision" in v.message
    assert str(v).startswith("Step 0, Action pick, Violation: ")
    assert r.verdict.startswith("infeasible")
    assert not r.goal.met


def test_a_feasible_plan_meets_the_goal(uncovered):
    # success_round0's plan on the uncovered scene: green block into the green bowl.
    plan = [{"name": "pick", "params": [0.1, -0.5, 0.02]},
            {"name": "place", "params": [-0.15, -0.6, 0.03]}]
    r = ifl.check(uncovered, plan=plan)
    assert r.violations == [] and r.feasible
    assert r.executed_actions == 2
    assert r.goal.met, r.goal.reason
    assert r.success and r.verdict == "feasible, goal met"
    assert r.plan == plan
    assert r.final_state["objects"]


def test_a_malformed_plan_is_a_located_input_error():
    with pytest.raises(ifl.InputError) as e:
        ifl.check("unstack", seed=3, plan=[{"name": "pick", "params": [0.0, "x"]}])
    assert "plan[0]" in str(e.value)
    with pytest.raises(ifl.InputError):
        ifl.check("unstack", seed=3, plan=[{"params": []}])
    with pytest.raises(ifl.InputError):
        ifl.check("unstack", seed=3, plan=[{"name": "pick", "params": [object()]}])
    with pytest.raises(TypeError):
        ifl.check(42, plan=[])


def test_check_is_deterministic_for_a_seed():
    plan = [{"name": "pick", "params": [0.0, -0.5, 0.3]}]
    assert ifl.check("unstack", seed=3, plan=plan) == ifl.check("unstack", seed=3, plan=plan)
