#!/usr/bin/env python3
"""Samples to the first feasible plan, guided vs rejection, on narrow-region families.

A deterministic sample count (no timing), so the dev build is enough:

    python3 bench/ccsp/guided_samples.py build/src/cli/instructflow [--budget 1000]
        [--families NAME,NAME]

Each family of bench/ccsp/guided/families.txt is solved with `instructflow solve --json` on its
seeds, once with `--sampler rejection`, once with `--sampler guided --constraint C` (the
family's hand-written fixture constraint) and once with `--sampler cem --constraint C`, on the family's scene file when it names one. A run without a feasible plan counts the whole
budget. Prints one Markdown row per family and the overall ratio.
"""
import json
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def seeds(spec):
    out = []
    for part in spec.split(","):
        lo, _, hi = part.partition("-")
        out.extend(range(int(lo), int(hi or lo) + 1))
    return out


def program_file(spec, tmp):
    """A family's program: a path, or "PATH with NAME=LO,HI ..." for PATH with the
    ContinuousSampler of each NAME widened (or narrowed) to [LO, HI], written to `tmp`."""
    path, _, overrides = spec.partition(" with ")
    if not overrides:
        return ROOT / path
    text = (ROOT / path).read_text()
    for o in overrides.split():
        name, _, bounds = o.partition("=")
        lo, hi = bounds.split(",")
        text, n = re.subn(r'"%s": ContinuousSampler\([^)]*\)' % re.escape(name),
                          f'"{name}": ContinuousSampler({lo}, {hi})', text)
        if n != 1:
            sys.exit(f"{path}: no single ContinuousSampler for {name}")
    out = pathlib.Path(tmp) / pathlib.Path(path).name
    out.write_text(text)
    return out


def solve(binary, task, seed, program, budget, sampler, constraint, scene):
    cmd = [binary, "solve", "--task", task, "--seed", str(seed), "--program", str(program),
           "--json", "--quiet", "--budget", str(budget), "--sampler", sampler]
    if scene:
        cmd += ["--scene", str(ROOT / scene)]
    if constraint:
        cmd += ["--constraint", constraint]
    run = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if run.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)} failed ({run.returncode}): {run.stderr.strip()}")
    j = json.loads(run.stdout)
    c = j["ccsp"]
    return {"samples": c["samples_used"], "feasible": c["feasible"],
            "goal": bool(j.get("execution", {}).get("goal_met", False)),
            "redraws": c.get("redraws", 0)}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    budget = int(sys.argv[sys.argv.index("--budget") + 1]) if "--budget" in sys.argv else 1000
    only = (set(sys.argv[sys.argv.index("--families") + 1].split(","))
            if "--families" in sys.argv else None)
    families = []
    for line in (ROOT / "bench/ccsp/guided/families.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            fields = [f.strip() for f in line.split("|")]
            if only is None or fields[0] in only:
                families.append(fields)
    print(f"budget {budget}; samples to the first feasible plan (budget when none)\n")
    print("| family | seeds | rejection samples | guided samples | ratio | cem samples | ratio "
          "| feasible (rej / guided / cem) | goal met (rej / guided / cem) | guided redraws |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    total_r = total_g = total_c = 0
    tmp = tempfile.mkdtemp(prefix="guided_samples_")
    for fields in families:
        name, task, program_spec, seed_spec, constraint = fields[:5]
        scene = fields[5] if len(fields) > 5 else ""
        program = program_file(program_spec, tmp)
        rs = [solve(binary, task, s, program, budget, "rejection", "", scene)
              for s in seeds(seed_spec)]
        gs = [solve(binary, task, s, program, budget, "guided", constraint, scene)
              for s in seeds(seed_spec)]
        cs = [solve(binary, task, s, program, budget, "cem", constraint, scene)
              for s in seeds(seed_spec)]
        sr = sum(r["samples"] for r in rs)
        sg = sum(g["samples"] for g in gs)
        sc = sum(c["samples"] for c in cs)
        total_r += sr
        total_g += sg
        total_c += sc
        print(f"| {name} | {seed_spec} | {sr} | {sg} | {sr / sg:.1f}× | {sc} | {sr / sc:.1f}× | "
              f"{sum(r['feasible'] for r in rs)} / {sum(g['feasible'] for g in gs)} / "
              f"{sum(c['feasible'] for c in cs)} | "
              f"{sum(r['goal'] for r in rs)} / {sum(g['goal'] for g in gs)} / "
              f"{sum(c['goal'] for c in cs)} | {sum(g['redraws'] for g in gs)} |")
    print(f"\nall families: rejection {total_r}, guided {total_g} ({total_r / total_g:.1f}× fewer), "
          f"cem {total_c} ({total_r / total_c:.1f}× fewer) samples")


if __name__ == "__main__":
    main()
