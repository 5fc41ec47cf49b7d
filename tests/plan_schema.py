#!/usr/bin/env python3
"""Every plan.json is what docs/plan.schema.json says: the plans of each kind this test writes (every
method and objective, both engines, joined units, rigid groups, slender parts, plan.json on stdout),
then every plan.json the rest of the suite wrote in its scratch folder with this build (meson
runs this test last, alone), and the recorded plans of tests/expected. Directions and fractions are rounded to 1e-9.

Usage: plan_schema.py SCHEMA BLOCKPLAN SOURCE_ROOT SCRATCH"""
import json
import pathlib
import subprocess
import sys

import jsonschema

schema_file, blockplan, root, scratch = (pathlib.Path(a) for a in sys.argv[1:5])
validator = jsonschema.Draft202012Validator(json.loads(schema_file.read_text()))
failures = []


def check(plan, where):
    errors = sorted(validator.iter_errors(plan), key=lambda e: list(e.path))
    for e in errors[:3]:
        failures.append(f"{where}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message[:200]}")
    # rounded to what the data supports: directions and fractions to 1e-9
    for step in plan.get("steps", []):
        for x in step["direction"] + step["gravity"]:
            if abs(x * 1e9 - round(x * 1e9)) > 1e-3:
                failures.append(f"{where}: step {step['index']}: {x} is not rounded to 1e-9")
    return not errors


def plan(name, args, assembly):
    out = scratch / "plan_schema" / f"{name}.plan.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    command = [str(blockplan), "plan", str(root / assembly), "-q", "-o", "-" if name == "stdout" else str(out)] + args
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        failures.append(f"{' '.join(command)}: exit {run.returncode}: {run.stderr.strip()[-300:]}")
        return
    text = run.stdout if name == "stdout" else out.read_text()
    check(json.loads(text), name)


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
for name, (args, assembly) in kinds.items():
    plan(name, args, assembly)

# the scratch folder's plans written by this build (older ones are a former build's leftovers)
built = blockplan.stat().st_mtime
written = [p for p in scratch.rglob("*.json") if p.stat().st_mtime >= built]
found = 0
for path in sorted(written + list((root / "tests" / "expected").rglob("*.json"))):
    try:
        data = json.loads(path.read_text(errors="replace"))
    except (json.JSONDecodeError, OSError):
        continue  # a bad-input fixture, or a file another test writes on purpose
    if isinstance(data, dict) and data.get("format") == "blockplan-plan/2":
        found += 1
        check(data, str(path))

for f in failures[:40]:
    print(f)
print(f"{len(kinds)} plans written here and {found} plan.json files found: {len(failures)} problems")
sys.exit(1 if failures else 0)
