#!/usr/bin/env bash
# docs/config.md's key table is what `jamdem config --list` prints (both come from the one
# table of keys in src/jamdem/io/config_schema.cpp), and `jamdem config` prints a config that reads
# back as itself. Usage: config_doc_test.sh JAMDEM REPO_ROOT
source "$(dirname "$0")/common.sh" "$1"
repo=$2

"$jamdem" config --list >"$work/generated.md" || fail "jamdem config --list: exit code $?"
sed -n '/^<!-- The key table is generated/,/^<!-- end of the generated key table -->/p' \
    "$repo/docs/config.md" | sed '1d;$d' >"$work/documented.md"
if [ -s "$work/documented.md" ] && diff -u "$work/documented.md" "$work/generated.md"; then
    echo "ok: docs/config.md's key table is jamdem config --list"
else
    fail "docs/config.md's key table differs from jamdem config --list (regenerate it)"
fi

# Printed, read back and printed again: the same text, with and without an optional key.
for config in "$repo"/configs/*.toml; do
    grep -q '^\[sweep\]' "$config" && continue
    "$jamdem" config "$config" --set material.restitution=0.5 >"$work/a.toml" \
        && "$jamdem" config "$work/a.toml" >"$work/b.toml" && cmp -s "$work/a.toml" "$work/b.toml" \
        && grep -q '^restitution = 0.5$' "$work/a.toml" \
        && echo "ok: $(basename "$config") round-trips" || fail "$(basename "$config") round trip"
done
"$jamdem" config >"$work/defaults.toml" && ! grep -q '^restitution' "$work/defaults.toml" \
    && [ "$(grep -c ' = ' "$work/defaults.toml")" -eq "$(($(grep -c '^| `' "$work/generated.md") - 1))" ] \
    && echo "ok: the defaults print every key but the unset restitution" \
    || fail "defaults: $(cat "$work/defaults.toml")"
out=$("$jamdem" config --set protocol.ramp=linear 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q 'protocol.ramp must be one of "constant", "cosine"' <<<"$out" \
    && echo "ok: unknown enum name -> $out" || fail "unknown enum name: rc $rc: $out"
finish
