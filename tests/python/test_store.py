"""Records and results stores as plain data: insert, read back, and the paper's tables."""

import pytest

import instructflow as ifl
from conftest import FixtureModel


@pytest.fixture(scope="module")
def episode():
    s = ifl.load_scene("unstack", "tests/data/fixtures/covered_unstack.scene.json")
    return ifl.run_episode(s, model=FixtureModel("collision_repair.fixture.jsonl"), seed=7,
                           budget=40)


def test_store_insert_and_read(tmp_path, episode):
    store = tmp_path / "results.sqlite"
    assert ifl.store_insert(store, episode) == "inserted"
    assert ifl.store_insert(store, episode.record) == "identical"
    rows = ifl.read_store(store)
    assert len(rows) == 1
    row = rows[0]
    assert (row["task"], row["method"], row["seed"], row["success"]) == \
        ("unstack", "instructflow", 7, True)
    assert row["feedback_rounds"] == 1 and row["finished_at"]
    assert row["record"] == episode.record
    assert "record" not in ifl.read_store(store, records=False)[0]


def test_report_tables_from_a_store_and_from_records(tmp_path, episode):
    store = tmp_path / "results.sqlite"
    ifl.store_insert(store, episode)
    from_store = ifl.report_tables(store, tables="1")
    assert "Unstack" in from_store and "InstructFlow | 100% (1/1)" in from_store
    assert ifl.report_tables([episode], tables="1") == from_store
    assert ifl.report_tables([episode.record], tables="6", format="csv")
    with pytest.raises(ifl.InputError):
        ifl.report_tables(store, tables="99")


def test_errors_carry_code_and_location(tmp_path):
    with pytest.raises(ifl.Error) as e:
        ifl.read_store(tmp_path / "absent.sqlite")
    assert e.value.code and str(e.value)
    with pytest.raises(ifl.InputError) as e:
        ifl.store_insert(tmp_path / "s.sqlite", {"task": "unstack"})
    assert isinstance(e.value.where, str)
