#!/usr/bin/env bash
# The analysis chain of `spall analyze` end to end, by its numbers (not its verdict), on
# synthetic records whose squared-envelope spectrum and spectral kurtosis have closed forms.
# fs = 2^16 BPFO / 146, so a 2^16-sample record holds exactly 146 fault periods T = 1/BPFO
# and the lines m BPFO sit on bins 146 m (BPFO of the 6205-2RS JEM at 1797 rpm).
#  1. Gaussian tone bursts g(tau) cos(2 pi f_r t), g = exp(-tau^2 / (2 s^2)), one per period:
#     the complex envelope is g, so |a|^2 = g^2 and the squared-envelope spectrum's line m
#     reads 2 (s sqrt(pi) / T) exp(-(pi m s / T)^2) (the Fourier series of g^2); the spectral
#     kurtosis of a band holding the bursts is E g^4 / (E g^2)^2 - 2 = T / (s sqrt(2 pi)) - 2.
#     With white noise of variance v added (complex-envelope power N = 2 v in the whole band):
#     K = (S4 + 4 S2 N + 2 N^2) / (S2 + N)^2 - 2, S2 = s sqrt(pi) / T, S4 = s sqrt(pi/2) / T.
#  2. Decaying resonances e^(-sigma tau) sin(2 pi f_r tau), one per period, f_r T = 29 (tails
#     in phase): |a|^2 = e^(-2 sigma tau) / (1 - q)^2, q = e^(-sigma T), so line m reads
#     2 (1 + q) / ((1 - q) T sqrt(4 sigma^2 + (2 pi m / T)^2)), through a fixed band of
#     f_r +- 3 kHz (the band-pass cuts the resonance's Lorentzian tails: about 0.7 % low).
# The closed forms are those of the kurtogram method on a noise-free record: --method kurtogram
# (the benchmark method removes these strictly periodic bursts as discrete components) and
# --floor 0 (no instrument floor). Dropping the envelope's square, taking the real part for the magnitude or changing the
# kurtosis offset each moves these numbers by 20 % or more.
#   bash tests/cli/analysis_chain.sh SPALL_EXE SOURCE_DIR
set -u
SPALL=$1
W=$(mktemp -d "${TMPDIR:-/tmp}/spall-chain.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail=0; pass=0
BPFO=107.36430584016394
ANALYZE=(--bearing 6205-2rs-jem --rpm 1797 --method kurtogram --floor 0 --no-plots --quiet --force)

gen() { # gen KIND NOISE FILE
  python3 - "$1" "$2" "$3" "$BPFO" <<'PY'
import math, random, sys
kind, noise, path, bpfo = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
n, P = 65536, 146
fs, T = n * bpfo / P, 1.0 / bpfo
rng = random.Random(2385)
with open(path, "w") as f:
    f.write("t,x\n")
    for i in range(n):
        t = i / fs
        if kind == "burst":
            tau = math.fmod(t, T) - 0.5 * T
            x = math.exp(-tau * tau / (2 * 0.5e-3 ** 2)) * math.cos(2 * math.pi * (fs / 8) * t)
        else:
            tau, q = math.fmod(t, T), math.exp(-600.0 * T)
            x = math.exp(-600.0 * tau) / (1 - q) * math.sin(2 * math.pi * 29 * bpfo * tau)
        f.write("%.17g,%.17g\n" % (t, x + noise * rng.gauss(0.0, 1.0)))
PY
}
# check KIND DIR NOISE: compare the result folder with the closed forms; prints PASS/FAIL lines
check() {
  python3 - "$1" "$2" "$3" "$BPFO" <<'PY'
import csv, json, math, sys
kind, d, noise, bpfo = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
T, s, sigma = 1.0 / bpfo, 0.5e-3, 600.0
fs = 65536 * bpfo / 146
out = []
def close(what, exp, got, rtol):
    ok = math.isfinite(got) and abs(got - exp) <= rtol * abs(exp)
    out.append("%s %s: expected %.12g, got %.12g (rel err %.3g, tol %.3g)" % ("PASS" if ok else "FAIL", what, exp, got, abs(got - exp) / abs(exp), rtol))
try:
    band = json.load(open(d + "/summary.json"))["analysis"]["demodulation_band"]
    rows = list(csv.reader(open(d + "/envelope_spectrum.csv")))[1:]
except Exception as e:
    print("FAIL %s: result unreadable: %s" % (kind, e)); sys.exit()
line = lambda m: (float(rows[146 * m][0]), float(rows[146 * m][1]))
if kind == "burst":
    S2, S4, N = s * math.sqrt(math.pi) / T, s * math.sqrt(math.pi / 2) / T, 2 * noise * noise
    K = (S4 + 4 * S2 * N + 2 * N * N) / (S2 + N) ** 2 - 2
    close("burst noise %g: kurtogram SK of the chosen band" % noise, K, band["kurtosis"], 1e-6 if noise == 0 else 0.01)
    fr, half = fs / 8, 3.0 / (2 * math.pi * s)  # the bursts' spectrum: f_r +- 3 std
    ok = band["chosen_by"] == "kurtogram" and band["low_hz"] <= fr - half and band["high_hz"] >= fr + half
    out.append("%s burst noise %g: the chosen band holds f_r %.1f +- %.1f Hz: got %s [%.1f, %.1f] Hz" % ("PASS" if ok else "FAIL", noise, fr, half, band["chosen_by"], band["low_hz"], band["high_hz"]))
    # the kurtogram's map (kurtogram.csv): level 0 is the real record's kurtosis,
    # E x^4 / (E x^2)^2 - 3 with E x^2 = S2/2 + v, E x^4 = 3 S4/8 + 3 S2 v + 3 v^2 (the
    # largest here, so the kurtogram picks it); the bands [0, fs/4] of level 1 and
    # [fs/12, fs/6] of level 2.585 hold the bursts: the complex-envelope K above with the
    # band's noise N / 2 and N / 6
    v = noise * noise
    K0 = (3 * S4 / 8 + 3 * S2 * v + 3 * v * v) / (S2 / 2 + v) ** 2 - 3
    Nb = N / 6
    Kb = (S4 + 4 * S2 * Nb + 2 * Nb * Nb) / (S2 + Nb) ** 2 - 2
    try:
        kg = [[float(c) for c in r] for r in list(csv.reader(open(d + "/kurtogram.csv")))[1:]]
        k0 = [r[3] for r in kg if r[0] == 0][0]
        kb = [r[3] for r in kg if abs(r[0] - (1 + math.log2(3) + 0.0) + 0.0) < 1e-9 and abs(r[1] - fs / 12) < 1e-6 * fs]
        kb = kb[0] if kb else float("nan")
        k1 = [r[3] for r in kg if r[0] == 1 and r[1] == 0][0]
    except Exception as e:
        k0 = kb = k1 = float("nan")
    close("burst noise %g: kurtogram level 0 (real record): 1.5 S4/S2^2 - 3 with noise" % noise, K0, k0, 1e-6 if noise == 0 else 0.02)
    close("burst noise %g: kurtogram band [fs/12, fs/6] at level 2.585 (complex envelope)" % noise, Kb, kb, 0.01 if noise == 0 else 0.02)
    N1 = N / 2
    K1 = (S4 + 4 * S2 * N1 + 2 * N1 * N1) / (S2 + N1) ** 2 - 2
    close("burst noise %g: kurtogram band [0, fs/4] at level 1 (complex envelope)" % noise, K1, k1, 0.01 if noise == 0 else 0.02)
    ok = abs(band["kurtogram_level"]) < 1e-12
    out.append("%s burst noise %g: the kurtogram picks level 0 (its largest SK): got level %g" % ("PASS" if ok else "FAIL", noise, band["kurtogram_level"]))
    if noise == 0:
        for m in (1, 2, 3):
            f, a = line(m)
            close("burst: line %d at %.4f Hz: 2 (s sqrt(pi)/T) exp(-(pi m s/T)^2)" % (m, f), 2 * s * math.sqrt(math.pi) / T * math.exp(-(math.pi * m * s / T) ** 2), a, 1e-6)
else:
    q = math.exp(-sigma * T)
    c = lambda m: 2 * (1 + q) / ((1 - q) * T * math.sqrt(4 * sigma ** 2 + (2 * math.pi * m / T) ** 2))
    for m in (1, 2, 3):
        f, a = line(m)
        close("resonance train: line %d at %.4f Hz" % (m, f), c(m), a, 0.015)
    close("resonance train: line 1 / line 2 (the shape of |a|^2)", c(1) / c(2), line(1)[1] / line(2)[1], 0.002)
print("\n".join(out))
PY
}
run() { # run NAME KIND NOISE [extra analyze args]
  local name=$1 kind=$2 noise=$3
  shift 3
  gen "$kind" "$noise" "$W/$name.csv"
  "$SPALL" analyze "$W/$name.csv" "${ANALYZE[@]}" "$@" --out "$W/$name" 2>"$W/$name.err"
  local rc=$?
  if [ $rc -ne 0 ]; then echo "FAIL $name: spall analyze exit $rc: $(head -c 300 "$W/$name.err")"; fail=$((fail+1)); return; fi
  while IFS= read -r l; do
    echo "$l"
    case "$l" in PASS*) pass=$((pass+1)) ;; *) fail=$((fail+1)) ;; esac
  done < <(check "$kind" "$W/$name" "$noise")
}
run burst burst 0
run burst_noise burst 0.05
run resonance resonance 0 --band 113.56:6113.56
echo "$pass passed, $fail failed"
[ $fail -eq 0 ] && [ $pass -gt 0 ]
