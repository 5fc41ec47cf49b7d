#!/usr/bin/env python3
"""Every plan.json is what docs/plan.schema.json says: the plans of each kind this test writes (every
method and objective, both engines, joined units, rigid groups, slender parts, plan.json on stdout),
then every plan.json the rest of the suite wrote in its scratch folder with this build (meson
runs this test last, alone), and the recorded plans of tests/expected. Directions and fractions are rounded to 1e-9.

Usage: plan_schema.py SCHEMA BLOCKPLAN SOURCE_ROOT SCRATCH"""
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

import jsonschema

schema_file, blockplan, root, scratch = (pathlib.Path(a) for a in sys.argv[1:5])
validator = jsonschema.Draft202012Validator(json.loads(schema_file.read_text()))
failures = []


def problems(plan, where):
    """What is wrong with `plan` (read from `where`): its schema errors (the first three) and the
    directions not rounded to what the data supports (1e-9)."""
    out = []
    errors = sorted(validator.iter_errors(plan), key=lambda e: list(e.path))
    for e in errors[:3]:
        out.append(f"{where}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message[:200]}")
    for step in plan.get("steps", []):
        for x in step["direction"] + step["gravity"]:
            if abs(x * 1e9 - round(x * 1e9)) > 1e-3:
                out.append(f"{where}: step {step['index']}: {x} is not rounded to 1e-9")
    return out


def plan(name, args, assembly):
    out = scratch / "plan_schema" / f"{name}.plan.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    command = [str(blockplan), "plan", str(root / assembly), "-q", "-o", "-" if name == "stdout" else str(out)] + args
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        return [f"{' '.join(command)}: exit {run.returncode}: {run.stderr.strip()[-300:]}"]
    text = run.stdout if name == "stdout" else out.read_text()
    return problems(json.loads(text), name)


def plan_file(path):
    """problems() of the file at `path`, or None where it is no plan.json."""
    try:
        data = json.loads(path.read_text(errors="replace"))
    except (json.JSONDecodeError, OSError):
        return None  # a bad-input fixture, or a file another test writes on purpose
    if not (isinstance(data, dict) and data.get("format") == "blockplan-plan/2"):
        return None
    return problems(data, str(path))


kinds = {
    "paper": ([], "data/module_box"),
    "exact": (["--engine", "exact"], "data/module_box"),
    "makespan": (["--objective", "makespan"], "data/motor_driver"),
    "exhaustive": (["--objective", "makespan", "--exhaustive"], "data/fixtures/table"),
    "strict": (["--paper-strict"], "data/module_box"),
    "morato": (["--method", "morato"], "data/module_box"),
    "belhadj": (["--method", "belhadj", "--digs", "none"], "data/module_box"),
    "joined": ([], "data/fixtures/sealed_box_on_plate"),
    "rigid": (["--rigid", "module a=a_*"], "data/module_box"),
    "slender": (["-r", "4"], "data/motor_driver"),
    "real_cad": (["--digs", "root"], "data/real-cad/pump"),
    "stdout": ([], "data/motor_driver"),
}
# on every core: this test runs alone, last (the 10,000-part plan alone takes 4 s to validate)
cores = os.cpu_count() or 1
with concurrent.futures.ThreadPoolExecutor(cores) as pool:
    for found_here in pool.map(lambda kind: plan(kind[0], *kind[1]), kinds.items()):
        failures += found_here

# the scratch folder's plans written by this build (older ones are a former build's leftovers)
built = blockplan.stat().st_mtime
written = [p for p in scratch.rglob("*.json") if p.stat().st_mtime >= built]
found = 0
with concurrent.futures.ProcessPoolExecutor(cores) as pool:
    paths = sorted(written + list((root / "tests" / "expected").rglob("*.json")))
    for result in pool.map(plan_file, paths, chunksize=4):
        if result is not None:
            found += 1
            failures += result

for f in failures[:40]:
    print(f)
print(f"{len(kinds)} plans written here and {found} plan.json files found: {len(failures)} problems")
sys.exit(1 if failures else 0)
