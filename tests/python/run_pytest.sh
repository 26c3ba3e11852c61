#!/usr/bin/env bash
# The Python package's tests (python/tests, pytest) with the built spall and libspall-cli.
# Uses the first interpreter that has numpy: Debian's /usr/bin/python3 first (a pyenv
# python3 on PATH may lack the Debian modules). Exit 77 (SKIP) only when no interpreter
# with numpy has pytest (Debian: python3-pytest).
set -u
SPALL=$1
LIB=$2
SRC=$3
PY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import numpy" 2>/dev/null; then
    if "$p" -c "import pytest" 2>/dev/null; then PY=$p; break; fi
  fi
done
if [ -z "$PY" ]; then
  echo "SKIP: no python3 with numpy and pytest (Debian: python3-numpy python3-pytest)"
  exit 77
fi
echo "python: $PY ($("$PY" --version 2>&1))"
export SPALL_EXE=$SPALL SPALL_LIBRARY=$LIB SPALL_SOURCE=$SRC
cd "$SRC" && exec "$PY" -m pytest -q -p no:cacheprovider python/tests
