#!/usr/bin/env bash
# cmake --install into a temporary prefix, then a consumer that sees only that prefix: built by
# CMake (find_package(jamdem) → jamdem::jamdem) and by pkg-config, and the Python package.
# Usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR
set -euo pipefail
build=$1 consumer=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/jamdem include/jamdem/jamdem.hpp include/jamdem/version.hpp; do
    [ -e "$prefix/$f" ] || fail "$f not installed"
done
lib=$(cd "$prefix" && ls -d lib*/libjamdem.a | head -1)
[ -n "$lib" ] || fail "libjamdem.a not installed"
"$prefix/bin/jamdem" furnas --phi-rcp 0.64 | grep -q "0.87" || fail "installed CLI does not run"

# CMake: the package from the prefix alone (no package registry, no other prefix).
cmake -S "$consumer" -B "$prefix/cmake-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
    -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF > "$prefix/configure.log" \
    || { cat "$prefix/configure.log"; fail "consumer does not configure"; }
grep -q "jamdem package: $prefix/" "$prefix/configure.log" || fail "find_package(jamdem) found another copy"
cmake --build "$prefix/cmake-build" >/dev/null || fail "consumer does not build"
"$prefix/cmake-build/consumer" || fail "CMake consumer"

# pkg-config.
pc_dir=$(dirname "$prefix/$lib")/pkgconfig
[ -f "$pc_dir/jamdem.pc" ] || fail "jamdem.pc not installed"
# shellcheck disable=SC2046
c++ -O2 "$consumer/main.cpp" -o "$prefix/pc-consumer" \
    $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs --static jamdem) || fail "pkg-config build"
"$prefix/pc-consumer" || fail "pkg-config consumer"

# The Python package, where Debian's python3 looks below the prefix.
site=$(cd "$prefix" && ls -d lib*/python3*/dist-packages | head -1)
[ -f "$prefix/$site/jamdem/__init__.py" ] || fail "Python package not installed"
(cd "$prefix" && PYTHONPATH="$prefix/$site" /usr/bin/python3 -c \
    "import jamdem, sys; assert jamdem.__file__.startswith('$prefix'), jamdem.__file__; print('python', jamdem.__version__)") \
    || fail "installed Python package does not import"
echo "ok: installed library, headers, CLI and Python package work from $prefix alone"
