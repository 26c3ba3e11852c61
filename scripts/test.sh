#!/usr/bin/env bash
# Build spall and run the whole test suite (the README's second command; .ci/run calls it).
#   scripts/test.sh            install missing dependencies, then every job below
#   SPALL_QUICK=1 scripts/test.sh   only job 1 (the normal build and ctest); ignored in CI
# Jobs (docs/parts/reliability.md; timings of each are printed and written to
# $BUILD_DIR/test-timings.txt):
#   1. normal    Release build in $BUILD_DIR, ctest
#   2. sanitize  ASan + UBSan build (SPALL_SANITIZE=ON) in $BUILD_DIR-asan, the whole ctest
#                suite under it; LeakSanitizer suppressions for third-party libraries only
#                in tests/lsan.supp
#   3. valgrind  memcheck of a short `spall simulate` without and with plots: no errors,
#                no definite/indirect/possible leaks (--error-exitcode); third-party
#                suppressions only, in tests/valgrind.supp (the run without plots uses none)
#   4. fuzz      libFuzzer targets (clang, SPALL_FUZZ=ON) in $BUILD_DIR-fuzz, FUZZ_SECONDS
#                (default 45) each, from the seed corpora under fuzz/corpus/
# Environment: JOBS (default: number of cores), BUILD_DIR (default build), SPALL_QUICK,
# FUZZ_SECONDS, CI (CI=true runs every job whatever SPALL_QUICK says).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
BUILD_DIR=${BUILD_DIR:-build}
FUZZ_SECONDS=${FUZZ_SECONDS:-45}
QUICK=${SPALL_QUICK:-0}
if [ "${CI:-}" = true ] && [ "$QUICK" != 0 ]; then
  echo "test.sh: CI=true: SPALL_QUICK ignored, every job runs"
  QUICK=0
fi
scripts/install-deps.sh
TIMINGS=()
t_all=$(date +%s)
job() { # job NAME COMMAND...: run one job, time it
  local name=$1 t0
  shift
  echo "==== test.sh job: $name"
  t0=$(date +%s)
  "$@"
  TIMINGS+=("$name $(( $(date +%s) - t0 )) s")
  echo "==== test.sh job: $name passed in $(( $(date +%s) - t0 )) s"
}

# the MPI sweep driver is one more executable on the same library: build it when Open MPI
# is there (tests/cli/sweep_mpi.sh runs it with mpirun -np 2, and skips without it, but
# fails with CI=true)
MPI_FLAG=-DSPALL_MPI=OFF
if command -v mpicc >/dev/null && command -v mpirun >/dev/null; then MPI_FLAG=-DSPALL_MPI=ON; fi
# in CI it is always built (install-deps.sh installs Open MPI): configure fails without it
if [ "${CI:-}" = true ]; then MPI_FLAG=-DSPALL_MPI=ON; fi

normal() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPALL_WERROR=ON "$MPI_FLAG" >/dev/null
  cmake --build "$BUILD_DIR" -j "$JOBS"
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
}

sanitize() {
  local b="$BUILD_DIR-asan"
  cmake -S . -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPALL_SANITIZE=ON -DSPALL_WERROR=ON >/dev/null
  cmake --build "$b" -j "$JOBS"
  # halt on the first UB report; leaks checked at exit with third-party suppressions only
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1 \
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$b" --output-on-failure -j "$JOBS" -E '^cli_sweep_mpi$' # MPI: the normal job's
}

valgrind_job() {
  local out
  out=$(mktemp -d "${TMPDIR:-/tmp}/spall-vg.XXXXXX")
  local vg=(valgrind --error-exitcode=3 --leak-check=full --show-leak-kinds=definite,indirect,possible
            --errors-for-leak-kinds=definite,indirect,possible --track-fds=no --quiet)
  local short=(--set solver.periods=12 --set solver.transient_periods=6 --quiet)
  # no plots: spall and its numerical libraries only, no suppressions at all
  "${vg[@]}" "$BUILD_DIR/spall" simulate "${short[@]}" --no-plots --out "$out/a"
  # with plots and report: PLplot/cairo/pango/fontconfig caches suppressed (tests/valgrind.supp)
  "${vg[@]}" --suppressions=tests/valgrind.supp "$BUILD_DIR/spall" simulate "${short[@]}" --out "$out/b"
  # a bad input and a diverging run: the error paths free everything too
  set +e
  "${vg[@]}" "$BUILD_DIR/spall" simulate tests/data/bad/defects_do_not_fit.ini --out "$out/c" 2>/dev/null
  local rc1=$?
  "${vg[@]}" "$BUILD_DIR/spall" simulate tests/data/bad/diverge_tiny_mass.ini --no-plots --out "$out/d" 2>/dev/null
  local rc2=$?
  set -e
  rm -rf "$out"
  if [ $rc1 -ne 2 ] || [ $rc2 -ne 1 ]; then
    echo "valgrind: error paths: expected exit 2 and 1 (3 = memcheck error), got $rc1 and $rc2"
    return 1
  fi
}

fuzz() {
  # CI fuzzes deterministically: a fixed seed and a fixed number of executions per target
  # from the committed corpora, so a run that passed here passes in CI; open-ended
  # exploration (scripts/fuzz.sh SECONDS, or FUZZ_RUNS=1000000) is done by hand and its
  # findings become reproducers under tests/data/fuzz-repro/ (docs: reliability)
  if [ "${CI:-}" = true ] || [ -n "${FUZZ_RUNS:-}" ]; then
    rm -rf "$BUILD_DIR-fuzz/work"
    BUILD_DIR="$BUILD_DIR-fuzz" JOBS="$JOBS" FUZZ_RUNS="${FUZZ_RUNS:-1000000}" FUZZ_SEED="${FUZZ_SEED:-1}" \
      scripts/fuzz.sh "$FUZZ_SECONDS"
  else
    BUILD_DIR="$BUILD_DIR-fuzz" JOBS="$JOBS" scripts/fuzz.sh "$FUZZ_SECONDS"
  fi
}

job normal normal
if [ "$QUICK" = 0 ]; then
  job sanitize sanitize
  job valgrind valgrind_job
  job fuzz fuzz
else
  echo "test.sh: SPALL_QUICK=1: skipped the sanitizer, valgrind and fuzz jobs"
fi
TIMINGS+=("total $(( $(date +%s) - t_all )) s")
printf '%s\n' "${TIMINGS[@]}" | tee "$BUILD_DIR/test-timings.txt"
