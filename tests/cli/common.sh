# Sourced by the CLI tests: arguments, a scratch directory, failure counting, the closing line.
# Usage in a test: source "$(dirname "$0")/common.sh" "$@"; ...; finish
set -u
jamdem=$1
configs=${2:-}
work=$(mktemp -d)  # kept for inspection when KEEP_WORK is set
trap '[ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
finish() {
    echo "$failures failed"
    [ "$failures" -eq 0 ]
}
