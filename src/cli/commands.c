/* spall CLI: the one table of subcommands (feeds dispatch and `spall --help`). */
#include "cli/cli.h"
#include "sweep/cli_impl.h"


const cli_command cli_commands[] = {
    {"bearings", "list the built-in bearing catalogue with sources",
     "usage: spall bearings [--json]\n\n"
     "Lists every catalogue bearing: kind, rows, elements, element and pitch diameter, contact\n"
     "angle and the source of its internal geometry. Values that were inferred or chosen rather\n"
     "than published are flagged; --json gives them in \"notes\".\n",
     "--json",
     cmd_bearings},
    {"freq", "characteristic frequencies (FTF, BPFO, BPFI, BSF, 2xBSF)",
     "usage: spall freq [--bearing NAME [--catalogue FILE]] --rpm N [--outer-rpm N] [--contact-angle DEG]\n"
     "                  [--json]\n"
     "       spall freq --geometry z=Z,d=LEN,D=LEN[,angle=ANG] --rpm N [--outer-rpm N] [--json]\n"
     "       spall freq --orders bpfo=X,bpfi=X,bsf=X,ftf=X --rpm N [--json]\n"
     "       spall freq --elements Z --element-diameter MM --pitch-diameter MM [--contact-angle DEG]\n"
     "                  --rpm N [--outer-rpm N] [--json]\n"
     "       spall freq [--bearing NAME] --train-speed KMH --wheel-radius M [--json]\n\n"
     "Pure-rolling frequencies (Harris & Kotzalas, Rolling Bearing Analysis, 5th ed. 2006) for an\n"
     "inner ring at --rpm and an outer\n"
     "ring at --outer-rpm (default 0), or the railway form with the axle frequency\n"
     "v / (2 pi R). --bearing defaults to 6002; --elements, --element-diameter and --pitch-diameter\n"
     "give your own geometry instead (contact angle 0 unless --contact-angle).\n"
     "--geometry gives it in one list: z elements, element diameter d, pitch diameter D and\n"
     "contact angle (default 0), with units as in case files (z=9,d=7.94mm,D=39.04mm,angle=0deg).\n"
     "--orders gives the fault frequencies as multiples of the shaft speed, as bearing makers\n"
     "publish them (2xBSF = 2 bsf). --catalogue FILE is a user catalogue ([NAME] sections with\n"
     "the case-file [bearing] keys and a source; docs/case-format.md); --bearing looks there\n"
     "first. --geometry, --orders and --bearing exclude each other.\n\n"
     "JSON keys: bearing, bearing_source (--geometry, --orders), contact_angle_deg, shaft_hz, outer_hz, ftf_hz, bpfo_hz, bpfi_hz,\n"
     "bsf_hz, bsf2_hz, orders{ftf,bpfo,bpfi,bsf,bsf2} (multiples of the relative shaft rate).\n",
     "--bearing= --geometry= --orders= --catalogue= --rpm= --outer-rpm= --contact-angle= --elements= --element-diameter= --pitch-diameter= --train-speed= --wheel-radius= --json",
     cmd_freq},
    {"stiffness", "Hertz / line-contact stiffness, contact size and pressure",
     "usage: spall stiffness [--bearing NAME] [--law NAME] [--contact-angle DEG] [--load N] [--json]\n\n"
     "Contact constants from the bearing geometry (Hertz theory as in Harris & Kotzalas 2006 ch. 6;\n"
     "Brewe & Hamrock 1977; Hamrock & Brewe 1983; Palmgren 1959 for line contact): per-race K_i,\n"
     "K_o and the combined K (Q = K delta^n), with the curvature sums, ellipticity and elliptic\n"
     "integrals; with --load, the semi-axes, maximum pressure and deflection at that element\n"
     "load. Laws: hertz (exact, default for balls), hamrock-brewe-1983, brewe-hamrock-1977,\n"
     "palmgren (rollers), trb-row (tapered).\n\n"
     "JSON keys: bearing, law, line_contact, exponent, contact_angle_deg, reduced_modulus_pa,\n"
     "k_inner, k_outer, k, k_unit, inner{...}, outer{...} (gamma, sum_rho_per_m, f_rho, rx_m, ry_m,\n"
     "kappa, ellip_K, ellip_E, delta_star, a_star, b_star, k_n_per_m1_5, and with --load: load_n,\n"
     "a_m, b_m, p_max_pa, deflection_m), load_n, total_deflection_m.\n",
     "--bearing= --law= --contact-angle= --load= --json",
     cmd_stiffness},
    {"static", "quasi-static load distribution (element loads, load zone)",
     "usage: spall static [--bearing NAME] --radial N [--axial N] [--load-angle DEG]\n"
     "                    [--clearance UM] [--stiffness K] [--phase DEG] [--json]\n\n"
     "Solves the rigid-ring equilibrium (Jones/Harris for balls, with the contact angle changing\n"
     "under axial load; line contact for rollers): inner-ring displacement, every element's\n"
     "deflection, load and contact angle, the largest load and the load-zone extent.\n"
     "--clearance overrides the radial gap per element (um), --stiffness the contact constant,\n"
     "--phase the azimuth of element 1.\n\n"
     "JSON keys: bearing, radial_load_n, axial_load_n, clearance_m, k, exponent, x_m, y_m, z_m,\n"
     "q_max_n, q_max_element, loaded_elements, load_zone_half_angle_deg,\n"
     "stribeck_ratio_z_qmax_over_fr, elements[{index,row,azimuth_deg,deflection_m,load_n,\n"
     "contact_angle_deg}].\n",
     "--bearing= --radial= --axial= --load-angle= --clearance= --stiffness= --phase= --json",
     cmd_static},
    {"list", "the registries: models, integrators, contact laws, profiles, ...",
     "usage: spall list [models|integrators|contact-laws|profiles|drops|traction|windows|plots] [--json]\n\n"
     "Lists what can be chosen by name in a case file: [rotor] model, [solver] integrator,\n"
     "[bearing] contact_law, [defect] profile and drop, traction curves, spectral windows and\n"
     "plot types. JSON: an array of {kind, name, doc}.\n",
     "--json",
     cmd_list},
    {"case", "case-file keys, the default case, and checks",
     "usage: spall case --explain | --markdown | --default | --check FILE [--set k=v ...]\n"
     "                  | --echo FILE [--set k=v ...]\n\n"
     "--explain   every key: type, unit, default, valid range and meaning\n"
     "--markdown  the same as docs/case-format.md\n"
     "--default   the built-in default case (seed 000 SKF 6002 at 12000 rpm, 1 mm outer defect)\n"
     "--check     parse and validate FILE (bearing, model and solver set-up included)\n"
     "--echo      print the effective case (every key, in SI, with its unit)\n",
     "--explain --markdown --default --check= --echo= --set=*",
     cmd_case},
    {"simulate", "simulate a case: time series, summary.json, plots, report.html",
     "usage: spall simulate [CASE.ini] [--set section.key=value ...] [--out DIR] [--force]\n"
     "                      [--no-plots] [--no-js] [--json] [--quiet]\n\n"
     "Simulates the case (with no CASE, the built-in default: seed 000's SKF 6002 at 12000 rpm\n"
     "with a 1 mm outer-race defect) and writes into DIR (default spall-out):\n"
     "  timeseries.csv, timeseries.mat   every model output on the sample grid (names, units)\n"
     "  poincare_<section>.csv           Poincare points of each section (ballpass, shaft, ...)\n"
     "  summary.json                     case echo, frequencies, counters, statistics, Poincare\n"
     "                                   points, motion type, analysis (written last)\n"
     "  *.png, *.svg, report.html        figures and the one-page report (unless --no-plots);\n"
     "                                   its plots are interactive (zoom, readout, fault-\n"
     "                                   frequency layers); --no-js: static figures, no script\n\n"
     "An existing non-empty DIR is refused unless --force. Bad input is reported before any\n"
     "file is written (exit 2); a run that fails leaves no files (exit 1). SIGINT/SIGTERM stop\n"
     "cleanly with a result marked \"partial\": true (exit 1). --json prints summary.json.\n"
     "Keys: spall case --explain; format: docs/case-format.md.\n",
     "--set=* --out|-o= --force --no-plots --no-js --json --quiet|-q",
     cmd_simulate},
    {"analyze", "envelope analysis and fault diagnosis of a record",
     "usage: spall analyze INPUT --bearing NAME [--catalogue FILE] [--rpm N|estimate] [--fs HZ]\n"
     "                     [--channel VAR] [--tach CHANNEL --ppr N | --speed-profile FILE]\n"
     "                     [--out DIR] [--band LO:HI] [--tolerance PCT]\n"
     "                     [--no-prewhiten] [--force]\n"
     "                     [--method kurtogram,cpw,benchmark|all] [--floor DB]\n"
     "                     [--no-plots] [--no-js] [--json] [--quiet]\n"
     "       spall analyze INPUT --geometry z=Z,d=LEN,D=LEN[,angle=ANG] | --orders bpfo=X,bpfi=X,bsf=X,ftf=X\n"
     "                     [the options above]\n"
     "       spall analyze --batch MANIFEST.csv --out DIR [--threads N] [--resume] [--force]\n"
     "                     [the options above]\n\n"
     "The bearing: --bearing NAME (the built-in catalogue, `spall bearings`, or first the user\n"
     "catalogue --catalogue FILE), --geometry (elements z, element diameter d, pitch diameter D,\n"
     "contact angle, units as in case files) or --orders (fault frequencies as multiples of the\n"
     "shaft speed, as makers publish them; 2xBSF = 2 bsf); one of the three.\n"
     "--batch: the records of a CSV manifest (columns file, channel, fs, rpm, bearing,\n"
     "geometry, orders, label), each run as above into DIR/NNN-NAME; one table batch.csv,\n"
     "batch.json and, with labels, confusion.csv (docs/parts/io.md, \"A whole data set\"). Records run\n"
     "in --threads N threads (default: OMP_NUM_THREADS or all cores); the table is in manifest\n"
     "order. --resume continues a batch stopped or killed (records with a summary.json are\n"
     "kept; DIR/manifest.json holds the manifest's hash and options: a change is refused).\n"
     "\nINPUT is CSV (column by name or number; a t/time column gives fs), WAV or any libsndfile\n"
     "format (channel number), a MATLAB .mat (variable such as X105_DE_time, or a struct field\n"
     "bearing.gs with the rate in bearing.sr), or a spall result folder (timeseries.csv; the\n"
     "bearing and speed are taken from its summary.json). --rpm defaults to the file's own\n"
     "speed (CWRU X<nnn>RPM) when it has one; --fs to the file's rate; either given against\n"
     "the file's own (--rpm > 1 % off, --fs off a WAV/CSV/.mat rate) warns on stderr. The\n"
     "shaft speed estimated from the spectrum (harmonic sum within +-3 %) is in summary.json\n"
     "(analysis.shaft_speed_estimate_rpm); --rpm estimate uses it.\n"
     "--tach CHANNEL --ppr N (pulses per revolution) or --speed-profile FILE (time_s,rpm\n"
     "rows): computed order tracking, order-domain envelope spectrum and diagnosis too.\n\n"
     "Procedure: the three methods of Smith & Randall's CWRU benchmark (MSSP 64-65, 2015),\n"
     "each a squared-envelope spectrum above a high-pass at 5 x the largest fault frequency:\n"
     "'kurtogram' (band of Antoni's fast kurtogram, or --band), 'cpw' (cepstral pre-whitening,\n"
     "whole band; --no-prewhiten leaves it out) and 'benchmark' (the parts periodic at the\n"
     "shaft, cage and ball-pass periods and every other discrete line removed first, then the\n"
     "kurtogram band). In each, FTF, BPFO, BPFI (with shaft sidebands) and 2xBSF (with BSF and\n"
     "cage sidebands) lines are searched within --tolerance (default 2 %) of the kinematic\n"
     "values; a family's lines are pooled into the probability that noise alone gives them\n"
     "(Fisher's method over CFAR line tests) and graded clear (p < 1e-4, the lines found,\n"
     "modulation depth >= 0.05), weak (p < 0.01) or absent. The benchmark method decides; a\n"
     "family clear only before the periodic parts are removed is reported periodic, not fault\n"
     "evidence. 'confident': clear in >= 2 methods and no rival. --method runs only those\n"
     "named (without benchmark, nothing can be found periodic). An instrument floor of white\n"
     "noise --floor dB (default 70, 0: none) below the record's rms is added first, so that\n"
     "a noise-free simulation's round-off is never taken for a line. A cage-rate (FTF) family\n"
     "points to a rolling element unless an FTF line stands in the raw spectrum.\n"
     "Writes spectrum.csv, envelope_spectrum.csv, kurtogram.csv, figures, report.html and\n"
     "summary.json (docs/schema/analyze.schema.json) into DIR (default spall-analysis).\n"
     "report.html's spectra and kurtogram are interactive; --no-js writes it with the static\n"
     "figures only (no script).\n",
     "--batch= --threads= --resume --bearing= --geometry= --orders= --catalogue= --rpm= --fs= --channel= --tach= --ppr= --speed-profile= --out|-o= --band= --tolerance= --method= --floor= --no-prewhiten --force --no-plots --no-js --json --quiet|-q",
     cmd_analyze},
    {"size", "defect (spall) width from a record: entry-exit separation of the averaged pass",
     "usage: spall size INPUT --bearing NAME [--catalogue FILE] [--rpm N] [--fs HZ] [--channel VAR]\n"
     "                  [--race outer|inner|auto] [--band LO:HI] [--match housing] [--out DIR] [--force]\n"
     "                  [--no-plots] [--json] [--quiet]\n"
     "       spall size INPUT --geometry z=Z,d=LEN,D=LEN[,angle=ANG] [the options above]\n\n"
     "Estimates the width of an outer- or inner-race spall (Sawalhi & Randall 2011, MSSP 25:\n"
     "846-870): the diagnosis of spall analyze names the fault family and its demodulation band\n"
     "(or --band); the passes are averaged over the measured fault period, each re-aligned on\n"
     "its exit (cross-correlation of the band's squared envelope within +-10 % of a period);\n"
     "the exit is the peak of the averaged squared envelope, the entry the extremum of the\n"
     "derivative of the averaged low band (fault frequency .. min(fs/20, band low edge / 2)),\n"
     "the exit's own low-band pulse removed, of the sign opposite to that pulse, in the half\n"
     "period before it. The width is\n"
     "W = v_rel dt, v_rel = 2 pi R f_fault / Z with R = (d_m + D)/2 (outer) or (d_m - D)/2\n"
     "(inner): the arc length on the race, as the simulations define it. Uncertainty: the\n"
     "standard error and interquartile range of dt over 8 blocks of passes. --race defaults to\n"
     "the diagnosis' verdict. INPUT, --fs, --rpm, --channel and the bearing options are as in\n"
     "spall analyze (--orders is refused: the width needs the geometry).\n\n"
     "It refuses, with the reason, when the race's family is not clear (outcome 'fault not\n"
     "clear'), when the entry is under 3 standard errors of the average or the blocks' dt has\n"
     "a standard error over half of dt ('no double event'),\n"
     "when dt is under the low band's resolution (the main lobe of its impulse response,\n"
     "size.resolution_ms) or 2 samples, or the entry sits at the edge of the search ('out of\n"
     "range'),\n"
     "with fewer than 16 passes ('too few passes'), or for a rolling-element or cage verdict\n"
     "('not supported'). A refusal is a result: exit 0, summary.json size.estimated = false.\n"
     "Bad input: exit 2. Writes into DIR (default spall-size): summary.json (keys: input,\n"
     "bearing, frequencies, diagnosis{verdict, evidence}, size{estimated, outcome, reason, race,\n"
     "width_mm, width_se_mm, width_iqr_mm, dt_ms, dt_se_ms, dt_iqr_ms, t_entry_ms, t_exit_ms,\n"
     "entry_snr, resolution_ms, v_rel_m_per_s, race_radius_mm, f_kinematic_hz, f_ses_hz, f_fault_hz,\n"
     "exit_scatter_rms_ms, passes, blocks, block_dt_ms[], bands{...}}), averaged_event.csv\n"
     "(t, squared envelope, low band and its derivative of the averaged pass) and the figure\n"
     "averaged_event.png/.svg with the entry and exit marked, and report.html.\n\n"
     "--match housing runs the housing model (the built-in --bearing, the record's speed and\n"
     "rate, 500 N, 1 % slip, the example cases' pedestal and 4624 Hz resonator: all chosen) with\n"
     "the estimated width (1 mm when refused), and fits the width: 37 widths 0.4-2.2 x\n"
     "the estimate (steps of 0.05 x), then GSL's Brent minimiser (at most 8 steps) of the mean\n"
     "squared difference between the record's and the simulation's averaged pass (squared\n"
     "envelope and low band, each normalised, exits aligned). summary.json match{model, width_mm, initial_width_mm,\n"
     "misfit, grid_lo_mm, grid_hi_mm, at_grid_edge, simulations, simulated_estimate_mm, ...},\n"
     "match_event.csv and the figure match_event.png/.svg (both passes overlaid).\n",
     "--bearing= --geometry= --orders= --catalogue= --rpm= --fs= --channel= --race= --band= --match= --out|-o= --force --no-plots --json --quiet|-q",
     cmd_size},
    {"plot", "re-render the figures and report.html of a result folder",
     "usage: spall plot DIR [--formats png,svg,pdf|all] [--no-js]\n\n"
     "Redraws every figure of a result folder written by spall simulate or spall analyze from\n"
     "its saved results (summary.json, timeseries, poincare_*, spectrum, envelope_spectrum,\n"
     "kurtogram) and writes report.html again; for a spall sweep folder, the bifurcation and\n"
     "RMS figures from its point records. Default formats: png,svg. Figures are drawn\n"
     "with PLplot (PNG and PDF through cairo, SVG with text as text). report.html shows the\n"
     "spectra, time histories, orbits, Poincare maps, kurtogram and bifurcation diagram as\n"
     "interactive plots (zoom, cursor readout, fault-frequency layers; uPlot, embedded);\n"
     "--no-js writes it with the static figures only (no script).\n",
     "--formats= --no-js",
     cmd_plot},
    {"sweep", "parameter sweeps: bifurcation diagrams, RMS, motion type; threads, resume, shards",
     spall_sweep_usage, "--param=* --set=* --out|-o= --section= --freq-output= --freqs= --threads= --shard= --lyapunov-periods= --continuation --lyapunov --resume --force --no-plots --no-js --quiet|-q",
     cmd_sweep},
    {"merge", "merge the shard folders of one sweep into one result",
     "usage: spall merge DIR1 DIR2 ... --out DIR [--force] [--no-plots] [--no-js] [--quiet]\n", "--out|-o= --force --no-plots --no-js --quiet|-q",
     cmd_merge},
};

const size_t cli_n_commands = sizeof cli_commands / sizeof cli_commands[0];
