#!/usr/bin/env python3
"""Rebuilds the committed seed corpora fuzz/corpus/<target>/ and dictionaries fuzz/dict/ from tests/data, data/, examples/
and the string literals of the tests (docs/fuzzing.md). Deterministic; each seed is named by
the SHA-1 of its bytes (as libFuzzer names corpus files), so rerunning changes nothing unless
the sources changed. Run from the repository root: python3 fuzz/make_seeds.py"""
import glob
import hashlib
import json
import os
import re
import shutil
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fuzz", "corpus")
MAX_SEED = 2048  # bytes per seed; libFuzzer's own -max_len stays larger
MAX_SEEDS = 24  # per target


def rel(*p):
    return os.path.join(ROOT, *p)


def fixture_replies(role):
    out = []
    for path in sorted(glob.glob(rel("tests/data/fixtures/**/*.jsonl"), recursive=True)):
        for line in open(path, encoding="utf-8"):
            line = line.strip()
            if not line:
                continue
            try:
                j = json.loads(line)
            except ValueError:
                continue
            if j.get("role") == role and isinstance(j.get("reply"), str):
                out.append(j["reply"])
    return out


C_STRING = r'"((?:[^"\\\n]|\\.)*)"'
RAW_STRING = r'R"([^(\s]*)\((.*?)\)\1"'


def unescape(s):
    return bytes(s, "utf-8").decode("unicode_escape").encode("latin-1").decode("utf-8", "replace")


def literals(files, calls):
    """First string argument (plain or raw, adjacent literals joined) of each call in `files`."""
    out = []
    call = r"\b(?:" + "|".join(calls) + r")\(\s*"
    for path in files:
        text = open(rel(path), encoding="utf-8").read()
        for m in re.finditer(call, text):
            rest = text[m.end():]
            parts = []
            while True:
                raw = re.match(r"\s*" + RAW_STRING, rest, re.S)
                plain = re.match(r"\s*" + C_STRING, rest)
                if raw:
                    parts.append(raw.group(2))
                    rest = rest[raw.end():]
                elif plain:
                    parts.append(unescape(plain.group(1)))
                    rest = rest[plain.end():]
                else:
                    break
            if parts:
                out.append("".join(parts))
    return out


def raw_literals(files, must_contain):
    out = []
    for path in files:
        text = open(rel(path), encoding="utf-8").read()
        for m in re.finditer(RAW_STRING, text, re.S):
            if must_contain in m.group(2):
                out.append(m.group(2))
    return out


def write(target, seeds, dictionary=None):
    d = os.path.join(OUT, target)
    # regression-* seeds are the reproducers of fixed findings (docs/fuzzing.md): kept.
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(d):
        if not f.startswith("regression-"):
            os.remove(os.path.join(d, f))
    seen = set()
    kept = 0
    for seed in seeds:
        data = seed if isinstance(seed, bytes) else seed.encode("utf-8")
        data = data[:MAX_SEED]
        name = hashlib.sha1(data).hexdigest()
        if not data or name in seen:
            continue
        seen.add(name)
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)
        kept += 1
        if kept == MAX_SEEDS:
            break
    size = sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d))
    print(f"{target}: {kept} seeds (and {len(os.listdir(d)) - kept} regression), {size} bytes")


def shortest(items, n):
    return sorted(set(items), key=lambda s: (len(s), s))[:n]


def spread(items, n):
    """n items across the size range (small ones first), for variety."""
    items = sorted(set(items), key=lambda s: (len(s), s))
    if len(items) <= n:
        return items
    step = len(items) / n
    return [items[int(i * step)] for i in range(n)]


def main():
    # Instruction-graph replies: planner replies and the graph tests' literals.
    graph = spread(fixture_replies("planner"), 12)
    graph += shortest(literals(["tests/graph/graph_json_test.cc"],
                               ["ParseGraphReply", "ParseGraphJson"]), 12)
    write("graph_reply", graph)

    # Constraints: the parser's and the reply reader's test literals, constraint replies.
    cons = shortest(literals(["tests/constraints/parser_test.cc", "tests/constraints/reply_test.cc",
                              "tests/constraints/evaluator_test.cc"],
                             ["ParseConstraint", "ParseConstraintReply", "ParseTerm", "Parse"]), 16)
    cons += spread(fixture_replies("constraints"), 8)
    write("constraint", cons)

    # LLM³ action lists: llm3 replies and the baseline tests' literals.
    acts = shortest(literals(["tests/agents/baseline_roles_test.cc"],
                             ["ParseActionList", "ParseActionListReply"]), 12)
    acts += spread(fixture_replies("llm3"), 12)
    write("action_list", acts)

    # Scenes: the scene files of tests/data, bench/ and the twin oracle.
    scenes = [open(p, encoding="utf-8").read() for p in sorted(
        glob.glob(rel("tests/data/**/*.scene.json"), recursive=True) +
        glob.glob(rel("bench/**/*.scene.json"), recursive=True) +
        glob.glob(rel("tests/data/twin_oracle/scenes/*.json")))]
    scenes += raw_literals(["tests/domains/blocks_scene_test.cc"], '"objects"')
    write("scene_json", spread(scenes, 16))

    # Task files: the examples and the tests' task files.
    tasks = [open(p, encoding="utf-8").read() for p in sorted(
        glob.glob(rel("examples/tasks/*.toml")) + glob.glob(rel("tests/data/**/*.toml"),
                                                            recursive=True))]
    tasks += raw_literals(["tests/methods/goal_test.cc", "tests/cli/cli_goals_test.cc"], "domain =")
    head = 'name = "t"\ndomain = "blocks"\ngoal = "Put the red block in the bowl"\n'
    obj = ('[[scene.objects]]\nname = "object_0"\ncategory = "block"\ncolor = "red"\n'
           'position = [0.0, -0.5, 0.02]\n')
    tasks += [  # the shapes of tests/methods/goal_test.cc's malformed cases, well formed
        head + 'predicates = ["On(object_0, object_1)"]\n[budget]\nsamples = 50\n' + obj +
        '[[scene.objects]]\nname = "object_1"\ncategory = "bowl"\ncolor = "blue"\n'
        'position = [0.2, -0.5, 0.0]\nyaw = 0.5\n',
        head + '[scene.generate]\nbowls = ["green"]\nblocks = ["red", "red", "blue"]\n'
        'stacks = [2]\nspacing = 0.1\n',
        'name = "t"\ndomain = "drawing"\ngoal = "Draw a star"\n[[scene.obstacles]]\n'
        'name = "obstacle_0"\nx = 40.0\ny = 50.0\nradius = 5.0\ncolor = "red"\n',
        head + '[scene]\nfile = "nope.json"\n',
    ]
    write("task_file", spread(tasks, 16))

    # Transcripts: the shortest lines of the shipped transcripts, pairs of them, test literals.
    lines = []
    for p in sorted(glob.glob(rel("data/transcripts/**/*.jsonl"), recursive=True)):
        lines += [l for l in open(p, encoding="utf-8").read().splitlines() if l.strip()]
    lines = shortest(lines, 8)
    trans = lines + [lines[i] + "\n\n" + lines[i + 1] + "\n" for i in range(0, len(lines) - 1, 2)]
    trans += raw_literals(["tests/llm/transcript_test.cc"],
                          '"request"')
    write("transcript", trans)

    # Exchange responses: first byte odd = NNNN.response.md, even = NNNN.error.md.
    replies = shortest(fixture_replies("codegen"), 4) + shortest(fixture_replies("planner"), 4)
    exch = [b"\x01" + r.encode() for r in replies]
    exch += [b"\x01answer to 1\n", b"\x01yes\r\n", b"\x00rate limited\n", b"\x01", b"\x01\n\n"]
    write("exchange_response", exch)

    # Worker ground answers, in the layout of src/program/worker/flat_batch.h; the first byte is
    # the number of calls asked for.
    def s(b):
        b = b.encode() if isinstance(b, str) else b
        return struct.pack("<I", len(b)) + b

    def number(v):
        return b"\x00" + struct.pack("<d", v)

    def string(v):
        return b"\x01" + s(v)

    def pose(*v):
        return b"\x02" + struct.pack("<6d", *v)

    def plan(*actions):
        out = b"\x00" + struct.pack("<I", len(actions))
        for name, params in actions:
            out += s(name) + struct.pack("<I", len(params)) + b"".join(params)
        return out

    def error(kind, message, traceback, line, printed):
        return b"\x01" + s(kind) + s(message) + s(traceback) + struct.pack("<i", line) + s(printed)

    def response(*answers):
        return struct.pack("<II", 0x52474649, len(answers)) + b"".join(answers)

    pick = ("pick", [pose(0.1, -0.4, 0.02, 0, 0, 0)])
    place = ("place", [number(0.1), number(-0.5), number(0.05)])
    frame = ("move", [string("object_3"), number(1.5)])
    err = error("runtime", "ZeroDivisionError: division by zero",
                "Traceback (most recent call last):\n  File \"program\", line 4\n", 4, "x=1\n")
    worker = [
        bytes([1]) + response(plan(pick, place)),
        bytes([2]) + response(plan(pick), err),
        bytes([3]) + response(plan(), plan(frame), error("timeout", "", "", 0, "")),
        bytes([1]) + response(error("invalid", "gen_plan returned a dict", "", -1, "")),
        bytes([0]) + response(),
        bytes([1]) + response(plan(pick)) + b"\x00",
        # JSON reply lines (src/program/worker/worker_main.cc writes them)
        b'{"id": 1, "ok": true, "stdout": "", "domain": [{"kind": "continuous", "min": -0.1, '
        b'"max": 0.1, "name": "x"}, {"kind": "discrete", "values": [1, "a"], "name": "d"}, '
        b'{"kind": "grasp", "object": "object_1", "name": "g"}]}',
        b'{"id": 2, "ok": false, "error": {"kind": "exception", "message": "ValueError: x", '
        b'"traceback": "Traceback...", "line": 3}, "stdout": "hi\\n"}',
        b'{"id": 3, "ok": true, "bytes": 9, "busy_ns": 1200}',
        b'{"id": 0, "ok": false, "error": {"kind": "internal", "message": "bad request"}}',
    ]
    write("worker_protocol", worker)


def source_words(files):
    out = set()
    for f in files:
        out |= set(re.findall(r'"([A-Za-z_]{2,})"', open(rel(f), encoding="utf-8").read()))
    return sorted(out)


def write_dict(target, comment, tokens):
    """libFuzzer's dictionary format: one quoted token a line, non-ASCII bytes as \\xAB."""
    def esc(t):
        out = ""
        for b in t.encode("utf-8"):
            if b in (0x5C, 0x22):
                out += "\\" + chr(b)
            elif 32 <= b < 127:
                out += chr(b)
            else:
                out += "\\x%02X" % b
        return '"' + out + '"'
    os.makedirs(rel("fuzz", "dict"), exist_ok=True)
    with open(rel("fuzz", "dict", target + ".dict"), "w", encoding="ascii") as f:
        f.write(f"# {comment} (written by fuzz/make_seeds.py)\n")
        seen = set()
        for t in tokens:
            if t not in seen:
                seen.add(t)
                f.write(esc(t) + "\n")


def dictionaries():
    brackets = ["[", "]", "(", ")", "{", "}", ",", ":", ";", '"', "\n"]
    numbers = ["0", "-1", "0.04", "1e308", "-1e308", "nan", "inf", "2147483648"]
    write_dict("constraint", "constraint notation and the reply reader",
               source_words(["src/constraints/vocabulary.cc", "src/constraints/constraint_reply.cc"])
               + ["\u2227", "\u2228", "\u2208", "\u2209", "\u2264", "\u2265", "\u2260", "\u00ac",
                  "\u03b4", "&&", "||", " and ", " or ", " in ", "not in", "<=", ">=", "!=", "=",
                  "<", ">", r"\in", r"\wedge", r"\leq", r"\geq", "?", "*", "/", "+", "-",
                  '{"SymbolicConstraint": "', '", "Explanation": "', '"}', "```json\n", "\n```",
                  "Symbolic constraint: ", "Constraint: "] + brackets + numbers)
    write_dict("graph_reply", "instruction-graph JSON and its reply framing",
               source_words(["src/graph/node_type.cc", "src/graph/graph_json.cc",
                             "src/graph/graph_builder.cc"])
               + ['{"nodes": [', '{"id": "n1", ', '"type": "', '"inputs": [', '"output": ',
                  "```json\n", "\n```", "null", "true"] + brackets + numbers)
    write_dict("action_list", "LLM3 action lists",
               ["gen_plan", " = ", "Action(", "RavenPose(", "RavenGrasp(", '"pick"', '"place"',
                "x=", "y=", "z=", "roll=", "pitch=", "yaw=", "name=", "params=", "pi", "math.pi",
                "np.pi", "```python\n", "\n```", "# ", "*", "/", "+", "-", "'"]
               + brackets + numbers)
    write_dict("scene_json", "scene JSON",
               source_words(["src/domains/scene_json.cc", "src/domains/scene_validation.cc",
                             "src/domains/blocks/colors.cc"])
               + ['{"objects": [', '"pose": [', '"rgba": [', "true", "false", "null", "-0.5",
                  "0.02"] + brackets + numbers)
    write_dict("task_file", "TOML task files",
               source_words(["src/methods/task_file.cc", "src/domains/blocks/colors.cc"])
               + ["[scene]", "[[scene.objects]]", "[scene.generate]", "[[scene.obstacles]]",
                  "[budget]", "[twin]", " = ", '"""', "'''", "true", "false",
                  "1979-05-27T07:32:00Z", "0x7f", "1_000",
                  # paths a task file may name for its scene or plan
                  "/dev/zero", "/", ".", "..", "/proc/self/fd/0"] + brackets + numbers)
    write_dict("transcript", "transcript JSON lines",
               source_words(["src/llm/chat.cc", "src/llm/message.cc", "src/llm/transcript.cc"])
               + ['{"request": {', '"response": {', '"messages": [', '"role": "user"',
                  '"content": ', '"options": {', "null", "true", "\\u0000", "\\ud800"]
               + brackets + numbers)


if __name__ == "__main__":
    main()
    dictionaries()
