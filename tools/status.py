#!/usr/bin/env python3
"""Regenerate the entry-point table of docs/STATUS.md from the sources.

For every GL 1.0-1.5 command of gl.xml it finds: the C entry point in crates/capi/src (exported
or not), the canonical `gl::Command` variants its body builds, whether the server's `cmd_*`
handlers for them are implemented (no `TODO(owner` marker), which C scene programs
(tests/scenes/*.c) call it, and how many Rust files with #[test]s exercise those commands.
Everything between the markers in docs/STATUS.md is replaced; the rest is hand-written."""
import os, re, sys, xml.etree.ElementTree as ET

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
xml_path = os.path.join(top, "..", "shared", "reference", "gl.xml")
if len(sys.argv) > 1:
    xml_path = sys.argv[1]
root = ET.parse(xml_path).getroot()

versions = ["1.0", "1.1", "1.2", "1.3", "1.4", "1.5"]
cmds = []
for feat in root.iter("feature"):
    if feat.get("api") == "gl" and feat.get("number") in versions:
        for req in feat.findall("require"):
            for c in req.findall("command"):
                cmds.append((feat.get("number"), c.get("name")))

def read_tree(d, exts):
    out = {}
    for dp, _, fs in os.walk(os.path.join(top, d)):
        if "/target" in dp:
            continue
        for f in fs:
            if f.endswith(exts):
                p = os.path.join(dp, f)
                out[p] = open(p, encoding="utf-8", errors="replace").read()
    return out

capi = read_tree("crates/capi/src", (".rs",))
server = read_tree("crates/gl/src", (".rs",))
scenes = read_tree("tests/scenes", (".c",))

def fn_body(name):
    pat = re.compile(r'fn ' + re.escape(name) + r'\s*[(<]')
    for p, s in capi.items():
        m = pat.search(s)
        if m:
            end = s.find("\n}\n", m.end())
            return p, s[m.end(): end if end > 0 else len(s)]
    return None, None

def body_of(name):
    """The entry point's source, followed one level into the helpers it calls (or the
    macro invocation that defines it)."""
    path, body = fn_body(name)
    if path is None:
        for p, s in capi.items():
            m = re.search(r'^\w+!\(\s*(\w+\s+)?' + re.escape(name) + r'\b', s, re.M)
            if m:
                end = s.find(");", m.end())
                return p, s[m.start(): end]
        return None, None
    if "Command::" not in body:
        for callee in set(re.findall(r'\b([a-z_][a-z0-9_]*)\s*\(', body)):
            _, b = fn_body(callee)
            if b:
                body += b
    return path, body

def snake(n):
    return re.sub(r'(?<!^)(?=[A-Z])', '_', n).lower().replace("1_d", "1d").replace("2_d", "2d").replace("3_d", "3d")

handler_src = {}
for p, s in server.items():
    for m in re.finditer(r'fn (cmd_\w+)\s*\(', s):
        end = s.find("\n    }\n", m.end())
        handler_src[m.group(1)] = s[m.end(): end if end > 0 else len(s)]

# Variants that dispatch.rs handles inline (without a cmd_* handler) count as implemented.
dispatch_src = server.get(os.path.join(top, "crates/gl/src/dispatch.rs"), "")
for m in re.finditer(r'Command::(\w+)\b[^=]*=>\s*\{?\s*([^\n]*)', dispatch_src):
    if "self.cmd_" not in m.group(2):
        handler_src.setdefault("cmd_" + snake(m.group(1)), m.group(2))

test_files = {p: s for p, s in {**server, **capi, **read_tree("crates", (".rs",))}.items() if "#[test]" in s}

rows = []
counts = {"exported": 0, "implemented": 0}
for ver, name in cmds:
    path, body = body_of(name)
    variants = sorted(set(re.findall(r'Command::(\w+)', body or "")))
    impl_ok = bool(variants) and all(
        ("cmd_" + snake(v)) in handler_src and "TODO(owner" not in handler_src["cmd_" + snake(v)] for v in variants)
    if path is None:
        state = "missing"
    elif impl_ok or (body is not None and not variants):
        state = "yes"
    else:
        state = "partial"
    if path:
        counts["exported"] += 1
    if state == "yes":
        counts["implemented"] += 1
    used = sorted(os.path.basename(p)[:-2] for p, s in scenes.items() if re.search(r'\b' + re.escape(name) + r'\s*\(', s))
    nt = sum(1 for p, s in test_files.items() if any(("Command::" + v) in s for v in variants) or re.search(r'\b' + re.escape(name) + r'\b', s))
    rows.append(f"| `{name}` | {ver} | {state} | {', '.join('`'+v+'`' for v in variants) or '(C ABI only)'} | {nt} | {', '.join(used[:6]) + (' …' if len(used) > 6 else '')} |")

table = [f"{counts['exported']} of {len(cmds)} GL 1.0–1.5 commands are exported; {counts['implemented']} reach a server handler "
         "that is implemented (`partial`: some canonical command still lacks its handler).", "",
         "| entry point | GL | implemented | canonical command(s) | Rust test files | C scenes |",
         "| --- | --- | --- | --- | --- | --- |"] + rows
status = os.path.join(top, "docs", "STATUS.md")
s = open(status).read()
a, b = "<!-- entry-points:begin -->", "<!-- entry-points:end -->"
i, j = s.index(a) + len(a), s.index(b)
s = s[:i] + "\n" + "\n".join(table) + "\n" + s[j:]
open(status, "w").write(s)
print(f"STATUS.md: {counts['exported']}/{len(cmds)} exported, {counts['implemented']} implemented")
