#!/usr/bin/env python3
"""Derives the layer graph of the libraries from their #include lines and
fails on an include that points up a layer (docs/architecture.md, "Layers").

    scripts/check_layers.py [--graph]

Layers, lowest first: core (libhamilton/include, libhamilton/src; the
embedding API's headers there count as api), registry
(the component registry and its YAML reading in libhamilton/model), bodies,
joints, effects, schemes and model (the loaders), api, apps. A file may
include its own layer and the ones below. --graph prints the edges found
between layers, with a count and an example.
"""
import argparse
import collections
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The embedding API's headers sit in the core's include folder but are
# compiled in libhamilton/api (docs/architecture.md): they are the api layer.
API_HEADERS = {"simulation", "reaction_forces", "input_load", "reaction_csv_writer",
               "joint_csv_writer", "observer_chain"}
REGISTRY = {"component_registry", "component_type", "field_readers", "magnitude_limits", "yaml_reader",
            "builtin_component_types"}
RANK = {"core": 0, "registry": 1, "bodies": 2, "joints": 3, "effects": 4, "schemes": 5,
        "model": 5, "api": 6, "apps": 7}
# Known upward edges, each with the reason it is still there (none today).
KNOWN = {}


def layer(path):
    p = path.as_posix()
    if p.startswith("libhamilton/include/") and pathlib.Path(p).stem in API_HEADERS:
        return "api"
    if p.startswith(("libhamilton/include/", "libhamilton/src/")):
        return "core"
    if p.startswith("libhamilton/model/"):
        return "registry" if pathlib.Path(p).stem in REGISTRY else "model"
    for top in ("bodies", "joints", "effects"):
        if p.startswith(top + "/"):
            return top
    if p.startswith("libhamilton/schemes/"):
        return "schemes"
    if p.startswith("libhamilton/api/"):
        return "api"
    if p.startswith("apps/"):
        return "apps"
    return None


def resolve(src, name):
    for base in (src.parent, ROOT, ROOT / "libhamilton", ROOT / "libhamilton/include"):
        candidate = (base / name).resolve()
        if candidate.is_file():
            return candidate.relative_to(ROOT)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graph", action="store_true")
    args = parser.parse_args()
    edges = collections.defaultdict(list)
    upward = []
    for src in sorted(ROOT.glob("**/*.[ch]pp")):
        rel = src.relative_to(ROOT)
        if rel.parts[0].startswith("build"):
            continue
        a = layer(rel)
        if a is None:
            continue
        for name in re.findall(r'^#include "([^"]+)"', src.read_text(errors="replace"), re.M):
            target = resolve(src, name)
            b = layer(target) if target else None
            if b is None or b == a:
                continue
            edges[(a, b)].append(f"{rel.as_posix()} -> {target.as_posix()}")
            if RANK[b] > RANK[a] or (RANK[b] == RANK[a] and a != b):
                if (rel.as_posix(), target.as_posix()) not in KNOWN:
                    upward.append(f"{rel.as_posix()} includes {target.as_posix()} ({a} -> {b})")
    if args.graph:
        for (a, b), where in sorted(edges.items(), key=lambda e: (RANK[e[0][0]], RANK[e[0][1]])):
            print(f"{a:9s} -> {b:9s} {len(where):4d}  e.g. {where[0]}")
    for (src, dst), why in KNOWN.items():
        print(f"known upward edge: {src} -> {dst}: {why}")
    for u in upward:
        print("upward include: " + u, file=sys.stderr)
    return 1 if upward else 0


if __name__ == "__main__":
    sys.exit(main())
