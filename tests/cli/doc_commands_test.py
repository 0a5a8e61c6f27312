"""Every shell command in README.md and docs/*.md is run here (shrunk where the real one takes
hours), or is on the short exemption list below with the reason, so that a documented command
that stops working, or a new one nobody runs, fails the suite.

What counts as a command: each line of a ```sh block, and each inline `code span` that starts
with a program (jamdem, bash, cmake, ctest, mpirun, python, apt-get, a build/ path). A span that
is only `jamdem SUBCOMMAND` names the subcommand (checked to exist); a usage synopsis (with
[optional] parts or placeholders such as FILE, DIR, N) has each of its --options checked
against the command's --help. Everything else must be a key of RUNS or EXEMPT.

Usage: doc_commands_test.py JAMDEM REPO_ROOT     (--list prints the commands found)
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

PROGRAMS = ("jamdem", "bash", "cmake", "ctest", "mpirun", "/usr/bin/python3", "python3",
            "apt-get")


def starts_with_program(span):
    first = span.split()[0]
    return first in PROGRAMS or first.startswith(("build/", "./build/"))

# Overrides that shrink a run or a sweep to seconds (as tests/cli/configs_test.sh does).
SHRINK_RUN = ("--set system.particles=300 --set protocol.phi_max=0.70 --set protocol.phi_end=0.66"
              " --set protocol.delta_phi=0.01 --set protocol.compression_rate=0.05"
              " --set protocol.decompression_rate=0.01 --set relaxation.max_steps=2000"
              " --set protocol.coarse_delta_phi=0")
SHRINK_SWEEP = (SHRINK_RUN + " --set sweep.size_ratios=[0.5] --set sweep.x_small=[0.3]"
                " --set sweep.seeds=1")

# Documented command -> the command this test runs for it, in the scratch directory (where
# `jamdem` and build/release/apps/jamdem/jamdem are the binary under test, and configs/,
# python/, tests/ are the repository's). Run in this order, so later ones may read what
# earlier ones wrote. "{}" stands for the documented command itself.
RUNS = {
    # README.md, examples
    "build/release/apps/jamdem/jamdem run configs/quickstart.toml -o runs/cycle":
        "{} " + SHRINK_RUN,
    "build/release/apps/jamdem/jamdem analyze runs/cycle/snapshots/state_0000.dump": "{}",
    "build/release/apps/jamdem/jamdem sweep configs/minimisation_sweep.toml --jobs 2":
        "{} -o runs/minimisation " + SHRINK_SWEEP,
    # docs/usage.md
    "jamdem sweep configs/paper_sweep.toml": "{} -o runs/paper " + SHRINK_SWEEP,
    # docs/physics.md
    "jamdem regimes --size-ratio 0.15 --x-small 0.1": "{}",
    # docs/results.md
    "jamdem sweep configs/minimisation_sweep.toml": "{} -o runs/minimisation2 " + SHRINK_SWEEP,
    "jamdem run --set system.particles=2000": "{} -o runs/defaults " + SHRINK_RUN,
    # docs/validation.md
    "jamdem run configs/energy_minimisation.toml": "{} -o runs/em " + SHRINK_RUN,
    # docs/figures.md
    "/usr/bin/python3 tests/python/synthetic_sweep.py /tmp/sweep && "
    "/usr/bin/python3 python/plot_sweep.py /tmp/sweep":
        "/usr/bin/python3 tests/python/synthetic_sweep.py synthetic && "
        "/usr/bin/python3 python/plot_sweep.py synthetic",
    # docs/results.md (on the committed points, read only)
    "/usr/bin/python3 python/finite_size.py results/finite_size/nl75 results/finite_size/nl300 "
    "results/finite_size/nl1200 --also results/paper": "{} --out finite_size",
    "/usr/bin/python3 python/finite_size.py results/finite_size/nl75 results/finite_size/nl300 "
    "results/finite_size/nl1200 --also results/paper --branches results/paper/points/d0.15_x0.2_s? "
    "results/refinement/d0.15_x0.2_s?_dphi0.0005 results/finite_size/nl300/points/d0.15_x0.2_s? "
    "results/refinement/nl300_d0.15_x0.2_s?_dphi0.0005":
        "{} --out finite_size_collapse",
    "/usr/bin/python3 python/plot_sweep.py results/paper --fig2 0.15,0.1 --fig2 0.15,0.2 "
    "--fig2 0.15,0.5 --fig2 0.28,0.14": "{} --out paper_figures",
    # docs/analysis.md
    "jamdem furnas": "{}",
    "/usr/bin/python3 python/transition_lines.py results/paper": "{} --out transition_lines.csv",
    # docs/config.md
    "jamdem config --list": "{}",
    # docs/python.md
    'PYTHONPATH=build/release/python /usr/bin/python3 -c "import jamdem; print(jamdem.__version__)"':
        "{}",
    "PYTHONPATH=build/release/python /usr/bin/python3 examples/analyze_a_packing.py --out contacts.png":
        "{}",
    "PYTHONPATH=build/release/python /usr/bin/python3 examples/jamming_branch.py --out runs/example":
        "{}",
}

# Documented commands this test does not run, and why.
EXEMPT = {
    "bash scripts/quickstart.sh":
        "installs packages and builds; its job (the jamdem and plot lines of the script) is run "
        "below, shrunk",
    "bash scripts/test.sh": "the test suite itself: CI runs it (.ci/run)",
    "bash scripts/build.sh": "the build that made the binary under test",
    "bash tests/cli/golden_test.sh build/release/apps/jamdem/jamdem configs tests/data/golden --update":
        "rewrites the golden files, for a deliberate change of results; cli.golden runs the check",
    "bash scripts/setup.sh fuzz": "installs packages (clang-14, libclang-rt-14-dev)",
    "cmake --preset fuzz -G Ninja && cmake --build --preset fuzz && ctest --preset fuzz":
        "a clang build and 6 minutes of fuzzing (label fuzz, not in the default suite)",
    "ctest --preset fuzz": "the fuzz label: 60 s a target, in the fuzz build",
    "jamdem run configs/large_packing.toml":
        "the named case of 10⁶ spheres: 41 min on two cores (docs/performance.md)",
    "jamdem sweep configs/paper_sweep.toml --tables-only":
        "rewrites results/paper's tables; cli.committed_results runs it on a copy of the "
        "committed points and compares with the committed tables",
    "ctest --preset release": "the suite that runs this test",
    "cmake --install": "install.consumer installs into a temporary prefix and uses it",
    "cmake --install build/release": "installs into /usr/local; install.consumer installs into "
        "a temporary prefix and uses it",
    "c++ -O2 app.cpp $(pkg-config --cflags --libs --static jamdem)":
        "install.consumer builds its consumer this way against the temporary prefix",
    "ctest --preset release -L python": "the python label of this suite",
    "cmake --preset release -G Ninja && cmake --build --preset release && ctest --preset release":
        "the build and suite that run this test",
    "cmake --preset tsan -G Ninja && cmake --build --preset tsan": "a second full build",
    "ctest --test-dir build/tsan -R 'Determinism|ForceSchedule|ThreadTeam'":
        "needs the tsan build",
    "ctest --preset slow": "the slow label: minutes of LAMMPS and jamdem (validation.lammps_branch_*)",
    "ctest --preset release -R lammps": "runs lammps.twin_steps, a test of this suite",
    "/usr/bin/python3 -m unittest discover -s tests/python": "is the test python.plot_sweep",
    "/usr/bin/python3 tests/validation/lammps_branch.py build/release/apps/jamdem/jamdem OUT "
    "--size-ratio 0.5 --x-small 0.5 --particles 2000": "validation.lammps_branch_bidisperse (slow)",
    "mpirun -np 48 jamdem sweep configs/paper_sweep.toml":
        "a cluster; cli.sweep_mpi runs a sweep under mpirun on loopback",
    "apt-get install -y python3-matplotlib python3-numpy": "installs packages (scripts/setup.sh)",
    "cmake --preset bench -G Ninja && cmake --build build/bench": "a third full build",
    "build/bench/bench/jamdem_bench": "benchmarks: minutes, needs the bench build",
    "build/bench/bench/jamdem_bench --benchmark_filter=thread_speedup": "benchmark",
    "build/bench/bench/jamdem_bench --benchmark_filter=peer_scaling": "benchmark",
    "build/bench/bench/jamdem_bench --benchmark_filter=delta_scaling": "benchmark",
    "build/bench/bench/jamdem_bench --benchmark_filter=exchange_paths": "benchmark",
    "bash bench/compare_lammps.sh 3": "benchmark against LAMMPS: minutes, needs the peer scripts",
    "bash bench/compare_lammps.sh large 5": "benchmark against LAMMPS at N = 162 000: minutes",
    "build/bench/bench/jamdem_bench --benchmark_filter=fire_steps": "benchmark",
}

PLACEHOLDER = re.compile(r"\[|\.\.\.|…|\b(FILE|DIR|OUT|SWEEP_DIR|N|K|FILE\.toml|DELTA,XS)\b")


def documents(repo):
    names = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(repo, "docs"))
                                   if f.endswith(".md"))
    return [(n, open(os.path.join(repo, n), encoding="utf-8").read()) for n in names]


def commands(text):
    """The commands of one Markdown text: ```sh lines (continuations joined, comments cut) and
    inline spans that start with a program."""
    found = []
    fence = None
    pending = ""
    prose = []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("```"):
            fence = stripped[3:].strip() if fence is None else None
            continue
        if fence is None:
            prose.append(line)
            continue
        if fence not in ("sh", "bash"):
            continue
        line = pending + line
        if line.endswith("\\"):
            pending = line[:-1].rstrip() + " "
            continue
        pending = ""
        line = re.sub(r"\s+#\s.*$", "", line).strip()
        if line and not line.startswith("#"):
            found.append(re.sub(r"\s+", " ", line))
    for span in re.findall(r"`([^`\n]+)`", "\n".join(prose)):
        span = span.strip()
        if starts_with_program(span):
            found.append(re.sub(r"\s+", " ", span))
    return found


def classify(command):
    """name: a program or subcommand named in prose; synopsis: a usage line, or a subcommand
    with options only (its options are checked against --help); command: to be run."""
    if command in RUNS or command in EXEMPT:
        return "command"
    words = command.split()
    if len(words) == 1:
        return "name"
    if len(words) == 2 and words[0] == "jamdem" and not words[1].startswith("-"):
        return "name"
    if PLACEHOLDER.search(command):
        return "synopsis"
    if words[0] == "jamdem" and all(w.startswith("-") for w in words[2:]):
        return "synopsis"
    return "command"


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    jamdem, repo = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    found = []
    for name, text in documents(repo):
        for c in commands(text):
            found.append((name, c))
    if "--list" in sys.argv:
        for name, c in found:
            print(f"{name}: [{classify(c)}] {c}")
        return 0

    failures = []
    help_text = {}

    def help_of(program):
        if program not in help_text:
            out = subprocess.run(program, shell=True, capture_output=True, text=True, cwd=repo,
                                 env=dict(os.environ, PATH=bindir + ":" + os.environ["PATH"]))
            help_text[program] = out.stdout + out.stderr
        return help_text[program]

    scratch = tempfile.mkdtemp(prefix="doc_commands.")
    bindir = os.path.join(scratch, "bin")
    os.makedirs(bindir)
    os.symlink(jamdem, os.path.join(bindir, "jamdem"))
    os.makedirs(os.path.join(scratch, "build/release/apps/jamdem"))
    os.symlink(jamdem, os.path.join(scratch, "build/release/apps/jamdem/jamdem"))
    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(jamdem))))
    os.symlink(os.path.join(build, "python"), os.path.join(scratch, "build/release/python"))
    for d in ("configs", "python", "tests", "examples", "results"):
        os.symlink(os.path.join(repo, d), os.path.join(scratch, d))

    documented = set()
    subcommands = help_of("jamdem --help")
    for name, c in found:
        documented.add(c)
        kind = classify(c)
        if kind == "name":
            if len(c.split()) == 2 and not re.search(r"^\s+" + re.escape(c.split()[1]) + r"\b",
                                                     subcommands, re.M):
                failures.append(f"{name}: `{c}`: no such subcommand in jamdem --help")
        elif kind == "synopsis":
            words = c.replace("build/release/apps/jamdem/jamdem", "jamdem").split()
            program = " ".join(w for w in words[:2] if not w.startswith(("-", "[")))
            if words[0] == "mpirun":
                continue  # the mpirun form of a sweep: its jamdem options are those of sweep
            text = help_of(program + " --help")
            for option in re.findall(r"(?<![\w-])(--?[a-zA-Z][\w-]*)", c):
                if option not in text:
                    failures.append(f"{name}: `{c}`: {option} is not in `{program} --help`")
        elif c not in RUNS and c not in EXEMPT:
            failures.append(f"{name}: `{c}` is neither run by tests/cli/doc_commands_test.py "
                            "(RUNS) nor on its exemption list (EXEMPT)")

    for table in (RUNS, EXEMPT):
        for c in table:
            if c not in documented:
                failures.append(f"`{c}` is listed in doc_commands_test.py but no longer documented")

    env = dict(os.environ, PATH=bindir + ":" + os.environ["PATH"], OMP_NUM_THREADS="1")
    # scripts/quickstart.sh's job: its jamdem and plot lines, shrunk.
    script = open(os.path.join(repo, "scripts/quickstart.sh"), encoding="utf-8").read()
    quick = [line.strip() for line in script.splitlines()
             if line.startswith(("./build/release/apps/jamdem/jamdem", "/usr/bin/python3"))]
    runs = [("scripts/quickstart.sh", q.replace('"$@"', SHRINK_SWEEP)) for q in quick]
    runs += [(c, form.replace("{}", c)) for c, form in RUNS.items()]
    quick_output = ""
    for documented_form, form in runs:
        out = subprocess.run(form, shell=True, capture_output=True, text=True, cwd=scratch, env=env)
        if out.returncode != 0:
            failures.append(f"`{documented_form}` (run as `{form}`): exit code {out.returncode}\n"
                            + out.stdout[-2000:] + out.stderr[-2000:])
        else:
            print(f"ok: {documented_form}")
        if documented_form == "scripts/quickstart.sh":
            quick_output += out.stdout
    # README's expected output of the quick start: its lines without results (the table's
    # header, the tables written) are what the shrunk sweep prints too.
    readme = dict(documents(repo))["README.md"]
    expected = re.search(r"```text\n(.*?)```", readme, re.S)
    fixed = [line for line in (expected.group(1).splitlines() if expected else [])
             if line.lstrip().startswith(("δ", "tables:"))]
    if len(fixed) != 2:
        failures.append("README.md: no expected output (table header and tables line) found")
    for line in fixed:
        if line not in quick_output.splitlines():
            failures.append(f"README.md's expected output line `{line}` is not what the quick "
                            "start prints")

    shutil.rmtree(scratch)
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
