% The MEX interface (matlab/spall_mex.c) against the spall CLI on the same cases, in
% Octave. Run by tests/octave/run_octave.sh with SPALL_EXE set; exits non-zero on failure.
exe = getenv('SPALL_EXE');
tmp = tempname(); mkdir(tmp);
fails = 0;
function check(ok, what)
  if ok, printf('PASS %s\n', what); else, printf('FAIL %s\n', what); end
end
function d = cli_json(exe, args)
  % the top-level numbers of spall's JSON, read with str2double (Octave's jsondecode can
  % be one unit in the last place off)
  [st, out] = system(sprintf('"%s" %s', exe, args));
  if st ~= 0, error('spall %s: exit %d: %s', args, st, out); end
  d = struct();
  tok = regexp(out, '"(\w+)":\s*(-?[0-9][0-9.eE+-]*)', 'tokens');
  for k = 1:numel(tok)
    if ~isfield(d, tok{k}{1}), d.(tok{k}{1}) = str2double(tok{k}{2}); end
  end
end
% freq: the same numbers as spall freq --json
f = spall_freq('6205-2rs-jem', 1797);
w = cli_json(exe, 'freq --bearing 6205-2rs-jem --rpm 1797 --json');
ok = isequal(f.bpfo_hz, w.bpfo_hz) && isequal(f.bpfi_hz, w.bpfi_hz) && isequal(f.ftf_hz, w.ftf_hz) ...
     && isequal(f.bsf2_hz, w.bsf2_hz) && abs(f.bpfo_hz - 3.58478 * 29.95) < 1e-3;
check(ok, sprintf('spall_freq 6205 at 1797 rpm: BPFO expected %.14g (CLI), got %.14g', w.bpfo_hz, f.bpfo_hz)); fails += !ok;
f2 = spall_freq('bearing', '6205-2rs-jem', 'rpm', '29.95 Hz');
ok = isequal(f2.bpfo_hz, f.bpfo_hz); check(ok, 'name/value form with a unit (29.95 Hz = 1797 rpm)'); fails += !ok;
% simulate: the time series and summary of spall simulate
r = spall_simulate('set', {'solver.periods', 60, 'solver.transient_periods', 40});
system(sprintf('"%s" simulate --set solver.periods=60 --set solver.transient_periods=40 --no-plots --quiet --out "%s/sim"', exe, tmp));
ts = dlmread(fullfile(tmp, 'sim', 'timeseries.csv'), ',', 1, 0);
ok = isequal(r.t, ts(:, 1)) && isequal(r.outputs.x, ts(:, 2)) && isequal(r.outputs.Fx, ts(:, 8)) && strcmp(r.units.x, 'm');
check(ok, sprintf('spall_simulate: %d samples, t, x and Fx equal to timeseries.csv of the CLI', numel(r.t))); fails += !ok;
ws = jsondecode(fileread(fullfile(tmp, 'sim', 'summary.json')));
ok = isequal(r.summary.frequencies.bpfo_hz, ws.frequencies.bpfo_hz) && abs(r.summary.frequencies.bpfo_hz - 717.606) < 1e-3 ...
     && r.summary.counters.steps == 60000 && strcmp(r.summary.motion.type, ws.motion.type) ...
     && isequal(size(r.poincare.ballpass), [21 4]);
check(ok, sprintf('summary: BPFO expected 717.606, got %.3f; steps expected 60000, got %d; motion %s', ...
      r.summary.frequencies.bpfo_hz, r.summary.counters.steps, r.summary.motion.type)); fails += !ok;
% analyze: the record of the CLI's run, as an array, against spall analyze of the CSV
fs = r.summary.analysis.sample_rate_hz;
a = spall_analyze(r.outputs.ax, 'fs', fs, 'rpm', 12000, 'bearing', '6002');
system(sprintf('"%s" analyze "%s/sim/timeseries.csv" --channel ax --fs %.17g --rpm 12000 --bearing 6002 --no-plots --quiet --out "%s/ana"', exe, tmp, fs, tmp));
wa = jsondecode(fileread(fullfile(tmp, 'ana', 'summary.json')));
es = dlmread(fullfile(tmp, 'ana', 'envelope_spectrum.csv'), ',', 1, 0);
ok = strcmp(a.verdict, wa.analysis.diagnosis.verdict) && isequal(a.envelope_spectrum.ses, es(:, 2)) ...
     && isequal(a.summary.analysis.statistics.kurtosis, wa.analysis.statistics.kurtosis);
check(ok, sprintf('spall_analyze: verdict "%s" (CLI "%s"), envelope spectrum and kurtosis equal', a.verdict, wa.analysis.diagnosis.verdict)); fails += !ok;
% size: a housing-model record of a 2 mm outer-race spall (examples/housing_outer.ini), as an
% array, against spall size of its sensor.csv; within 0.3 mm of 2 mm (docs/validation.md)
src = getenv('SPALL_SOURCE');
system(sprintf('"%s" simulate "%s/examples/housing_outer.ini" --set defect.width=2mm --set output.timeseries=false --no-plots --quiet --out "%s/hs"', exe, src, tmp));
sx = dlmread(fullfile(tmp, 'hs', 'sensor.csv'), ',', 1, 0);
z = spall_size(sx(:, 2), 'fs', 25000, 'rpm', 1797, 'bearing', '6205-2rs-jem', 'race', 'outer');
system(sprintf('"%s" size "%s/hs/sensor.csv" --channel a_sensor --rpm 1797 --bearing 6205-2rs-jem --race outer --no-plots --quiet --out "%s/sz"', exe, tmp, tmp));
wz = jsondecode(fileread(fullfile(tmp, 'sz', 'summary.json')));
ok = z.estimated && strcmp(z.outcome, 'estimate') && abs(z.width_mm - wz.size.width_mm) < 1e-6 && abs(z.width_mm - 2.0) <= 0.3 ...
     && numel(z.averaged_event.t) > 100;
check(ok, sprintf('spall_size: width expected %.4f mm (CLI; 2 mm +- 0.3 mm), got %.4f mm', wz.size.width_mm, z.width_mm)); fails += !ok;
% sweep
s = spall_sweep('param', 'operating.speed=11000rpm:12000rpm:500rpm', ...
                'set', struct('solver', struct('periods', 60, 'transient_periods', 40)), 'threads', 1);
rpm = s.points.operating_speed' * 60 / (2 * pi);
ok = max(abs(rpm - [11000 11500 12000])) < 1e-9 && s.summary.n_done == 3;
check(ok, sprintf('spall_sweep: speeds expected 11000 11500 12000 rpm, got %s', mat2str(rpm, 8))); fails += !ok;
% errors: MATLAB errors with spall's message
try
  spall_simulate('set', {'operating.speed', 9000}); ok = false;
catch err
  ok = strcmp(err.identifier, 'spall:input') && ~isempty(strfind(err.message, 'give the unit'));
end
check(ok, 'a bare --set speed is a spall:input error carrying spall''s message'); fails += !ok;
try
  spall_freq('no-such-bearing', 100); ok = false;
catch err
  ok = strcmp(err.identifier, 'spall:input') && ~isempty(strfind(err.message, 'no-such-bearing'));
end
check(ok, 'an unknown bearing is a spall:input error naming it'); fails += !ok;
confirm_recursive_rmdir(false); rmdir(tmp, 's');
printf('octave: %d failed\n', fails);
exit(fails > 0);
