#!/usr/bin/env bash
# Issue 2 acceptance through the CLI's JSON: `spall freq --bearing 6002 --rpm 12000 --json`
# reproduces seed 000 Table 2 to 0.02 % (the seed, Zhao et al. 2019, rounded D to 4.76 mm), and
# `spall stiffness --bearing harris-209 --load 1000 --json` the numbers of Harris's 209
# example (Harris & Kotzalas 2006) to 4 digits; `spall static` gives Stribeck's ~5 F_r/Z with clearance.
set -u
SPALL=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$SPALL" freq --bearing 6002 --rpm 12000 --json > "$tmp/f.json" || { echo "FAIL freq exit"; echo "0 passed, 1 failed"; exit 1; }
"$SPALL" stiffness --bearing harris-209 --load 1000 --json > "$tmp/k.json" || { echo "FAIL stiffness exit"; echo "0 passed, 1 failed"; exit 1; }
"$SPALL" static --bearing 6205-2rs-jem --radial 1000 --clearance 10 --json > "$tmp/s.json" || { echo "FAIL static exit"; echo "0 passed, 1 failed"; exit 1; }
python3 - "$tmp" <<'PY'
import json, sys
d = sys.argv[1]
f = json.load(open(d + "/f.json")); k = json.load(open(d + "/k.json")); s = json.load(open(d + "/s.json"))
checks = [
    # what, expected, got, relative tolerance
    ("shaft (Hz), seed 000 Table 2", 200.0, f["shaft_hz"], 2e-4),
    ("cage FTF (Hz), seed 000 Table 2", 79.74, f["ftf_hz"], 2e-4),
    ("BPFO (Hz), seed 000 Table 2", 717.71, f["bpfo_hz"], 2e-4),
    ("BPFI (Hz), seed 000 Table 2", 1082.30, f["bpfi_hz"], 2e-4),
    ("Harris 209 K (N/m^1.5), Harris & Kotzalas 2006", 1.17412e10, k["k"], 1e-4),
    ("Harris 209 K_i (N/m^1.5)", 3.23061e10, k["k_inner"], 1e-4),
    ("Harris 209 K_o (N/m^1.5)", 3.41552e10, k["k_outer"], 1e-4),
    ("Harris 209 inner a at 1000 N (mm)", 1.5388, k["inner"]["a_m"] * 1e3, 1e-4),
    ("Harris 209 inner b at 1000 N (mm)", 0.1657, k["inner"]["b_m"] * 1e3, 3e-4),
    ("Harris 209 inner p_max at 1000 N (GPa)", 1.872, k["inner"]["p_max_pa"] * 1e-9, 3e-4),
    ("Harris 209 inner deflection at 1000 N (um)", 9.859, k["inner"]["deflection_m"] * 1e6, 1e-4),
    ("Harris 209 total approach at 1000 N (um)", 19.358, k["total_deflection_m"] * 1e6, 1e-4),
    ("Harris 209 inner kappa", 9.2849, k["inner"]["kappa"], 1e-4),
    ("Harris 209 outer kappa", 7.2951, k["outer"]["kappa"], 1e-4),
]
fails = 0
for what, exp, got, tol in checks:
    ok = abs(got - exp) <= tol * abs(exp)
    fails += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}: expected {exp}, got {got:.10g} (rel tol {tol})")
r = s["stribeck_ratio_z_qmax_over_fr"]
ok = 4.37 < r < 5.6
fails += not ok
print(f"{'PASS' if ok else 'FAIL'} Stribeck Z Q_max / F_r with 10 um clearance: expected between 4.37 (zero clearance) and about 5, got {r:.4f}")
print(f"{len(checks) + 1 - fails} passed, {fails} failed")
sys.exit(1 if fails else 0)
PY
