#!/usr/bin/env python3
"""Fails when README.md or a docs/ page names a repository file that does not
exist (a file moved or renamed, the page left behind).

    scripts/check_doc_paths.py [FILE.md ...]

What counts as a name of a file, in the text (code blocks included):
- a relative link target, [text](path), from the page's folder;
- a path that starts with a top-level folder of the repository
  (`libhamilton/...`, `models/...`, `scripts/...`, ...), from the root; one
  under build/ or an install prefix (`build/apps/...`, `lib/cmake/...`) is
  not one: the folder must start the path;
- an include path of the installed headers (`hamilton/simulation.hpp`,
  `model/load_model.hpp`, `schemes/...`), from the include folders.
A name may be a glob (`joints/*_joint.hpp`, `study_*.cpp`), brace list
(`{a,b}.cpp`) or `x.hpp/.cpp` (both files): one match is enough. Names with a
placeholder (`<model>`, `S1..S4`) are passed over; EXAMPLES lists the names
the pages use as examples on purpose. Prints one line a missing name
(page:line: name) and exits 1 if there was one.
"""
import glob
import os
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Folders `#include "hamilton/x.hpp"`-style names are found below.
INCLUDE_ROOTS = ["libhamilton/include", "libhamilton", "."]
INCLUDE_PREFIXES = ("hamilton/", "model/", "schemes/")
# Names that stand for a user's file, not one of the repository's.
EXAMPLES = {
    "models/bad.yaml": "docs/model-format.md: the error messages of a bad model file",
    "models/missing.yaml": "docs/model-format.md: the message for a file that is not there",
    "joints/my_joint.hpp": "docs/architecture.md: how to add a joint",
    "joints/my_joint.cpp": "docs/architecture.md: how to add a joint",
}
LINK = re.compile(r"\]\(([^)\s]+)\)")
NAME_CHARS = r"[A-Za-z0-9_./*{},<>+-]"


def top_folders():
    return sorted(p.name for p in ROOT.iterdir()
                  if p.is_dir() and p.name not in {".git", "build"} and not p.name.startswith("build"))


def candidates(name):
    """The paths `name` stands for: braces and `x.hpp/.cpp` spelled out."""
    m = re.search(r"\{([^{}]*)\}", name)
    if m:
        return [c for alt in m.group(1).split(",")
                for c in candidates(name[:m.start()] + alt + name[m.end():])]
    m = re.fullmatch(r"(.*)\.(\w+)/\.(\w+)", name)
    if m:
        return [f"{m.group(1)}.{m.group(2)}", f"{m.group(1)}.{m.group(3)}"]
    return [name]


def exists(path, base):
    pattern = str(base / path)
    return bool(glob.glob(pattern)) if any(c in path for c in "*?[") else (base / path).exists()


def is_placeholder(name):
    return "<" in name or ">" in name or re.search(r"[^./]\.\.[^/]", name) is not None


def clean(name):
    return name.rstrip(".,;:)")


def names_in(page, folders):
    """(line, name, bases) of every file name the page gives."""
    repo_path = re.compile(r"(?<![\w/.~$-])(?:" + "|".join(re.escape(f) for f in folders) +
                           r")/" + NAME_CHARS + "*")
    include_path = re.compile(r"(?<![\w/.~$-])(?:" + "|".join(INCLUDE_PREFIXES) + r")" +
                              NAME_CHARS + r"*\.(?:hpp|h)\b")
    text = page.read_text(encoding="utf-8")
    for number, line in enumerate(text.splitlines(), 1):
        for m in LINK.finditer(line):
            target = m.group(1).split("#")[0]
            if target and not re.match(r"[a-z]+:", target):
                yield number, target, [page.parent]
        for m in repo_path.finditer(line):
            yield number, clean(m.group(0)), [ROOT]
        for m in include_path.finditer(line):
            yield number, clean(m.group(0)), [ROOT / r for r in INCLUDE_ROOTS]


def main(argv):
    pages = [pathlib.Path(a).resolve() for a in argv] or \
        [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))
    folders = top_folders()
    missing = 0
    for page in pages:
        for number, name, bases in names_in(page, folders):
            if is_placeholder(name):
                continue
            for path in candidates(name):
                if path.rstrip("/") in EXAMPLES:
                    continue
                if not any(exists(path, base) for base in bases):
                    print(f"{os.path.relpath(page, ROOT)}:{number}: {path}: no such file in the "
                          "repository")
                    missing += 1
    if missing:
        print(f"{missing} name(s) of missing files; move the page along with the file, or, "
              "for a name that is an example on purpose, add it to EXAMPLES in "
              f"{pathlib.Path(__file__).relative_to(ROOT)}")
        return 1
    print(f"doc paths: every file named in {len(pages)} page(s) exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
