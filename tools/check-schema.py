#!/usr/bin/python3
"""`testbed schema` against a JSON Schema validator (Debian's python3-jsonschema).

Checks that the output is a valid JSON Schema (draft 2020-12), that the copy editors use
(scenarios/scenario.schema.json) is the binary's output, that it accepts every shipped scenario,
and that it rejects a scenario with an unknown key, a wrong type or a value out of range.
Usage: check-schema.py TESTBED_BINARY SOURCE_DIR
"""
import copy
import glob
import json
import os
import subprocess
import sys

import jsonschema
import yaml


def main() -> int:
    binary, source = sys.argv[1], sys.argv[2]
    text = subprocess.run([binary, "schema"], check=True, capture_output=True, text=True).stdout
    schema = json.loads(text)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = []

    with open(os.path.join(source, "scenarios", "scenario.schema.json")) as f:
        if f.read() != text:
            failures.append("scenarios/scenario.schema.json is not `testbed schema`'s output: "
                            "run build/testbed schema > scenarios/scenario.schema.json")

    shipped = sorted(glob.glob(os.path.join(source, "scenarios", "*.yaml")))
    if len(shipped) < 5:
        failures.append(f"only {len(shipped)} shipped scenarios found")
    for path in shipped:
        with open(path) as f:
            first = f.readline()
            f.seek(0)
            doc = yaml.safe_load(f)
        if first.strip() != "# yaml-language-server: $schema=scenario.schema.json":
            failures.append(f"{path}: first line does not name the schema")
        for error in validator.iter_errors(doc):
            failures.append(f"{path}: {error.json_path}: {error.message}")

    with open(os.path.join(source, "scenarios", "demo.yaml")) as f:
        demo = yaml.safe_load(f)
    bad_cases = {
        "unknown key control.ratehz": lambda d: d["control"].update(ratehz=5),
        "wrong type task.square.side_m": lambda d: d["task"]["square"].update(side_m="big"),
        "out of range control.rate_hz": lambda d: d["control"].update(rate_hz=5000),
        "not one of cell": lambda d: d.update(cell="ur10"),
        "wrong length tool.tip_offset_m": lambda d: d["tool"].update(tip_offset_m=[0, 0]),
    }
    for name, spoil in bad_cases.items():
        doc = copy.deepcopy(demo)
        spoil(doc)
        if validator.is_valid(doc):
            failures.append(f"the schema accepts a scenario with {name}")

    units = schema["properties"]["control"]["properties"]["rate_hz"].get("x-unit")
    if units != "Hz":
        failures.append(f"control.rate_hz has unit {units!r}, expected 'Hz'")

    for f in failures:
        print("FAIL:", f)
    print(f"schema: {len(shipped)} scenarios accepted, {len(bad_cases)} bad ones rejected"
          if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
