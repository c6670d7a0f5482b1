"""Shared helpers of the Python API tests: paths of the fixtures and a model callable that
answers from a hand-written fixture (tests/data/fixtures/*.fixture.jsonl, NOT model output),
the next reply of the request's agent role each time, as tests/data/fixtures/serve_fixture.py
does for the CLI."""

import json
import pathlib
import threading

import pytest

FIXTURES = pathlib.Path("tests/data/fixtures")
COVERED_SCENE = FIXTURES / "covered_unstack.scene.json"


class FixtureModel:
    """model(messages, options) -> str serving a fixture's replies in order per role."""

    def __init__(self, name):
        lines = (FIXTURES / name).read_text().splitlines()
        self.replies = {}
        for line in lines:
            if line.strip():
                entry = json.loads(line)
                reply = entry["reply"] if "reply" in entry else "\n".join(entry["reply_lines"])
                self.replies.setdefault(entry["role"], []).append(reply)
        self.calls = []  # (role, messages, options)
        self._lock = threading.Lock()

    def __call__(self, messages, options):
        role = options["role"]
        with self._lock:
            served = sum(1 for c in self.calls if c[0] == role)
            self.calls.append((role, messages, options))
        replies = self.replies.get(role, [])
        if served >= len(replies):
            raise LookupError(f"fixture has no reply left for role {role}")
        return replies[served]

    def roles(self):
        return [c[0] for c in self.calls]


def uncovered_scene_json():
    """The covered unstack scene without the two blocks on object_4 (the loop test's
    uncovered scene, on which success_round0's program succeeds)."""
    scene = json.loads(COVERED_SCENE.read_text())
    scene["objects"] = [o for o in scene["objects"] if o["name"] not in ("object_5", "object_6")]
    return scene


def codegen_reply(fixture):
    """The first codegen reply of a fixture (a model reply with a ```python block)."""
    return FixtureModel(fixture).replies["codegen"][0]


@pytest.fixture
def covered():
    import instructflow as ifl
    return ifl.load_scene("unstack", COVERED_SCENE)


@pytest.fixture
def uncovered():
    import instructflow as ifl
    return ifl.scene_from_json("unstack", uncovered_scene_json())
