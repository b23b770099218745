#!/usr/bin/python3
"""Regenerates the generated parts of docs/plugins.md from the code, so the
reference cannot drift from it:

  - each component's parameter table, from `gouge describe --json` (the
    parameter declarations: name, type, unit, default, bounds, doc);
  - each engine's contract, from the same;
  - the table of which scene uses which component, from `gouge check --json`
    on every scene in scenes/ and docs/examples/.

A generated part sits between two markers,

    <!-- generated (scripts/gen_docs.py): params newton -->
    ...
    <!-- end generated -->

(kinds: `params NAME`, `contract NAME`, `series NAME`, `inventory`); the prose around them
is written by hand. Usage:

    /usr/bin/python3 scripts/gen_docs.py [--gouge build/bin/gouge]          # rewrite the doc
    /usr/bin/python3 scripts/gen_docs.py --check [--gouge build/bin/gouge]  # CI: fail if it is stale
"""
import difflib
import glob
import json
import os
import re
import subprocess
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
doc_path = os.path.join(root, "docs", "plugins.md")
args = sys.argv[1:]
check = "--check" in args
gouge = args[args.index("--gouge") + 1] if "--gouge" in args else os.path.join(root, "build", "bin", "gouge")
BLOCK = re.compile(r"(<!-- generated \(scripts/gen_docs\.py\): ([a-z]+)(?: ([a-z_0-9]+))? -->\n)(.*?)(<!-- end generated -->)",
                   re.S)


def run(*cmd):
    r = subprocess.run([gouge, *cmd], cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"gen_docs: `gouge {' '.join(cmd)}` failed:\n{r.stderr}")
    return json.loads(r.stdout)


described = run("describe", "--json")
components = {c["name"]: c for c in described["builtin"]}
for p in described["plugins"]:
    for c in p["components"]:
        components[c["name"]] = c


def cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def bounds(b, name):
    # "0 <= damping <= 1" -> "0 ≤ v ≤ 1"
    return b.replace(name, "v").replace("<=", "≤").replace(">=", "≥") if b else ""


def param_rows(params, prefix=""):
    rows = []
    for d in params:
        name = prefix + d["name"]
        if d["type"] == "enum":
            kind = " or ".join(f"`{c}`" for c in d["choices"])
        else:
            kind = d["type"] + (f", {d['unit']}" if d["unit"] else "")
        if d["default"] is not None:
            default = f"`{d['default']}`" if d["default"] != "" else '`""`'
        else:
            default = "optional" if d["optional"] else "**required**"
        doc = d["doc"] + (" (may change in a branch, `run --from`)" if d["branchable"] else "")
        doc += " (a speed setting, the same bits: may change on resume)" if d.get("speed_only") else ""
        rows.append(f"| `{name}` | {cell(kind)} | {default} | {bounds(d['bounds'], d['name'])} | {cell(doc)} |")
        if d.get("sub"):
            sub_prefix = name + ("[]." if d["type"] == "list of sections" else ".")
            rows += param_rows(d["sub"], sub_prefix)
    return rows


def params_block(name):
    c = components[name]
    if not c["params"]:
        return "No parameters besides `type` and `label`.\n"
    lines = ["| parameter | type, unit | default | bounds | meaning |", "|---|---|---|---|---|"] + param_rows(c["params"])
    if c.get("example"):
        lines += ["", f"Example: `{{type: {name}, {c['example'][1:]}`"]
    return "\n".join(lines) + "\n"


def contract_block(name):
    c = components[name]
    if c["contract"] is None:
        return f"Contract: not shown ({c.get('contract_note', 'not an engine')}).\n"
    groups = {}
    for u in c["contract"]:
        groups.setdefault(u["access"], []).append(f"`{u['resource']}`")
    parts = [f"{access} {', '.join(res)}" for access, res in groups.items()]
    how = c.get("contract_from", "defaults")
    how = "with the example above" if how == "example" else ("with its defaults" if how == "defaults" else how)
    return f"Contract ({how}): " + "; ".join(parts) + ".\n"


_checked = None


def checked_scenes():
    """{scene path: `gouge check --json` of it} for every scene that loads on its own."""
    global _checked
    if _checked is None:
        _checked = {}
        scenes = sorted(glob.glob(os.path.join(root, "scenes", "**", "*.yaml"), recursive=True))
        scenes += sorted(glob.glob(os.path.join(root, "docs", "examples", "*", "scene.yaml")))
        for path in scenes:
            rel = os.path.relpath(path, root)
            r = subprocess.run([gouge, "check", rel, "--json"], cwd=root, capture_output=True, text=True)
            if r.returncode == 0:
                _checked[rel] = json.loads(r.stdout)
    return _checked


def series_block(name):
    """The series a measurement produces, as a scene in scenes/ that uses it
    makes them (their names may depend on its parameters: a prefix, the
    number of bins)."""
    for rel, s in checked_scenes().items():
        for m in s["measurements"]:
            if m["type"] == name:
                rows = [f"| `{x['name']}` | {x['unit'] or ''} | {cell(x['doc'])} |" for x in m["series"]]
                return "\n".join([f"Series (as {rel} makes them):", "", "| series | unit | meaning |", "|---|---|---|"]
                                 + rows) + "\n"
    return "Series: no scene in scenes/ uses it; `gouge check` on a scene that does lists them.\n"


def inventory_block():
    used = {}
    rows = []
    # Scenes that do not load on their own (the examples without their
    # out-of-tree plugin built) are left out.
    for rel, s in checked_scenes().items():
        kinds = {"generators": "particles", "engines": "engines", "measurements": "measurements", "writers": "writers"}
        row = {}
        for key in kinds:
            names = []
            for item in s[key]:
                names.append(f"`{item['type']}`" + (f" ({item['label']})" if item["label"] != item["type"] else ""))
                used.setdefault(item["type"], []).append(rel)
            row[key] = ", ".join(dict.fromkeys(names)) or "none"
        rows.append(f"| {rel} | {row['generators']} | {row['engines']} | {row['measurements']} | {row['writers']} |")
    lines = ["| scene | particles | engines (in step order) | measurements | writers |", "|---|---|---|---|---|"] + rows
    lines += ["", "| component | kind | plugin | used by (scenes) |", "|---|---|---|---|"]
    for name, c in sorted(components.items(), key=lambda kv: (kv[1]["plugin"], kv[0])):
        users = sorted(set(used.get(name, [])))
        lines.append(f"| `{name}` | {c['kind']} | {c['plugin'] or '(core)'} | "
                     f"{len(users)} scene{'s' if len(users) != 1 else ''}" + (f": {', '.join(users[:3])}" + (", …" if len(users) > 3 else "")
                                                                              if users else " (none in scenes/)") + " |")
    return "\n".join(lines) + "\n"


def generate(kind, name):
    if kind == "params":
        return params_block(name)
    if kind == "contract":
        return contract_block(name)
    if kind == "inventory":
        return inventory_block()
    if kind == "series":
        return series_block(name)
    sys.exit(f"gen_docs: unknown generated part '{kind}'")


old = open(doc_path).read()
missing = [m.group(3) for m in BLOCK.finditer(old) if m.group(3) and m.group(3) not in components]
if missing:
    sys.exit(f"gen_docs: {doc_path} names components that no plugin provides: {', '.join(missing)}")
new = BLOCK.sub(lambda m: m.group(1) + generate(m.group(2), m.group(3)) + m.group(5), old)
undocumented = sorted(n for n in components if f"params {n} -->" not in new)
if check:
    problems = []
    if new != old:
        diff = "".join(difflib.unified_diff(old.splitlines(True), new.splitlines(True), "docs/plugins.md", "generated", n=1))
        problems.append("docs/plugins.md is out of date with the code:\n" + diff[:6000])
    if undocumented:
        problems.append("components without a parameter table in docs/plugins.md: " + ", ".join(undocumented))
    if problems:
        sys.exit("gen_docs --check: " + "\n".join(problems) + "\nrun: /usr/bin/python3 scripts/gen_docs.py")
    print(f"gen_docs --check: docs/plugins.md is current ({len(BLOCK.findall(new))} generated parts)")
else:
    if new != old:
        open(doc_path, "w").write(new)
    print(f"gen_docs: {len(BLOCK.findall(new))} generated parts written to docs/plugins.md"
          + (f"; no parameter table for: {', '.join(undocumented)}" if undocumented else ""))
