"""instructflow: verified robot programs from natural-language goals, driven from Python.

The twin, CCSP and the planning loop are C++ (the compiled module ``instructflow._core``);
model-written programs run only in sandboxed ``instructflow-worker`` processes, never in this
interpreter. Simulation and sampling release the GIL. See docs/python.md.

    import instructflow as ifl
    s = ifl.scene("unstack", seed=3)          # s.state_text() is the text a model sees
    r = ifl.check("unstack", seed=3, plan=[{"name": "pick", "params": [0.0, -0.5, 0.3]}])

Errors raise ``instructflow.Error`` (a RuntimeError) carrying the located one-line message;
bad input (an unknown task, a malformed plan or scene, a program that does not load) raises
``instructflow.InputError``, which is also a ValueError.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

from . import _core
from ._core import Error, InputError, Scene

__all__ = [
    "Error",
    "InputError",
    "Scene",
    "Violation",
    "Goal",
    "CheckResult",
    "Mode",
    "Execution",
    "SolveResult",
    "EpisodeResult",
    "tasks",
    "task_names",
    "suites",
    "describe",
    "methods",
    "scene",
    "load_scene",
    "scene_from_json",
    "task_file",
    "check",
    "solve",
    "run_episode",
    "read_record",
    "read_store",
    "store_insert",
    "report_tables",
    "missing_record_fields",
]

__version__ = "0.1.0"

#: A chat message as the model callable receives it: {"role": "system" | "user" |
#: "assistant", "content": str} (plus "images" for vision prompts).
Message = Dict[str, Any]
#: model(messages, options) -> str. options holds the sampling settings (temperature, seed,
#: max_tokens, stop) and the tags "role" (planner, codegen, constraints, ...) and "episode".
ModelCallable = Callable[[List[Message], Dict[str, Any]], str]
TaskOrScene = Union[str, Scene]
PlanLike = Sequence[Mapping[str, Any]]


# --------------------------------------------------------------------------- typed results


@dataclass(frozen=True)
class Violation:
    """One constraint violation of one plan step, with the protocol's exact message."""

    step: int  #: index of the action in the plan
    action: str  #: the action's skill name ("pick", "place", "draw_line", ...)
    kind: str  #: "collision", "ik_failure", "unstable_placement", ...
    message: str  #: e.g. "[Twin] Collision detected between object_5 object gripper finger"
    entities: List[str] = field(default_factory=list)  #: objects involved
    values: Dict[str, float] = field(default_factory=dict)  #: measured values

    @classmethod
    def _from(cls, d: Mapping[str, Any]) -> "Violation":
        return cls(int(d["step"]), d["action"], d["kind"], d["message"], list(d["entities"]),
                   dict(d["values"]))

    def __str__(self) -> str:
        return f"Step {self.step}, Action {self.action}, Violation: {self.message}"


@dataclass(frozen=True)
class Goal:
    """The task's goal check after execution: whether it passed, and one line naming objects
    and measured values."""

    met: bool
    reason: str


@dataclass(frozen=True)
class CheckResult:
    """What check() found: every twin violation of every step (the planning check), then the
    execution of the plan (blocks: full physics; drawing: the lines replayed) and its goal
    check."""

    task: str
    seed: int
    plan: List[Dict[str, Any]]
    violations: List[Violation]  #: twin violations, every step
    execution_violations: List[Violation]  #: violations while executing
    executed_actions: int
    goal: Goal
    final_state: Dict[str, Any]

    @property
    def feasible(self) -> bool:
        """No twin violation in any step."""
        return not self.violations

    @property
    def success(self) -> bool:
        """Feasible in the twin and the goal is met after execution (the CLI's exit code 0)."""
        return self.feasible and self.goal.met

    @property
    def verdict(self) -> str:
        """The CLI's verdict line."""
        n = len(self.violations)
        if n:
            return f"infeasible: {n} twin violation{'' if n == 1 else 's'}"
        return "feasible, goal met" if self.goal.met else "feasible, goal not met"


@dataclass(frozen=True)
class Mode:
    """A violation mode of CCSP's failing samples (ranked by count)."""

    kind: str  #: "violation" or "program_error"
    text: str  #: "Step 0, Action pick, Violation: ...", "Program error: ..."
    message: str
    count: int  #: samples that showed it
    first_sample: int
    step: Optional[int] = None
    action: Optional[str] = None
    violation_kind: Optional[str] = None
    detail: Optional[str] = None  #: a program error's full traceback

    @classmethod
    def _from(cls, d: Mapping[str, Any]) -> "Mode":
        return cls(d["kind"], d["text"], d["message"], int(d["count"]), int(d["first_sample"]),
                   d.get("step"), d.get("action"), d.get("violation_kind"), d.get("detail"))


@dataclass(frozen=True)
class Execution:
    """The execution of a found plan and its goal check."""

    violations: List[Violation]
    executed_actions: int
    goal: Goal
    final_state: Dict[str, Any]

    @classmethod
    def _from(cls, d: Mapping[str, Any]) -> "Execution":
        return cls([Violation._from(v) for v in d["violations"]], int(d["executed_actions"]),
                   Goal(**d["goal"]), d["final_state"])


@dataclass(frozen=True)
class SolveResult:
    """What solve() found: CCSP's lowest-index feasible plan with its parameter values, or the
    ranked violation modes and the feedback text a model would read; then the plan's
    execution. ``raw`` is the full CCSP result (statistics, timing) as a dict."""

    task: str
    seed: int
    feasible: bool
    plan: List[Dict[str, Any]]  #: the feasible plan (empty when none was found)
    values: List[Any]  #: its parameter values
    parameters: List[Dict[str, str]]  #: name and shape of each parameter
    solution_index: Optional[int]
    samples_used: int
    budget: int
    modes: List[Mode]  #: ranked; also on success (the failures before the solution)
    feedback: str  #: the model-facing feedback ("" on success)
    execution: Optional[Execution]  #: None when no plan was found or execute=False
    execution_error: Optional[str]  #: an infrastructure failure while executing
    raw: Dict[str, Any]

    @property
    def success(self) -> bool:
        """A plan was found and its execution met the goal (the CLI's exit code 0)."""
        return self.execution is not None and self.execution.goal.met

    def top_violations(self, k: int = 2) -> List[Mode]:
        """The k most frequent modes (what the feedback text quotes)."""
        return self.modes[:k]

    @property
    def statistics(self) -> Dict[str, Any]:
        return self.raw["statistics"]

    @property
    def timing(self) -> Dict[str, Any]:
        """Wall-clock figures (the only part that depends on the machine and thread count)."""
        return self.raw["timing"]


@dataclass(frozen=True)
class EpisodeResult:
    """How an episode ended, with its full episode record (docs/episode-record.md) as a
    dict. status: "success", "failure" (feedback budget used up), "agent_error" (a reply
    stayed unusable after a re-ask) or "llm_error" (the model failed, e.g. the callable
    raised)."""

    task: str
    method: str
    seed: int
    model: str
    success: bool
    status: str
    feedback_rounds: int
    reason: str
    record: Dict[str, Any]
    record_path: Optional[str]  #: the record file, when out_dir was given


# --------------------------------------------------------------------------- catalog, scenes


def tasks(suite: str = "all") -> List[Dict[str, Any]]:
    """The task catalog: one dict per task of ``suite`` ("all", "paper", "hard", or a domain:
    "blocks", "drawing", "ycb") with name, domain, suites, goal and budget
    (protocol_samples, paper_samples, max_env_steps)."""
    return _core.tasks(suite)


def task_names(suite: str = "all") -> List[str]:
    """The names of the tasks of ``suite``, in catalog order."""
    return [t["name"] for t in _core.tasks(suite)]


def suites() -> List[str]:
    """The valid suite names."""
    return list(_core.suites())


def describe(task: str) -> Dict[str, Any]:
    """One task's facts: name, domain, suites, goal, budget, and whether it is a tabletop
    task. An unknown name raises InputError listing the valid ones."""
    return _core.describe(task)


def methods() -> List[str]:
    """The planning methods run_episode accepts, InstructFlow first (docs/methods.md)."""
    return list(_core.methods())


def scene(task: str, seed: int = 1, *, planar: bool = False,
          ycb_dir: Optional[str] = None) -> Scene:
    """The scene of ``task`` for episode ``seed`` (``instructflow scene --task T --seed N``).

    planar: drawing tasks only, check plans in the planar twin instead of the paper's
    embodied one (UR5e reachability of the pen), as ``--planar`` on the CLI. ycb_dir: YCB
    tasks only, build objects from the real meshes under this dataset folder."""
    return _core.make_scene(task, int(seed), not planar, ycb_dir or "")


def load_scene(task: str, path: Union[str, os.PathLike], *, planar: bool = False,
               ycb_dir: Optional[str] = None) -> Scene:
    """The scene of ``task`` read from a scene file (the format Scene.to_json writes;
    ``--scene FILE`` on the CLI). Errors are located in the file."""
    return _core.load_scene(task, os.fspath(path), not planar, ycb_dir or "")


def scene_from_json(task: str, data: Union[Mapping[str, Any], str], *, planar: bool = False,
                    ycb_dir: Optional[str] = None) -> Scene:
    """The scene of ``task`` from a dict (or JSON text) in the scene file format."""
    if isinstance(data, str):
        data = json.loads(data)
    return _core.scene_from_json(task, data, not planar, ycb_dir or "")


def task_file(path: Union[str, os.PathLike], seed: int = 1, *, judge: Optional[str] = None,
              planar: bool = False, ycb_dir: Optional[str] = None) -> Scene:
    """The scene of an own task file (TOML: goal, scene or seeded generator, budget,
    predicates; docs/own-tasks.md) for ``seed`` (``--task-file FILE`` on the CLI). The Scene
    carries the file's goal: check, solve and run_episode judge it by the file's predicates,
    else by ``judge`` (a provider spec such as "openai:gpt-4o"; default: no judge, the
    verdict is "not judged"). A malformed file raises InputError located in the file."""
    return _core.task_file_scene(os.fspath(path), int(seed), not planar, ycb_dir or "",
                                 judge or "none")


def _scene_of(task_or_scene: TaskOrScene, seed: Optional[int], planar: bool = False) -> Scene:
    if isinstance(task_or_scene, Scene):
        return task_or_scene
    if isinstance(task_or_scene, str):
        return scene(task_or_scene, 1 if seed is None else seed, planar=planar)
    raise TypeError(f"expected a task name or an instructflow.Scene, got "
                    f"{type(task_or_scene).__name__}")


def _seed_for(task_or_scene: TaskOrScene, seed: Optional[int], default: int) -> int:
    if seed is not None:
        return int(seed)
    if isinstance(task_or_scene, Scene):
        return int(task_or_scene.seed)
    return default


# --------------------------------------------------------------------------- check, solve


def check(task_or_scene: TaskOrScene, plan: PlanLike, *, seed: Optional[int] = None,
          noise: float = 0.0, planar: bool = False) -> CheckResult:
    """Steps ``plan`` through the task's twin, recording every violation of every step, then
    executes it and checks the goal (``instructflow check``).

    plan: a list of actions, {"name": "pick", "params": [x, y, z]} (a pose parameter is
    {"pose": [x, y, z, roll, pitch, yaw]}). seed: the scene's seed when a task name is given
    (default 1) and the execution noise stream. noise: std. dev. (m) of Gaussian noise on
    executed place x, y (blocks). planar: drawing, the planar twin (for a task name; a Scene
    keeps its own choice). A malformed plan raises InputError located as "plan[i]"."""
    s = _scene_of(task_or_scene, seed, planar)
    d = _core.check(s, list(plan), float(noise), _seed_for(task_or_scene, seed, 1))
    return CheckResult(
        task=d["task"], seed=int(d["seed"]), plan=d["plan"],
        violations=[Violation._from(v) for v in d["violations"]],
        execution_violations=[Violation._from(v) for v in d["execution_violations"]],
        executed_actions=int(d["executed_actions"]), goal=Goal(**d["goal"]),
        final_state=d["final_state"])


def _program_text(program: Union[str, os.PathLike]) -> str:
    if isinstance(program, os.PathLike):
        with open(program, encoding="utf-8") as f:
            return f.read()
    if not isinstance(program, str):
        raise TypeError(f"program must be str or a path, got {type(program).__name__}")
    return program


def solve(task_or_scene: TaskOrScene, program: Union[str, os.PathLike], *,
          seed: Optional[int] = None, budget: Optional[int] = None, threads: int = 1,
          top_k: int = 2, batch: int = 0, noise: float = 0.0, execute: bool = True,
          planar: bool = False,
          progress: Optional[Callable[[Dict[str, Any]], None]] = None,
          sampler: str = "rejection", constraints: Sequence[str] = ()) -> SolveResult:
    """Runs CCSP for a plan program on a scene, then executes the plan found
    (``instructflow solve``).

    program: the program text — a model reply with a ```python block, or bare Python
    defining gen_plan/gen_domain — or a path (os.PathLike) to read it from. It runs only in
    sandboxed instructflow-worker processes. seed: scene seed when a task name is given
    (default 0, as on the CLI), and the sampling and execution-noise streams. budget: samples
    (default: the task's paper budget). threads: worker threads; results do not depend on it.
    batch: samples grounded per sandbox round trip (0: adaptive, from the measured costs);
    results do not depend on it.
    progress: called with {"completed", "budget", "feasible_found", "finished"} while sampling
    (from worker threads, one call at a time); an exception it raises is re-raised once
    sampling has ended. planar: drawing, the planar twin (for a task name).
    sampler: "rejection" (the paper's uniform sampling), "guided" or "cem" (docs/ccsp.md);
    constraints: formulas of docs/constraints.md guiding the guided/cem sampler, e.g.
    "x_offset ∈ [0.004, 0.006]" (an interval narrows the domain, a state or plan constraint
    rejects samples before physics); they need sampler "guided" or "cem". A program that does
    not load raises InputError with the runtime's located diagnostic; so do an unknown sampler
    and a constraint that does not parse (located as constraints[i]:1:col)."""
    seed_value = _seed_for(task_or_scene, seed, 0)
    s = _scene_of(task_or_scene, seed_value, planar)
    if isinstance(constraints, str):
        constraints = [constraints]
    d = _core.solve(s, _program_text(program), seed_value, int(budget or 0), int(threads),
                    int(top_k), int(batch), float(noise), bool(execute), progress, str(sampler),
                    [str(c) for c in constraints])
    c = d["ccsp"]
    return SolveResult(
        task=d["task"], seed=int(d["seed"]), feasible=bool(c["feasible"]),
        plan=c.get("plan", []), values=c.get("values", []), parameters=c["parameters"],
        solution_index=c["solution_index"], samples_used=int(c["samples_used"]),
        budget=int(c["budget"]), modes=[Mode._from(m) for m in c["modes"]],
        feedback=d["feedback"],
        execution=Execution._from(d["execution"]) if d["execution"] is not None else None,
        execution_error=d["execution_error"], raw=c)


# --------------------------------------------------------------------------- episodes


def run_episode(task_or_scene: TaskOrScene, *, model: Union[ModelCallable, str],
                seed: Optional[int] = None, method: str = "instructflow", max_rounds: int = 5,
                reasoning: str = "computed", budget: Optional[int] = None, threads: int = 1,
                temperature: float = 0.0, planar: bool = False, cache: bool = True,
                model_name: Optional[str] = None,
                out_dir: Optional[Union[str, os.PathLike]] = None,
                sampler: str = "rejection") -> EpisodeResult:
    """Runs one planning episode (``instructflow run``).

    model: a Python callable ``model(messages, options) -> str`` — e.g. a local
    transformers or vLLM model — or a provider spec as on the CLI ("openai:gpt-4o",
    "replay:FILE", "record:FILE=SPEC", "exchange:DIR", "command:CMD"). The callable is
    called with the GIL held, from the episode's thread; if it raises, the call fails like a
    provider error (status "llm_error", the exception in the reason); KeyboardInterrupt and
    SystemExit end the episode and are raised again here.
    method: one of methods(). seed: scene seed when a task name is given (default 1), and the
    episode's sampling streams. max_rounds: feedback rounds after round 0. reasoning:
    "computed" or "llm" for the spatial/density reasoning nodes. budget: CCSP samples per
    round (default: the task's paper budget). planar: drawing tasks, check in the planar twin
    instead of the paper's embodied one (for a task name; a Scene keeps its own choice).
    cache: use the response cache for provider specs (temperature 0). model_name: the name
    the record shows for a callable (default: its __qualname__). out_dir: also write the
    episode record file there ("<method>-<task>-seed<seed>.json"). sampler: the CCSP sampler
    of the InstructFlow methods, "rejection", "guided" (the induced constraints narrow the
    domain and reject samples before physics) or "cem" (``--sampler`` of the CLI); the
    record's method is then e.g. "instructflow~sampler=guided", as in a bench store.

    Program code the model writes runs only in sandboxed instructflow-worker processes.
    Several episodes may run at once in several Python threads."""
    seed_value = _seed_for(task_or_scene, seed, 1)
    s = _scene_of(task_or_scene, seed_value, planar)
    d = _core.run_episode(s, model, model_name or "", seed_value, method, int(max_rounds),
                          reasoning, int(budget or 0), int(threads), float(temperature),
                          bool(cache), os.fspath(out_dir) if out_dir is not None else "",
                          str(sampler))
    return EpisodeResult(**d)


# --------------------------------------------------------------------------- records, stores


def read_record(path: Union[str, os.PathLike]) -> Dict[str, Any]:
    """An episode record file (docs/episode-record.md) as a dict."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def missing_record_fields(record: Mapping[str, Any]) -> List[str]:
    """The JSON paths of required fields an episode record lacks or has with the wrong type
    (empty: the record is complete)."""
    return list(_core.missing_record_fields(dict(record)))


def read_store(path: Union[str, os.PathLike], *, records: bool = True) -> List[Dict[str, Any]]:
    """Every episode of a benchmark results store (SQLite, docs/bench.md), in key order, as
    dicts: task, method, seed, noise, success, feedback_rounds, the metrics (None when not
    reported), finished_at, and (records=True) the full episode record as a dict. The store
    is opened read-only."""
    return _core.read_store(os.fspath(path), bool(records))


def store_insert(path: Union[str, os.PathLike], record: Union[EpisodeResult, Mapping[str, Any]]
                 ) -> str:
    """Adds an episode record (or an EpisodeResult's record) to the results store at
    ``path`` (created when absent). Returns "inserted", "identical" (already stored) or
    "conflict" (a different record is stored under the same task/method/seed; it is kept)."""
    if isinstance(record, EpisodeResult):
        record = record.record
    return _core.store_insert(os.fspath(path), dict(record))


def report_tables(source: Union[str, os.PathLike, Sequence[Union[EpisodeResult, Mapping[str, Any]]]],
                  *, tables: str = "1", format: str = "md") -> str:
    """The paper's tables (``instructflow report tables``) from a results store path or from
    a list of episode records / EpisodeResults. tables: "1", "2", "3", "4", "6", "7", a cost
    table ("model-time", "other-time", "model-calls", "tokens", "ccsp-samples", "ccsp-time"),
    a comma list, "paper", "costs" or "all". format: "md", "csv" or "json"."""
    if isinstance(source, (str, os.PathLike)):
        return _core.report_tables([], os.fspath(source), tables, format)
    recs = [r.record if isinstance(r, EpisodeResult) else dict(r) for r in source]
    return _core.report_tables(recs, "", tables, format)
