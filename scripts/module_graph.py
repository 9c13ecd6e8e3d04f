#!/usr/bin/env python3
"""The import graph of a crate's modules and its cycles, with lines per module.

    python3 scripts/module_graph.py server/src

An edge a -> b means a file of module a names an item of module b (`crate::b::...`, `super::b`,
`use super::{...}`). Edges between a module and its own ancestor or descendant (a child using its
parent's shared items, a parent routing to its children) are not counted; every other reference is
reduced to the two sibling modules under the pair's lowest common ancestor, and cycles are the
strongly connected components of that graph with more than one module.
"""

import re
import sys
from collections import defaultdict
from pathlib import Path


def module_of(root: Path, f: Path) -> tuple:
    rel = f.relative_to(root).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return tuple(parts)


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return "\n".join(line.split("//")[0] for line in text.splitlines())


def references(text: str):
    """Module paths named in a file, as lists of segments with their anchor (crate or super)."""
    out = []
    for m in re.finditer(r"\b(crate|super)((?:::[A-Za-z_][A-Za-z0-9_]*)*)(::\{([^}]*)\})?", text):
        anchor, path, _, group = m.group(1), m.group(2), m.group(3), m.group(4)
        segs = [s for s in path.split("::") if s]
        if group is not None:
            names = [g.strip().split("::")[0] for g in group.split(",") if g.strip()]
            for n in names:
                out.append((anchor, segs + [n]))
            if not names:
                out.append((anchor, segs))
        else:
            out.append((anchor, segs))
    return out


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "server/src")
    files = sorted(root.rglob("*.rs"))
    modules = {module_of(root, f) for f in files}
    lines = defaultdict(int)
    edges = set()
    for f in files:
        me = module_of(root, f)
        text = f.read_text()
        lines[me] += len(text.splitlines())
        is_mod_file = f.stem in ("mod", "lib", "main")
        for anchor, segs in references(strip_comments(text)):
            if anchor == "crate":
                base = ()
            else:
                # `super` of a mod.rs file is its parent; of a plain file, its directory's module.
                base = me[:-1] if not is_mod_file or me else me
                while segs and segs[0] == "super":
                    base = base[:-1]
                    segs = segs[1:]
            target = base
            for s in segs:
                if base + (s,) in modules or target + (s,) in modules:
                    target = target + (s,)
                else:
                    break
            if target == me:
                continue
            # Reduce to siblings under the lowest common ancestor.
            k = 0
            while k < min(len(me), len(target)) and me[k] == target[k]:
                k += 1
            if k == len(me) or k == len(target):
                continue  # ancestor or descendant
            a, b = me[: k + 1], target[: k + 1]
            edges.add(("::".join(a), "::".join(b)))

    graph = defaultdict(set)
    for a, b in edges:
        graph[a].add(b)
    nodes = sorted({n for e in edges for n in e})
    index, low, stack, on, sccs = {}, {}, [], set(), []
    counter = [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                sccs.append(sorted(comp))

    for v in nodes:
        if v not in index:
            strong(v)

    print(f"# lines per module ({root})")
    for m in sorted(lines):
        print(f"{lines[m]:6d}  {'::'.join(m) or '(crate root)'}")
    print(f"{sum(lines.values()):6d}  total")
    print("\n# edges (sibling modules)")
    for a, b in sorted(edges):
        print(f"  {a} -> {b}")
    print(f"\n# cycles: {len(sccs)}")
    for c in sccs:
        inner = sorted((a, b) for a, b in edges if a in c and b in c)
        print("  " + " <-> ".join(c) + "   via " + ", ".join(f"{a}->{b}" for a, b in inner))


if __name__ == "__main__":
    main()
