#!/usr/bin/env bash
# I/O faults: every failure to write is a run-time failure (exit 1) whose message names
# the file and the system error, and leaves nothing behind; a result folder has one
# writer at a time; --force replaces every result file; merge never writes into its input.
#  - standard output on /dev/full (output lost: exit 1, "No space left on device");
#  - a file-size limit (ulimit -f): exit 1, "File too large", no folder, no SIGXFSZ death;
#  - too few file descriptors (ulimit -n 8): exit 1, "Too many open files", no folder;
#  - a full disk (a small tmpfs; root only, else SKIP for those cases): simulate with
#    plots, analyze, a sweep (which keeps only its manifest and point records);
#  - SIGKILL at six moments of a run with plots: summary.json or no visible file;
#  - the folder removed mid-run: exit 1 naming the file and ENOENT;
#  - two simulates started together on one --out: one exit 0, the other exit 2;
#  - a second writer on a locked folder: exit 2, "being written by another spall run";
#  - --force over a result with a time series, by a run that writes none: no old
#    timeseries.csv/.mat left, so spall analyze cannot take it for the new run's;
#  - --force on a folder that is not a spall result: exit 2, its files kept; spall analyze
#    into the folder of its input: exit 2;
#  - spall merge s0 s1 --out s0 --force: exit 2 and s0's records untouched;
#  - an --out 70 folder levels deep is created (no depth limit below PATH_MAX), and a
#    5000-character --out is refused with the reason and the length in the message.
#   bash tests/cli/io_faults.sh SPALL_EXE SOURCE_DIR
set -u
EXE=${1:?usage: io_faults.sh SPALL_EXE SOURCE_DIR}
SRC=${2:?}
case "$EXE" in /*) ;; *) EXE="$PWD/$EXE" ;; esac
case "$SRC" in /*) ;; *) SRC="$PWD/$SRC" ;; esac
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-iof.XXXXXX")
MNT="$W/mnt"
mkdir -p "$MNT"
cleanup() { mountpoint -q "$MNT" 2>/dev/null && umount "$MNT"; rm -rf "$W"; }
trap cleanup EXIT
failed=0
SHORT=(--set solver.periods=12 --set solver.transient_periods=6 --quiet)
report() { # NAME OK EXPECTED GOT
  if [ "$2" = 1 ]; then printf 'PASS %-44s expected %s, got %s\n' "$1" "$3" "$4"
  else printf 'FAIL %-44s expected %s, got %s\n' "$1" "$3" "$4"; failed=$((failed + 1)); fi
}
ok() { "$@" >/dev/null 2>&1 && echo 1; }
err1() { head -c 200 "$W/err" | tr '\n' ' '; }

# --- standard output that cannot be written
"$EXE" freq --bearing 6002 --rpm 12000 --json >/dev/full 2>"$W/err"
rc=$?
report "stdout on /dev/full: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
report "  ... message names the errno" "$(ok grep -q 'standard output.*No space left' "$W/err")" \
  "writing to standard output failed: No space left on device" "$(err1)"

bad=""
for c in "case --explain" "case --default" "bearings --json" "list" "static --bearing 6002 --radial 6"; do
  # shellcheck disable=SC2086
  "$EXE" $c >/dev/full 2>/dev/null
  rc=$?
  [ $rc -eq 1 ] || bad+="[$c: $rc] "
done
report "every printing command on /dev/full: exit 1" "$([ -z "$bad" ] && echo 1)" "1 for all five" "${bad:-all 1}"

# --- file-size limit: EFBIG, not SIGXFSZ
(ulimit -f 64; exec "$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/fsz") 2>"$W/err"
rc=$?
report "ulimit -f 64: exit 1 (not SIGXFSZ 153)" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
report "  ... message names the file and EFBIG" "$(ok grep -q 'fsz/.*File too large' "$W/err")" \
  "writing .../fsz/FILE failed: File too large" "$(err1)"
report "  ... nothing left" "$([ ! -e "$W/fsz" ] && echo 1)" "no folder" "$(ls -a "$W/fsz" 2>/dev/null | tr '\n' ' ')"

# --- too few file descriptors: EMFILE
(ulimit -n 8; exec "$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/nofile") 2>"$W/err"
rc=$?
report "ulimit -n 8: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
report "  ... message names the file and EMFILE" "$(ok grep -q 'nofile/.*Too many open files' "$W/err")" \
  "cannot create .../nofile/FILE: Too many open files" "$(err1)"
report "  ... nothing left" "$([ ! -e "$W/nofile" ] && echo 1)" "no folder" "$(ls -a "$W/nofile" 2>/dev/null | tr '\n' ' ')"

# --- full disk on a small tmpfs (needs mount privileges)
if mount -t tmpfs -o size=2500k tmpfs "$MNT" 2>/dev/null; then
  "$EXE" simulate "${SHORT[@]}" --out "$MNT/sim" 2>"$W/err"
  rc=$?
  report "full disk, simulate with plots: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
  report "  ... message names ENOSPC" "$(ok grep -q 'sim/.*No space left on device' "$W/err")" \
    "... .../sim/FILE ...: No space left on device" "$(err1)"
  report "  ... no figure or file left" "$([ ! -e "$MNT/sim" ] && echo 1)" "no folder" \
    "$(ls -a "$MNT/sim" 2>/dev/null | tr '\n' ' ')"
  umount "$MNT"
  # analyze: a result folder from a normal disk, analysed into a full one
  "$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/src" >/dev/null 2>&1
  mount -t tmpfs -o size=300k tmpfs "$MNT"
  "$EXE" analyze "$W/src" --channel x --quiet --out "$MNT/ana" 2>"$W/err"
  rc=$?
  report "full disk, analyze: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
  report "  ... message names ENOSPC" "$(ok grep -q 'No space left on device' "$W/err")" \
    "...: No space left on device" "$(err1)"
  report "  ... no record.png/.svg left" "$([ ! -e "$MNT/ana" ] && echo 1)" "no folder" \
    "$(ls -a "$MNT/ana" 2>/dev/null | tr '\n' ' ')"
  umount "$MNT"
  mount -t tmpfs -o size=200k tmpfs "$MNT"
  "$EXE" sweep "$SRC/examples/sweeps/seed000_fig7a_healthy.ini" --quiet \
    --param operating.speed=8000:9000:500rpm --set solver.periods=40 \
    --set solver.transient_periods=20 --out "$MNT/sw" 2>"$W/err"
  rc=$?
  left=$(ls -a "$MNT/sw" 2>/dev/null | tr '\n' ' ')
  report "full disk, sweep: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
  report "  ... message names ENOSPC" "$(ok grep -q 'No space left on device' "$W/err")" \
    "...: No space left on device" "$(err1)"
  report "  ... only manifest.json and points/ kept" "$([ "$left" = ". .. manifest.json points " ] && echo 1)" \
    ". .. manifest.json points" "$left"
  umount "$MNT"
else
  echo "SKIP full-disk cases: cannot mount a tmpfs here (needs root)"
fi

# --- the result folder removed while the run writes it
"$EXE" simulate --set solver.periods=4000 --set solver.transient_periods=0 --set solver.sample_rate=5000Hz --quiet --no-plots --out "$W/gone" 2>"$W/err" &
pid=$!
for _ in $(seq 1 100); do [ -d "$W/gone" ] && break; sleep 0.02; done
sleep 0.3
rm -rf "$W/gone"
wait "$pid"
rc=$?
if [ $rc -eq 0 ]; then
  echo "SKIP folder removed mid-run: the run finished first"
else
  report "folder removed mid-run: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc"
  report "  ... message names the file and ENOENT" "$(ok grep -q 'gone/.*No such file or directory' "$W/err")" \
    ".../gone/FILE ...: No such file or directory" "$(err1)"
fi

# --- SIGKILL at any moment (simulation, analysis, plotting): either the complete result
# (summary.json) or no visible file at all; the next --force run clears the temporaries
visible_bad=""
for delay in 0.2 0.5 0.8 1.1 1.4 1.7; do
  rm -rf "$W/kill"
  "$EXE" simulate "${SHORT[@]}" --set solver.periods=200 --set solver.transient_periods=100 --out "$W/kill" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  vis=$(ls "$W/kill" 2>/dev/null | tr '\n' ' ')
  if [ ! -f "$W/kill/summary.json" ] && [ -n "$vis" ]; then visible_bad+="[$delay s: $vis] "; fi
done
report "SIGKILL at 6 moments: nothing visible" "$([ -z "$visible_bad" ] && echo 1)" \
  "summary.json or no visible file" "${visible_bad:-as expected}"
"$EXE" simulate "${SHORT[@]}" --no-plots --force --out "$W/kill" >/dev/null 2>&1
left=$(ls -a "$W/kill" | tr '\n' ' ')
report "  ... --force clears what the kill left" "$(case "$left" in *tmp*|*.png*) ;; *) echo 1 ;; esac)" \
  "no .*tmp*, no figure" "$left"

# --- one writer at a time
"$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/locked" >/dev/null 2>&1
before=$(cd "$W/locked" && md5sum -- * | sort)
report "no lock file after a finished run" "$([ ! -e "$W/locked/.spall-lock" ] && echo 1)" \
  "no .spall-lock" "$(ls -a "$W/locked" | tr '\n' ' ')"
if command -v flock >/dev/null 2>&1; then
  flock "$W/locked/.spall-lock" sleep 3 &
  holder=$!
  sleep 0.5
  "$EXE" simulate "${SHORT[@]}" --no-plots --force --out "$W/locked" 2>"$W/err"
  rc=$?
  wait "$holder"
  report "second writer on a locked folder: exit 2" "$([ $rc -eq 2 ] && echo 1)" "2" "$rc"
  report "  ... message says another run writes it" \
    "$(ok grep -q 'is being written by another spall run' "$W/err")" "is being written by another spall run" "$(err1)"
  report "  ... files unchanged" "$([ "$before" = "$(cd "$W/locked" && md5sum -- * | sort)" ] && echo 1)" \
    "unchanged" "$([ "$before" = "$(cd "$W/locked" && md5sum -- * | sort)" ] && echo unchanged || echo changed)"
else
  echo "SKIP lock case: flock(1) not installed"
fi

# two runs started together on one --out: exactly one writes (exit 0), the other exit 2
res=""
for _ in 1 2 3 4 5 6; do
  rm -rf "$W/two"
  "$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/two" 2>/dev/null &
  p1=$!
  "$EXE" simulate "${SHORT[@]}" --no-plots --set rotor.mass=0.7kg --out "$W/two" 2>/dev/null &
  p2=$!
  wait $p1; r1=$?
  wait $p2; r2=$?
  res+="$r1$r2 "
done
report "two simulates on one --out, 6 trials" "$(case "$res" in *00*|*22*|*1*) ;; *) echo 1 ;; esac)" \
  "one 0 and one 2 each time" "$res"

# --- --force replaces every result file
"$EXE" simulate "${SHORT[@]}" --no-plots --set operating.speed=9000rpm --out "$W/force" >/dev/null 2>&1
touch "$W/force/.orbit.png.tmp-Xy34Zw" "$W/force/.report.html.tmp-Ab12Cd"
"$EXE" simulate "${SHORT[@]}" --no-plots --set output.timeseries=false --force --out "$W/force" >/dev/null 2>&1
rc=$?
left=$(ls -a "$W/force" | tr '\n' ' ')
report "--force without a time series: exit 0" "$([ $rc -eq 0 ] && echo 1)" "0" "$rc"
report "  ... the old timeseries.csv/.mat are gone" \
  "$([ ! -e "$W/force/timeseries.csv" ] && [ ! -e "$W/force/timeseries.mat" ] && echo 1)" "none" "$left"
report "  ... stale temporaries removed" "$(case "$left" in *tmp*) ;; *) echo 1 ;; esac)" "no .*tmp*" "$left"
"$EXE" analyze "$W/force" --channel x --quiet --no-plots --out "$W/force_ana" 2>"$W/err"
rc=$?
report "  ... analyze of it finds no time series" "$([ $rc -eq 2 ] && echo 1)" "exit 2" "$rc: $(err1)"

# --- --force never empties a folder that is not a spall result, analyze never its input
mkdir -p "$W/user"
printf '1,2\n3,4\n' >"$W/user/mydata.csv"
"$EXE" simulate "${SHORT[@]}" --no-plots --force --out "$W/user" 2>"$W/err"
rc=$?
report "--force on a folder of other files: exit 2" "$([ $rc -eq 2 ] && grep -q 'not a spall result folder' "$W/err" && echo 1)" \
  "2 + not a spall result folder" "$rc: $(err1)"
report "  ... the user's file kept" "$([ -f "$W/user/mydata.csv" ] && echo 1)" "mydata.csv" "$(ls "$W/user" | tr '\n' ' ')"
"$EXE" simulate "${SHORT[@]}" --no-plots --out "$W/self" >/dev/null 2>&1
"$EXE" analyze "$W/self" --channel x --quiet --no-plots --force --out "$W/self/" 2>"$W/err"
rc=$?
report "analyze --out INPUT_FOLDER --force: exit 2" "$([ $rc -eq 2 ] && grep -q 'is the folder of the input' "$W/err" && echo 1)" \
  "2 + is the folder of the input" "$rc: $(err1)"
report "  ... the input's time series kept" "$([ -f "$W/self/timeseries.csv" ] && echo 1)" "timeseries.csv" "$(ls "$W/self" | tr '\n' ' ')"

# --- merge never writes into its own input
CASE="$SRC/examples/sweeps/seed000_fig7a_healthy.ini"
SW=(--param operating.speed=8000:9000:500rpm --set solver.periods=40 --set solver.transient_periods=20 --no-plots --quiet)
"$EXE" sweep "$CASE" "${SW[@]}" --out "$W/s0" --shard 0/2 >/dev/null 2>&1
"$EXE" sweep "$CASE" "${SW[@]}" --out "$W/s1" --shard 1/2 >/dev/null 2>&1
rec0=$(cd "$W/s0/points" && md5sum -- * | sort)
"$EXE" merge "$W/s0" "$W/s1" --out "$W/s0/" --force --no-plots --quiet 2>"$W/err"
rc=$?
report "merge --out SHARD0 --force: exit 2" "$([ $rc -eq 2 ] && echo 1)" "2" "$rc: $(err1)"
report "  ... shard 0's records untouched" "$([ -n "$rec0" ] && [ "$rec0" = "$(cd "$W/s0/points" && md5sum -- * | sort)" ] && echo 1)" \
  "unchanged" "$(ls "$W/s0/points" | tr '\n' ' ')"

# --- deep and long --out
deep="$W/deep"
for i in $(seq 1 70); do deep="$deep/d$i"; done
"$EXE" simulate "${SHORT[@]}" --no-plots --out "$deep" >/dev/null 2>"$W/err"
rc=$?
report "--out 70 levels deep: exit 0" "$([ $rc -eq 0 ] && [ -f "$deep/summary.json" ] && echo 1)" "0 and summary.json" "$rc: $(err1)"
long="$W/$(printf 'x%.0s' $(seq 1 5000))"
"$EXE" simulate "${SHORT[@]}" --no-plots --out "$long" >/dev/null 2>"$W/err"
rc=$?
report "--out of 5000+ characters: exit 2" "$([ $rc -eq 2 ] && echo 1)" "2" "$rc"
report "  ... the reason and the length are stated" "$(ok grep -q 'characters, more than the 4095' "$W/err")" \
  "the path has N characters, more than the 4095 ..." "$(err1)"
report "  ... the message is short" "$([ "$(wc -c <"$W/err")" -lt 400 ] && echo 1)" "< 400 bytes" "$(wc -c <"$W/err")"

[ $failed -eq 0 ] && echo "all I/O fault checks passed" || echo "$failed check(s) FAILED"
exit $failed
