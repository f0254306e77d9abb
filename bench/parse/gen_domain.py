#!/usr/bin/env python3
"""Writes a large, valid synthetic .btg domain for the parse/check benchmark.

    gen_domain.py OUT.btg [--predicates 2000] [--actions 5000] [--seed 1]

The defaults give ~50,000 lines: 2,000 predicates, 5,000 actions, 100 policy templates, a scene
with 300 objects and a task set. Every name resolves and every literal is well typed, so
`btgc check` must accept it without a diagnostic (the benchmark fails otherwise). Seeded: the same
arguments always write the same file.

--unknown N instead writes N more actions, each with a precondition on a predicate nobody
declares (a misspelling of a declared one: one character changed, or two adjacent ones swapped):
N errors, each with a "did you mean" search over every predicate.
"""
import argparse
import random


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--predicates", type=int, default=2000)
    ap.add_argument("--actions", type=int, default=5000)
    ap.add_argument("--types", type=int, default=50)
    ap.add_argument("--policies", type=int, default=100)
    ap.add_argument("--objects", type=int, default=300)
    ap.add_argument("--tasks", type=int, default=100)
    ap.add_argument("--unknown", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)

    lines = ["// Synthetic benchmark domain written by bench/parse/gen_domain.py "
             f"(seed {args.seed}); do not edit.",
             "domain synthetic;", 'import "std/manipulation.btg";', ""]
    # Kinds of block; every predicate takes (movable, surface), which any kind satisfies.
    for t in range(args.types):
        lines.append(f"type kind_{t} : block;")
    lines.append("")
    for p in range(args.predicates):
        if p % 4 == 0:
            lines.append(f"predicate P{p}(x: movable, s: surface) sense resting_on(x, s);")
        else:
            lines.append(f"predicate P{p}(x: movable, s: surface);")
    lines.append("")

    for k in range(args.policies):
        lines += [
            f"// Grasp variant {k}.",
            f"policy grasp_{k}(r: arm, x: movable) {{",
            f"  param approach: length in [{2 + k % 5}cm, 20cm] = 10cm;",
            "  param yaw: angle in {0deg, 90deg} = 0deg;",
            "  open(r);",
            "  reach(r, above(x.grasp, approach), yaw);",
            "  close(r);",
            "  lift(r, approach);",
            "}",
            "",
        ]

    def lit(p, a, b):
        return f"P{p}({a}, {b})"

    for i in range(args.actions):
        a, b, c = (rng.randrange(args.predicates) for _ in range(3))
        lines += [
            f"// Synthetic action {i}: moves a kind_{i % args.types} relative to a surface.",
            f"action A{i}(r: arm, x: kind_{i % args.types}, s: surface) {{",
            f"  pre: HandEmpty(r), {lit(a, 'x', 's')}, {lit(b, 'x', 's')}, Clear(x);",
            f"  add: {lit(c, 'x', 's')}, Holding(r, x);",
            f"  del: HandEmpty(r), {lit(a, 'x', 's')};",
            f"  policy: grasp_{i % args.policies} | grasp_{(i * 7 + 3) % args.policies};",
            f"  cost: {1 + i % 3};",
            "}",
            "",
        ]

    declared = {f"P{p}" for p in range(args.predicates)}
    written = set()
    for i in range(args.unknown):
        while True:  # a distinct misspelling of a declared predicate
            name = f"P{rng.randrange(args.predicates)}"
            k = rng.randrange(1, len(name))
            if rng.randrange(2) and k + 1 < len(name) and name[k] != name[k + 1]:
                wrong = name[:k] + name[k + 1] + name[k] + name[k + 2:]  # adjacent transposition
            else:
                wrong = name[:k] + rng.choice("QRSTUVWXYZ") + name[k + 1:]  # one substitution
            if wrong not in written and wrong not in declared:
                break
        written.add(wrong)
        lines += [
            f"action U{i}(r: arm, x: kind_{i % args.types}, s: surface) {{",
            f"  pre: HandEmpty(r), {wrong}(x, s);",
            "  add: Holding(r, x);",
            "  del: HandEmpty(r);",
            "  policy: grasp_0;",
            "}",
            "",
        ]

    lines.append("scene bench_table {")
    lines.append('  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);')
    lines.append("  fixture table: place = box(4m, 4m, 4cm) at (0.5, 0, -0.02);")
    for o in range(args.objects):
        x, y = 0.3 + (o % 20) * 0.05, -0.5 + (o // 20) * 0.05
        lines.append(f"  object o{o}: kind_{o % args.types} = box(4cm, 4cm, 4cm) "
                     f"at ({x:.2f}, {y:.2f}, 0.02) mass 0.1kg;")
    lines += ["}", ""]

    lines.append("tasks Synthetic in bench_table {")
    init = ["HandEmpty(panda)"] + [f"On(o{o}, table)" for o in range(args.objects)] + \
           [f"Clear(o{o})" for o in range(args.objects)]
    lines.append("  init: " + ",\n        ".join(init) + ";")
    for t in range(args.tasks):
        o1, o2 = rng.randrange(args.objects), rng.randrange(args.objects)
        lines.append(f"  task t{t}: goal {lit(rng.randrange(args.predicates), f'o{o1}', f'o{o2}')};")
    lines += ["}", ""]

    with open(args.out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
