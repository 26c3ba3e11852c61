#!/usr/bin/env bash
# Bounded and clear input handling:
#  - case files: CR-only line ends are read as line ends (the keys take effect); text after
#    a [section] header is refused (exit 2, file:line); an endless stream (/dev/zero) stops
#    after 1 MiB with exit 2 instead of reading forever;
#  - records: a WAV of 2^24 + 1 samples is refused before it is read (exit 2, the count, the
#    cap and the memory named); a short WAV names its file; samples near 1e300 are refused
#    (no null statistics with a verdict); a complex MAT v5 variable says complex data is
#    not supported;
#  - messages: 954930 rpm against the 1e5 rad/s limit shows the bound as 954929.7; speed 0
#    runs when the length and the step are given in seconds; spall static refuses a
#    solution whose deflection is beyond 2 % of D (exit 2);
#  - SIGINT during spall analyze: exit 1 and no folder left.
#   bash tests/cli/input_limits.sh SPALL_EXE SOURCE_DIR
set -u
EXE=${1:?usage: input_limits.sh SPALL_EXE SOURCE_DIR}
case "$EXE" in /*) ;; *) EXE="$PWD/$EXE" ;; esac
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-inl.XXXXXX")
trap 'rm -rf "$W"' EXIT
cd "$W" || exit 1
failed=0
report() { # NAME OK EXPECTED GOT
  if [ "$2" = 1 ]; then printf 'PASS %-44s expected %s, got %s\n' "$1" "$3" "$4"
  else printf 'FAIL %-44s expected %s, got %s\n' "$1" "$3" "$4"; failed=$((failed + 1)); fi
}
ok() { "$@" >/dev/null 2>&1 && echo 1; }
err1() { head -c 220 "$W/err" | tr '\n' ' '; }
expect() { # NAME RC PATTERN -- command...
  local name=$1 want=$2 pat=$3
  shift 4
  "$@" >/dev/null 2>"$W/err"
  local rc=$?
  report "$name" "$([ $rc -eq "$want" ] && grep -q -- "$pat" "$W/err" && echo 1)" "exit $want + /$pat/" "exit $rc: $(err1)"
}

# --- case files
printf '[operating]\rspeed = 9000 rpm\r[rotor]\rmass = 0.7 kg\r' >cr.ini
"$EXE" case --echo cr.ini >echo.txt 2>"$W/err"
rc=$?
report "CR-only line ends: keys read" "$([ $rc -eq 0 ] && grep -q '^speed = 942.47779607693' echo.txt && grep -q '^mass = 0.7 kg ; cr.ini:4' echo.txt && echo 1)" \
  "speed = 942.477... rad/s (9000 rpm), mass = 0.7 kg at cr.ini:4" "exit $rc: $(grep -E '^(speed|mass) =' echo.txt | tr '\n' ' ')"
printf '[operating] speed = 5 rpm\n' >one.ini
expect "[section] key = v on one line" 2 "one.ini:1: text after the section header: 'speed = 5 rpm'" -- "$EXE" case --check one.ini
SECONDS=0
expect "case file /dev/zero: stops" 2 "more than 1048576 bytes read" -- timeout 60 "$EXE" simulate /dev/zero --out z
report "  ... within seconds" "$([ $SECONDS -lt 20 ] && echo 1)" "< 20 s" "$SECONDS s"

# --- records
python3 - <<'PY'
import math, struct, wave, zlib
w = wave.open("huge.wav", "wb"); w.setnchannels(1); w.setsampwidth(1); w.setframerate(48000)
w.writeframes(b"\x80" * ((1 << 24) + 1)); w.close()
w = wave.open("short.wav", "wb"); w.setnchannels(1); w.setsampwidth(2); w.setframerate(48000)
w.writeframes(struct.pack("<3000h", *[int(3000 * math.sin(0.1 * i)) for i in range(3000)])); w.close()
n = 600000
w = wave.open("long.wav", "wb"); w.setnchannels(1); w.setsampwidth(2); w.setframerate(48000)
w.writeframes(struct.pack("<%dh" % n, *[int(8000 * math.sin(0.05 * i) + 900 * math.sin(0.37 * i * i % 7)) for i in range(n)])); w.close()
with open("e300.csv", "w") as f:
    f.write("t,x\n")
    for i in range(8192):
        f.write("%.9g,%.6g\n" % (i / 12000.0, 1e300 * math.sin(0.3 * i + 0.1)))
# a complex double MAT v5 variable x (1 x 5000), as MATLAB's save writes it
N = 5000
def el(t, data):
    return struct.pack("<II", t, len(data)) + data + b"\0" * ((8 - len(data) % 8) % 8)
hdr = b"MATLAB 5.0 MAT-file, spall test".ljust(116, b" ") + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"
re_ = struct.pack("<%dd" % N, *[math.sin(0.1 * i) for i in range(N)])
im_ = struct.pack("<%dd" % N, *[0.5 * math.cos(0.1 * i) for i in range(N)])
body = el(6, struct.pack("<II", 0x0800 | 6, 0)) + el(5, struct.pack("<ii", 1, N)) + el(1, b"x") + el(9, re_) + el(9, im_)
open("cplx.mat", "wb").write(hdr + struct.pack("<II", 14, len(body)) + body)
PY
A=(--bearing 6002 --rpm 1800 --no-plots --quiet)
expect "WAV of 2^24+1 samples refused" 2 "huge.wav: 16777217 samples per channel, more than the 16777216.*GB" -- "$EXE" analyze huge.wav "${A[@]}" --out a1
report "  ... nothing written" "$([ ! -e a1 ] && echo 1)" "no folder" "$(ls a1 2>/dev/null)"
expect "short WAV names its file" 2 "short.wav, channel 1: 3000 samples; the analysis needs at least 4096" -- "$EXE" analyze short.wav "${A[@]}" --out a2
expect "samples near 1e300 refused" 2 "e300.csv, channel x: sample 1 is .*needs |x| <= 1e+100" -- "$EXE" analyze e300.csv "${A[@]}" --out a3
report "  ... no verdict written" "$([ ! -e a3 ] && echo 1)" "no folder" "$(ls a3 2>/dev/null)"
expect "complex MAT variable" 2 "complex data is not supported: \"x\" is complex" -- "$EXE" analyze cplx.mat "${A[@]}" --fs 12000 --out a4

# --- messages
expect "954930 rpm: the bound is not shown as the value" 2 "valid: \[0, 954929.7\] rpm" -- "$EXE" simulate --set operating.speed=954930rpm --out m1
cat >z0.ini <<'EOF'
[operating]
speed = 0 rpm
[solver]
integrator = rk4
duration = 0.02 s
transient = 0.01 s
step = 1e-5 s
EOF
"$EXE" simulate z0.ini --no-plots --quiet --out z0 2>"$W/err"
rc=$?
report "speed 0 with duration and step in seconds" "$([ $rc -eq 0 ] && [ -f z0/summary.json ] && echo 1)" "exit 0" "exit $rc: $(err1)"
expect "static beyond Hertz validity" 2 "outside the model's validity: the largest contact deflection is 2.301e+04 um = 483 %" -- "$EXE" static --bearing 6002 --radial 1e8 --stiffness 7.055e9
"$EXE" static --bearing 6002 --radial 2850 --stiffness 7.055e9 >/dev/null 2>"$W/err"
rc=$?
report "static at C0 (2850 N, 0.78 % of D) accepted" "$([ $rc -eq 0 ] && echo 1)" "exit 0" "exit $rc: $(err1)"

# --- SIGINT during analyze: exit 1, nothing left
"$EXE" analyze long.wav --bearing 6002 --rpm 1800 --quiet --out sig 2>"$W/err" &
pid=$!
for _ in $(seq 1 200); do [ -d sig ] && break; sleep 0.02; done
kill -INT "$pid"
wait "$pid"
rc=$?
if [ -f sig/summary.json ] 2>/dev/null && [ $rc -eq 0 ]; then
  echo "SKIP SIGINT during analyze: the analysis finished before the signal"
else
  report "SIGINT during analyze: exit 1" "$([ $rc -eq 1 ] && echo 1)" "1" "$rc: $(err1)"
  report "  ... the message says interrupted" "$(ok grep -q 'interrupted' "$W/err")" "interrupted" "$(err1)"
  report "  ... no folder left" "$([ ! -e sig ] && echo 1)" "no folder" "$(ls -a sig 2>/dev/null | tr '\n' ' ')"
fi

[ $failed -eq 0 ] && echo "all input-limit checks passed" || echo "$failed check(s) FAILED"
exit $failed
