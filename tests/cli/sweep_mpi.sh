#!/usr/bin/env bash
# spall-sweep-mpi: 2 MPI ranks on loopback give tables byte-identical to one `spall sweep`
# process. Skips (with a message, exit 77: ctest shows "Skipped") when the MPI driver was not built
# (-DSPALL_MPI=ON puts spall-sweep-mpi next to spall) or mpirun is missing; with CI=true
# those two are failures.
# Usage: sweep_mpi.sh SPALL_EXE SOURCE_DIR
set -u
SPALL=$1
SRC=$2
MPI_EXE=${SPALL_MPI_EXE:-$(dirname "$SPALL")/spall-sweep-mpi}
# CI (CI=true) builds the driver (scripts/test.sh): there a missing one is a failure
skip() { if [ "${CI:-}" = true ]; then echo "FAIL MPI identity (CI=true): $1"; exit 1; fi; echo "SKIP MPI identity: $1"; exit 77; }
[ -x "$MPI_EXE" ] || skip "$MPI_EXE not built (configure with -DSPALL_MPI=ON)"
command -v mpirun >/dev/null || skip "mpirun not found (apt-get install openmpi-bin)"
T=$(mktemp -d "${TMPDIR:-/tmp}/spall_sweep_mpi.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail=0
check() { if eval "$2"; then echo "PASS $1"; else echo "FAIL $1"; fail=1; fi; }
CASE="$SRC/examples/sweeps/seed000_fig7a_healthy.ini"
ARGS=(--param operating.speed=8000:11500:500rpm --set solver.periods=100 --set solver.transient_periods=80 --no-plots --quiet --threads 1)
MPIRUN=(mpirun -np 2 --oversubscribe)
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)
# loopback only: no network interfaces beyond lo, no shared-memory transport warnings
export OMPI_MCA_btl=self,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
export OMPI_MCA_plm_rsh_agent=false

"$SPALL" sweep "$CASE" "${ARGS[@]}" --out "$T/one"
check "single-process sweep exits 0" "[ $? -eq 0 ]"
timeout 120 "${MPIRUN[@]}" "$MPI_EXE" "$CASE" "${ARGS[@]}" --out "$T/mpi" >"$T/log" 2>&1
rc=$?
cat "$T/log" | tail -5
if [ $rc -ne 0 ] && grep -qiE "not enough slots|no network interfaces|PMIx|ORTE|prterun" "$T/log" && [ ! -d "$T/mpi" ]; then
  echo "SKIP MPI identity: mpirun cannot start 2 ranks here (see the log above)"
  exit 77
fi
check "mpirun -np 2 spall-sweep-mpi exits 0 (got $rc)" "[ $rc -eq 0 ]"
for f in sweep.csv bifurcation.csv; do
  check "$f: 2 MPI ranks = one process (byte for byte)" "cmp -s $T/one/$f $T/mpi/$f"
done
check "summary.json of the MPI run: not partial" "grep -q '\"partial\":[[:space:]]*false' $T/mpi/summary.json"
# --shard is refused under MPI with exit 2
"${MPIRUN[@]}" "$MPI_EXE" "$CASE" "${ARGS[@]}" --out "$T/mpi2" --shard 0/2 >/dev/null 2>&1
rc=$?
check "--shard under MPI: exit 2 (got $rc), no files" "[ $rc -eq 2 ] && [ ! -e $T/mpi2 ]"
exit $fail
