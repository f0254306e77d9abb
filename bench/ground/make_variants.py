#!/usr/bin/env python3
"""Derive the grounding inputs of a task set from its hand-written example.

For examples/<set>.btg (written by hand, action models complete) this writes
  examples/<set>_holes.btg  every pre/add/del of every action a hole `?` (input (b))
  examples/<set>_bare.btg   no action declarations at all: only predicates, policy templates,
                            the scene and the tasks (input (d))
The scene, tasks and everything else stay exactly as in the hand-written file, so the variants
never drift from it: rerun this after editing an example (bench/ground/run.sh does not).

    bench/ground/make_variants.py cover blocks pour ...
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
ACTION = re.compile(r"(?:^//[^\n]*\n)*^action\s+\w+\s*\([^)]*\)\s*\{.*?^\}\n?", re.M | re.S)
CLAUSE = re.compile(r"^(\s*)(pre|add|del):[^;]*;", re.M)


def holes(action: str) -> str:
    out = CLAUSE.sub(lambda m: f"{m.group(1)}{m.group(2)}: ?;", action)
    for kind in ("pre", "add", "del"):  # a clause left out is the empty list, not a hole
        if not re.search(rf"^\s*{kind}:", out, re.M):
            out = re.sub(r"\{\n", f"{{\n  {kind}: ?;\n", out, count=1)
    return out


def header(text: str, note: str) -> str:
    """The example's title line, then `note` in place of the rest of its leading comment."""
    lines = text.splitlines(keepends=True)
    i = 0
    while i < len(lines) and lines[i].startswith("//"):
        i += 1
    return "".join(lines[:1]) + f"// {note}\n" + "".join(lines[i:])


def main(names):
    for name in names:
        base = ROOT / "examples" / f"{name}.btg"
        text = base.read_text()
        holed = ACTION.sub(lambda m: holes(m.group(0)), text)
        holed = header(holed, f"Generated from {name}.btg by bench/ground/make_variants.py: every "
                              "action model is a hole for `btgc ground` to fill.")
        (ROOT / "examples" / f"{name}_holes.btg").write_text(holed)
        bare = ACTION.sub("", text)
        bare = re.sub(r"\n{3,}", "\n\n", bare)
        bare = header(bare, f"Generated from {name}.btg by bench/ground/make_variants.py: no action "
                            "models; `btgc ground` derives them from the policy templates.")
        (ROOT / "examples" / f"{name}_bare.btg").write_text(bare)
        print(f"examples/{name}_holes.btg, examples/{name}_bare.btg")


if __name__ == "__main__":
    main(sys.argv[1:] or ["cover", "blocks"])
