#!/usr/bin/python3
"""Writes docs/scenario-reference.md from `testbed schema`, so the reference cannot drift.

One table per top-level section: every key path, its type, its unit (the schema's x-unit, else
the key name's suffix), its default, its range or choices, and the schema's description where it
has one beyond the unit. List items are `[]` in the path; a key that takes either a map or a
plain value (a program step) lists the map's keys and says what else it takes.
Usage: scenario_reference.py TESTBED_BINARY [OUTPUT_MD] [--check]
  OUTPUT_MD defaults to docs/scenario-reference.md beside this script's repository.
  --check: exit 1 if OUTPUT_MD differs from what the schema gives now (nothing written).
"""
import json
import os
import subprocess
import sys

# Units from a key name's suffix, for keys whose schema entry has no x-unit.
SUFFIX_UNITS = [("_N_s_m", "N s/m"), ("_N_m", "N/m"), ("_m_s2", "m/s^2"), ("_m_s", "m/s"),
                ("_rad_s", "rad/s"), ("_1_s", "1/s"), ("_N2", "N^2"), ("_mm2", "mm^2"), ("_hz", "Hz"),
                ("_Hz", "Hz"), ("_rad", "rad"), ("_deg", "deg"), ("_mm", "mm"), ("_px", "px"),
                ("_kg", "kg"), ("_ms", "ms"), ("_percent", "%"), ("_N", "N"), ("_m", "m"),
                ("_s", "s")]


def unit_of(name, node):
    if "x-unit" in node:
        return node["x-unit"]
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return ""


def value(v):
    return "`" + json.dumps(v, ensure_ascii=False) + "`"


def type_of(node):
    t = node.get("type")
    if isinstance(t, list):
        return " or ".join(t)
    if t == "array":
        items = node.get("items", {})
        inner = type_of(items) if isinstance(items, dict) and items else "any"
        n = ""
        if "minItems" in node and node.get("minItems") == node.get("maxItems"):
            n = f" [{node['minItems']}]"
        elif "minItems" in node or "maxItems" in node:
            n = f" [{node.get('minItems', 0)}..{node.get('maxItems', '')}]"
        return f"list of {inner}{n}"
    return t or ""


def range_of(node):
    if "enum" in node:
        return ", ".join(value(v) for v in node["enum"])
    lo = node.get("minimum", node.get("exclusiveMinimum"))
    hi = node.get("maximum", node.get("exclusiveMaximum"))
    if lo is None and hi is None:
        items = node.get("items")
        return range_of(items) if isinstance(items, dict) and node.get("type") == "array" else ""
    if hi is None:
        return (">" if "exclusiveMinimum" in node else ">=") + " " + format_number(lo)
    if lo is None:
        return ("<" if "exclusiveMaximum" in node else "<=") + " " + format_number(hi)
    left = "(" if "exclusiveMinimum" in node else "["
    right = ")" if "exclusiveMaximum" in node else "]"
    return f"{left}{'' if lo is None else format_number(lo)}, {'' if hi is None else format_number(hi)}{right}"


def format_number(x):
    return f"{x:g}" if isinstance(x, float) else str(x)


def description_of(node):
    d = node.get("description", "")
    return "" if d.startswith("unit:") else d


def rows(node, path, name, out):
    """Appends (path, type, unit, default, range, description) for node and its keys."""
    if "anyOf" in node:
        maps = [a for a in node["anyOf"] if a.get("type") == "object" and "properties" in a]
        others = [a for a in node["anyOf"] if a not in maps]
        also = ", ".join(describe_alternative(a) for a in others)
        out.append((path, "map" + (" or " + also if also else ""), "", value(node["default"]) if "default" in node else "",
                    "", description_of(node)))
        for m in maps:
            for key in sorted(m["properties"]):
                rows(m["properties"][key], f"{path}.{key}", key, out)
        return
    t = node.get("type")
    if t == "object" and "properties" in node:
        if path:
            out.append((path, "map", "", "", "", description_of(node)))
        for key in sorted(node["properties"]):
            rows(node["properties"][key], f"{path}.{key}" if path else key, key, out)
        return
    items = node.get("items")
    if t == "array" and isinstance(items, dict) and ("anyOf" in items or items.get("type") == "object"):
        out.append((path, "list", "", value(node["default"]) if "default" in node else "", "",
                    description_of(node)))
        rows(items, path + "[]", name, out)
        return
    out.append((path, type_of(node), unit_of(name, node),
                value(node["default"]) if "default" in node else "", range_of(node), description_of(node)))


def describe_alternative(a):
    if a.get("type") == "null":
        return "the key alone"
    if "enum" in a:
        return "one of " + ", ".join(value(v) for v in a["enum"])
    return type_of(a)


def render(schema):
    top = schema["properties"]
    lines = ["# Scenario reference", "",
             "Every key a scenario file may hold, with its type, unit, default and allowed values. Generated",
             "by `tools/scenario_reference.py` from `testbed schema` (the same `visit()` lists the reader",
             "uses); `Docs.ScenarioReferenceIsTheSchemasOutput` fails when this file differs from what the",
             "schema gives now: run `python3 tools/scenario_reference.py build/testbed` after changing a key.",
             "What a scenario is and how it is checked: [scenarios.md](scenarios.md).", "",
             schema.get("description", ""), "",
             "Ranges are inclusive `[lo, hi]` unless written `(`. A `[]` in a path is each item of a list.", ""]
    simple = [k for k in sorted(top) if top[k].get("type") != "object" or "properties" not in top[k]]
    sections = [k for k in sorted(top) if k not in simple]
    header = ["| key | type | unit | default | range or choices | description |",
              "| --- | --- | --- | --- | --- | --- |"]

    def table(entries):
        out = list(header)
        for path, t, unit, default, rng, desc in entries:
            out.append(f"| `{path}` | {t} | {unit} | {default} | {rng} | {desc} |".replace("  ", " "))
        return out

    lines += ["## Top-level keys", ""]
    entries = []
    for k in simple:
        rows(top[k], k, k, entries)
    lines += table(entries) + [""]
    for k in sections:
        entries = []
        rows(top[k], k, k, entries)
        lines += [f"## `{k}`", ""] + table(entries[0:]) + [""]
    return "\n".join(lines).rstrip() + "\n"


def main(argv):
    args = [a for a in argv[1:] if a != "--check"]
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    out = args[1] if len(args) > 1 else os.path.normpath(os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "docs", "scenario-reference.md"))
    text = subprocess.run([args[0], "schema"], check=True, capture_output=True, text=True).stdout
    page = render(json.loads(text))
    if "--check" in argv:
        current = open(out, encoding="utf-8").read() if os.path.exists(out) else ""
        if current != page:
            print(f"scenario_reference: {out} is not what `testbed schema` gives now: run "
                  f"python3 tools/scenario_reference.py {args[0]}", file=sys.stderr)
            return 1
        print(f"scenario_reference: {out} is up to date ({page.count(chr(10) + '| `')} keys)")
        return 0
    with open(out, "w", encoding="utf-8") as f:
        f.write(page)
    print(f"scenario_reference: wrote {out} ({page.count(chr(10) + '| `')} keys)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
