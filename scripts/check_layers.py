#!/usr/bin/python3
"""Checks the include graph of src/ against the layers that docs/architecture.md declares.

  /usr/bin/python3 scripts/check_layers.py

The layers are the numbered list between the markers `<!-- layers: begin -->` and
`<!-- layers: end -->` of docs/architecture.md, lowest first, one source folder each. A file of
src/FOLDER may include its own folder's headers and those of lower layers only. The folders the
list marks "physics" must not reach a TOML header (toml++) through any chain of includes: the
physics is read from the scenario, not from a file format. Exit status 0 when the graph keeps
both rules; 1 otherwise, listing every include that runs against them (the file, the line, the
included header, the two layers); 2 when the list or a folder of src/ is missing from it.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SRC = ROOT / "src"
DOC = ROOT / "docs" / "architecture.md"
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
LAYER = re.compile(r"^\d+\.\s+`([a-z_]+)`(.*)$")


def declared_layers():
    text = DOC.read_text()
    if "<!-- layers: begin -->" not in text or "<!-- layers: end -->" not in text:
        return None, None
    block = text.split("<!-- layers: begin -->", 1)[1].split("<!-- layers: end -->", 1)[0]
    order, physics = [], set()
    for line in block.splitlines():
        m = LAYER.match(line.strip())
        if m:
            order.append(m.group(1))
            if "(physics)" in m.group(2):
                physics.add(m.group(1))
    return order, physics


def includes(path):
    for number, line in enumerate(path.read_text().splitlines(), 1):
        m = INCLUDE.match(line)
        if m:
            yield number, m.group(1), m.group(2)


def main():
    order, physics = declared_layers()
    if not order:
        print(f"{DOC}: no layer list between <!-- layers: begin --> and <!-- layers: end -->", file=sys.stderr)
        return 2
    rank = {folder: k for k, folder in enumerate(order)}
    folders = sorted(p.name for p in SRC.iterdir() if p.is_dir())
    missing = [f for f in folders if f not in rank]
    if missing:
        print(f"{DOC}: the layer list does not place src/{', src/'.join(missing)}", file=sys.stderr)
        return 2
    files = sorted(p for p in SRC.rglob("*") if p.suffix in (".hpp", ".cpp"))
    graph, problems = {}, []
    for path in files:
        folder = path.relative_to(SRC).parts[0]
        graph[path] = []
        for number, kind, header in includes(path):
            if kind == "<":
                if header.startswith("toml++"):
                    graph[path].append("toml++")
                continue
            target = header.split("/", 1)[0]
            if target in rank and (SRC / header).exists():
                graph[path].append(SRC / header)
                if target != folder and rank[target] > rank[folder]:
                    problems.append(f"src/{path.relative_to(SRC)}:{number}: includes \"{header}\": layer "
                                    f"{rank[folder] + 1} ({folder}) may not include layer {rank[target] + 1} ({target})")
    # The physics folders reach no TOML header through any chain of includes: the chain from each
    # file to it, or None.
    reach = {}

    def chain_to_toml(node):
        if node == "toml++":
            return ["toml++"]
        if node not in reach:
            reach[node] = None  # on the current path: a cycle reaches nothing new
            for nxt in graph.get(node, []):
                rest = chain_to_toml(nxt)
                if rest:
                    reach[node] = [node] + rest
                    break
        return reach[node]

    for path in files:
        if path.relative_to(SRC).parts[0] in physics and (chain := chain_to_toml(path)):
            names = " -> ".join(str(p.relative_to(SRC)) if isinstance(p, pathlib.Path) else p for p in chain)
            problems.append(f"src/{path.relative_to(SRC)}: a physics file reaches a TOML header: {names}")
    if problems:
        print("\n".join(problems), file=sys.stderr)
        print(f"{len(problems)} include(s) against the layers of docs/architecture.md", file=sys.stderr)
        return 1
    print(f"{len(files)} files of src/ keep the {len(order)} layers of docs/architecture.md "
          f"(no physics file reaches toml++)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
