#!/usr/bin/env bash
# Installs what is missing: Debian's libclang-dev (bindgen in fmi-sys needs it), valgrind, and the pinned
# Python venv (.venv, from requirements.txt, with scripts/reftire installed from pyproject.toml; it holds
# cargo-zigbuild and zig, with which fmu-build links the FMUs' binaries for glibc 2.17). Safe to run
# again: it does nothing when all is there.
set -euo pipefail
cd "$(dirname "$0")/.."

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

if ! ls /usr/lib/llvm-*/lib/libclang.so >/dev/null 2>&1 && ! ls /usr/lib/x86_64-linux-gnu/libclang*.so >/dev/null 2>&1; then
  echo "setup: installing libclang-dev"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq libclang-dev >/dev/null
fi

if ! command -v valgrind >/dev/null 2>&1; then
  echo "setup: installing valgrind (scripts/valgrind-fmpy.sh)"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq valgrind >/dev/null
fi

# The venv holds the pinned packages and this checkout's scripts/reftire, installed in editable mode
# (pyproject.toml), so that every process started from it imports the package: the ride study's dask
# scheduler and workers among them. Nothing to do when the venv was made from these requirements.txt
# and pyproject.toml (.venv/.requirements holds both) and its reftire is this checkout's.
venv=.venv
stamp() { cat requirements.txt pyproject.toml; }
reftire_here() {
  [ "$("$venv/bin/python" -I -c 'import reftire; print(reftire.__file__)' 2>/dev/null)" = "$PWD/scripts/reftire/__init__.py" ]
}
if [ ! -x "$venv/bin/python" ] || ! stamp | cmp -s - "$venv/.requirements" || ! reftire_here; then
  echo "setup: creating the Python venv in $venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r requirements.txt
  # The pinned setuptools of requirements.txt builds it: no other download.
  "$venv/bin/pip" install -q --disable-pip-version-check --no-build-isolation --no-deps -e .
  reftire_here || { echo "setup: $venv does not import scripts/reftire of $PWD" >&2; exit 1; }
  stamp >"$venv/.requirements"
fi
