% spall from Octave (or MATLAB): seed 000 (Zhao, Yin & Wang, J. Mech. Sci. Technol. 33
% (2019) 2511), Figs. 5 and 13(c): the orbit, the Poincare map and the spectrum of the
% SKF 6002 rotor at 12000 rpm with a 2 mm outer-race defect at 0 deg. The paper reports a
% larger, more complex orbit than with the inner-race defect, and f_i, f_c and
% low-frequency content in the spectrum besides the varying-compliance frequency
% f_vc = BPFO = 717.6 Hz.
%
% Build the MEX functions first (matlab/build_octave.sh build), then, from the source tree:
%   octave --eval "addpath([pwd '/build/matlab']); run('examples/octave_seed000_outer_2mm.m')"
% Writes seed000_outer_2mm_octave.png into the current folder.
here = fileparts(mfilename('fullpath'));
r = spall_simulate(fullfile(here, 'seed000_outer_2mm.ini'));
fs = 1 / r.summary.run.sample_interval_s;
x = r.outputs.x; y = r.outputs.y;
f_vc = r.summary.frequencies.bpfo_hz;
printf('%d samples at %.0f Hz; motion: %s (%s)\n', numel(x), fs, r.summary.motion.type, r.summary.motion.reason);
printf('varying-compliance frequency f_vc = BPFO = %.3f Hz, cage %.3f Hz, shaft %.1f Hz\n', ...
       f_vc, r.summary.frequencies.ftf_hz, r.summary.frequencies.shaft_hz);
n = numel(x);
X = abs(fft((x - mean(x)) .* hanning(n))) / sum(hanning(n)) * 2;
f = (0:n-1)' * fs / n;
keep = f <= 3000;
figure('visible', 'off', 'position', [0 0 720 600]);
subplot(2, 2, 1); plot(x * 1e6, y * 1e6); axis equal; grid on;
xlabel('x (um)'); ylabel('y (um)'); title('orbit (seed 000 Fig. 5)');
subplot(2, 2, 2); p = r.poincare.ballpass; plot(p(:, 1) * 1e6, p(:, 2) * 1e6, '.'); grid on;
xlabel('x (um)'); ylabel('y (um)'); title('Poincare map, ball pass');
subplot(2, 1, 2); semilogy(f(keep), X(keep)); grid on; hold on;
yl = ylim(); plot([f_vc f_vc], yl, 'r--'); hold off;
xlabel('frequency (Hz)'); ylabel('|X| (m)'); title('spectrum of x (seed 000 Fig. 13(c)); dashed: f_{vc}');
% run() works in the script's folder: write into the folder Octave was started from
out = fullfile(getenv('PWD'), 'seed000_outer_2mm_octave.png');
if isempty(getenv('PWD')), out = 'seed000_outer_2mm_octave.png'; end
print('-dpng', '-r100', out);
printf('wrote %s\n', out);
