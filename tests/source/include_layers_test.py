"""The layers of src/jamdem include only layers below them, and docs/ARCHITECTURE.md's module
table says which: the modules a module's "depends on" cell reaches (with what those depend on)
must be those its files' includes reach. The order is core, config < state < contact, neighbor
< dynamics < analysis < io < protocol (modules of one rank side by side: neither includes the
other).

Usage: include_layers_test.py REPO_ROOT
"""
import os
import re
import sys

RANK = {"core": 0, "config": 0, "state": 1, "contact": 2, "neighbor": 2, "dynamics": 3, "analysis": 4,
        "io": 5, "protocol": 6}


def includes(repo):
    """(file, its module, the module it includes) for every jamdem include under src/jamdem."""
    found = []
    root = os.path.join(repo, "src", "jamdem")
    for module in sorted(os.listdir(root)):
        directory = os.path.join(root, module)
        if not os.path.isdir(directory):
            continue
        for name in sorted(os.listdir(directory)):
            path = os.path.join(directory, name)
            with open(path, encoding="utf-8") as f:
                for target in re.findall(r'^\s*#\s*include\s+"jamdem/(\w+)/', f.read(), re.M):
                    if target != module:
                        found.append((f"src/jamdem/{module}/{name}", module, target))
    return found


def documented(repo):
    """module -> the modules its row of ARCHITECTURE.md's module map depends on."""
    text = open(os.path.join(repo, "docs", "ARCHITECTURE.md"), encoding="utf-8").read()
    table = {}
    above = []
    for module, depends in re.findall(r"^\| `(\w+)/` \| .* \| ([^|]*) \|$", text, re.M):
        if module not in RANK:
            continue
        names = set(re.findall(r"\b(" + "|".join(RANK) + r")\b", depends))
        if "all of the above" in depends:
            names |= set(above)
        table[module] = names
        above.append(module)
    return table


def main():
    repo = os.path.abspath(sys.argv[1])
    failures = []
    actual = {m: set() for m in RANK}
    for path, module, target in includes(repo):
        if module not in RANK or target not in RANK:
            failures.append(f"{path}: unknown module {module if module not in RANK else target}")
            continue
        actual[module].add(target)
        if RANK[target] >= RANK[module]:
            failures.append(f"{path} ({module}) includes {target}/, which is not below it")
    # The table names direct dependencies and may leave out what they bring along, so the two
    # are compared with everything reachable through them.
    table = documented(repo)

    def reach(graph, module):
        seen, todo = set(), list(graph.get(module, ()))
        while todo:
            m = todo.pop()
            if m not in seen:
                seen.add(m)
                todo.extend(graph.get(m, ()))
        return seen

    for module in RANK:
        if module not in table:
            failures.append(f"docs/ARCHITECTURE.md has no row for {module}/")
            continue
        says, does = reach(table, module), reach(actual, module)
        if says != does:
            failures.append(f"docs/ARCHITECTURE.md: {module}/ depends on "
                            f"{', '.join(sorted(says)) or 'nothing'}; its includes reach "
                            f"{', '.join(sorted(does)) or 'nothing'}")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
