#!/usr/bin/env bash
# I/O failures as a user meets them: exit code 4 and one line naming the file and the system's
# reason; a run stopped by a full disk resumes, once space is free, to the uninterrupted results.
source "$(dirname "$0")/common.sh" "$@"

expect() {  # expect CODE PATTERN -- COMMAND...: exit CODE, one line on stderr matching PATTERN
    local code=$1 pattern=$2
    shift 3
    local out rc
    out=$("$@" 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" -ne "$code" ]; then
        fail "$* exited $rc, expected $code: $out"
    elif [ "$(wc -l <<<"$out")" -ne 1 ] || ! grep -q -- "$pattern" <<<"$out"; then
        fail "$*: '$out' is not one line matching '$pattern'"
    else
        echo "ok: $* -> $out"
    fi
}
run=(run -q "$configs/quickstart.toml" --set system.particles=300 --set protocol.phi_end=0.62
     --set output.checkpoint_every=3000)

# Standard output on a full device.
out=$("$jamdem" regimes 2>&1 >/dev/full); rc=$?
[ "$rc" -eq 4 ] && grep -q "standard output: cannot write (No space left on device)" <<<"$out" \
    && echo "ok: stdout on /dev/full -> $out" || fail "stdout on /dev/full: rc $rc: $out"

# A path through a file, and a file as the run directory.
touch "$work/a_file"
expect 4 "output.directory = $work/a_file/run: cannot create (Not a directory)" -- \
    "$jamdem" "${run[@]}" -o "$work/a_file/run"
expect 2 "output.directory = $work/a_file: exists and is not a directory" -- \
    "$jamdem" "${run[@]}" -o "$work/a_file"
expect 4 "sweep.directory = $work/a_file/sweep: cannot create (Not a directory)" -- \
    "$jamdem" sweep -q "$configs/quick_diagram.toml" -o "$work/a_file/sweep"

# Directories this user may not write. Root ignores permissions, so as root the commands run
# with the privileges of nobody, on copies of the binary and the inputs that nobody can read
# wherever the checkout lies.
as_user=()
[ "$(id -u)" -eq 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
chmod 755 "$work"
install -m 755 "$jamdem" "$work/jamdem"
install -m 644 "$configs/quickstart.toml" "$work/quickstart.toml"
install -m 644 "$(dirname "$0")/../data/three_spheres.data" "$work/three_spheres.data"
jamdem=$work/jamdem
run=(run -q "$work/quickstart.toml" --set system.particles=300 --set protocol.phi_end=0.62
     --set output.checkpoint_every=3000)
mkdir -m 555 "$work/read_only"
mkdir -m 700 "$work/private"
"$jamdem" "${run[@]}" -o "$work/done" >/dev/null || fail "reference run failed"
chmod -R a-w "$work/done"
chmod -R a+rX "$work/done"
[ "$(id -u)" -eq 0 ] && chown -R 0:0 "$work/done"
expect 4 "output.directory = $work/read_only/run: cannot create (Permission denied)" -- \
    "${as_user[@]}" "$jamdem" "${run[@]}" -o "$work/read_only/run"
expect 4 "output.directory = $work/private/run: cannot inspect (Permission denied)" -- \
    "${as_user[@]}" "$jamdem" "${run[@]}" -o "$work/private/run"
expect 4 "$work/done/jamdem.lock: cannot open the lock file (Permission denied)" -- \
    "${as_user[@]}" "$jamdem" "${run[@]}" -o "$work/done"
expect 4 "$work/read_only/analysis.json: cannot write (Permission denied)" -- \
    "${as_user[@]}" "$jamdem" analyze "$work/three_spheres.data" \
    --json "$work/read_only/analysis.json"

# A full disk: a file system of 96 KiB (a tmpfs in a private mount namespace). The run stops
# naming the file; moved to free space it resumes to the uninterrupted run's states.csv.
small=$work/small
mkdir "$small"
if unshare -rm true 2>/dev/null; then
    # In the namespace: $0 the mount point, "$@" the run command.
    out=$(unshare -rm bash -c 'mount -t tmpfs -o size=96k tmpfs "$0" || exit 99
                              "$@" -o "$0/run"; rc=$?; cp -a "$0/run" "$0.copy"; exit $rc' \
          "$small" "$jamdem" "${run[@]}" 2>&1 >/dev/null); rc=$?
    [ "$rc" -eq 4 ] && [ "$(wc -l <<<"$out")" -eq 1 ] \
        && grep -q "cannot write (No space left on device)" <<<"$out" \
        && echo "ok: full disk -> $out" || fail "full disk: rc $rc: $out"
    ls "$small.copy" | grep -q '\.tmp\.' && fail "the full disk left a temporary file behind"
    "$jamdem" "${run[@]}" -o "$small.copy" >/dev/null || fail "resume after the full disk failed"
    cmp -s "$work/done/states.csv" "$small.copy/states.csv" \
        && echo "ok: resumed after a full disk to the same states.csv" \
        || fail "states.csv after a full disk differs from the uninterrupted run's"
else
    fail "unshare -rm (a private mount namespace for the full-disk test) is not permitted here"
fi

finish
