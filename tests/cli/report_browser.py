#!/usr/bin/env python3
"""Drive headless Chromium through the DevTools protocol (over --remote-debugging-pipe, so
only the Python standard library is needed) on a spall report.html opened from disk, with
the network switched off, and check the interactive plots like a user would:

  * the page loads with no console error, no uncaught exception and no request other
    than file:// (a probe console.error proves that errors are seen);
  * every plot rendered (body data-plots="ok", one uPlot canvas per plot, each with ink);
  * a box zoom (a real mouse drag) on the envelope spectrum changes the x range to the
    dragged one, the wheel zooms in about the pointer, a double-click restores the view;
  * with the pointer on BPFO, the readout's peak frequency is within one bin of BPFO
    (summary.json's kinematic value) and equals the bin of the largest value near it;
  * dragging the harmonic cursor's 2nd line to 2 x BPFO sets its fundamental to BPFO;
  * the log/linear toggle switches the y scale's distribution;
  * a sweep report: the bifurcation diagram zooms, and a click on a point shows that
    point's motion label, its Poincare section, its spectral lines and its amplitude
    spectrum, an interactive lines plot whose bin count is SPALL_SWEEP_SPECTRUM_ORDERS x
    the steady-state periods + 1 (from manifest.json's case) and whose readout peak at the
    point's strongest line (sweep.csv f1_hz) is within one bin of it; the spectrum zooms,
    its log/linear toggle works and a double-click resets it;
  * print media and a page without JavaScript show the static PNG figures instead;
  * --perf: a 2^20-point spectrum and a 181 x 500-point bifurcation diagram pan in under
    PAN_MS per step.

Usage: report_browser.py CHROMIUM REPORT.html SUMMARY.json [--sweep] [--perf]
Prints PASS/FAIL lines; exit 0 all passed, 1 a check failed, 77 Chromium missing."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands in) and 4 (replies out)."""

    def __init__(self, chromium, profile):
        r_in, w_in = os.pipe()    # we write commands, chromium reads fd 3
        r_out, w_out = os.pipe()  # chromium writes fd 4, we read
        def child_fds():
            os.dup2(r_in, 3)
            os.dup2(w_out, 4)
        args = [chromium, '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic',
                '--no-first-run', '--disable-background-networking', '--disable-component-update',
                '--disable-sync', '--disable-dev-shm-usage', '--remote-debugging-pipe',
                '--user-data-dir=' + profile, '--window-size=1280,1000', 'about:blank']
        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(r_in)
        os.close(w_out)
        self.w = os.fdopen(w_in, 'wb', buffering=0)
        self.r = os.fdopen(r_out, 'rb', buffering=0)
        self.buf = b''
        self.next_id = 0
        self.events = []
        self.session = None

    def _read_msg(self, deadline):
        import select
        while b'\0' not in self.buf:
            left = deadline - time.time()
            if left <= 0:
                raise TimeoutError('no reply from chromium')
            rd, _, _ = select.select([self.r], [], [], left)
            if rd:
                chunk = os.read(self.r.fileno(), 1 << 20)
                if not chunk:
                    raise EOFError('chromium closed the pipe')
                self.buf += chunk
        msg, self.buf = self.buf.split(b'\0', 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout=30):
        self.next_id += 1
        m = {'id': self.next_id, 'method': method, 'params': params or {}}
        if session and self.session:
            m['sessionId'] = self.session
        self.w.write(json.dumps(m).encode() + b'\0')
        deadline = time.time() + timeout
        while True:
            r = self._read_msg(deadline)
            if r.get('id') == self.next_id:
                if 'error' in r:
                    raise RuntimeError('%s: %s' % (method, r['error']))
                return r.get('result', {})
            self.events.append(r)

    def pump(self, seconds):
        deadline = time.time() + seconds
        try:
            while True:
                self.events.append(self._read_msg(deadline))
        except TimeoutError:
            pass

    def eval(self, expr):
        r = self.call('Runtime.evaluate', {'expression': expr, 'returnByValue': True,
                                           'awaitPromise': True})
        if 'exceptionDetails' in r:
            raise RuntimeError('evaluate %s: %s' % (expr[:60], r['exceptionDetails']))
        return r['result'].get('value')

    def mouse(self, kind, x, y, button='left', **kw):
        p = {'type': kind, 'x': x, 'y': y, 'button': button}
        p.update(kw)
        self.call('Input.dispatchMouseEvent', p)

    def close(self):
        try:
            self.call('Browser.close', session=False, timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


passed = failed = 0


def check(what, cond, detail=''):
    global passed, failed
    if cond:
        passed += 1
        print('PASS', what)
    else:
        failed += 1
        print('FAIL', what, detail)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    chromium, page, summary = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    sweep = '--sweep' in sys.argv[4:]
    if not chromium or not os.access(chromium, os.X_OK):
        print('SKIP report in headless Chromium: chromium not installed '
              '(scripts/install-deps.sh installs Debian\'s chromium)')
        return 77
    S = json.load(open(summary))
    profile = tempfile.mkdtemp(prefix='spall-chromium-')
    b = Browser(chromium, profile)
    try:
        t0 = time.time()
        tgt = b.call('Target.createTarget', {'url': 'about:blank'}, session=False)
        b.session = b.call('Target.attachToTarget', {'targetId': tgt['targetId'], 'flatten': True},
                           session=False)['sessionId']
        for m in ('Runtime.enable', 'Log.enable', 'Page.enable', 'Network.enable'):
            b.call(m)
        b.call('Network.emulateNetworkConditions', {'offline': True, 'latency': 0,
                                                    'downloadThroughput': -1, 'uploadThroughput': -1})
        b.call('Emulation.setDeviceMetricsOverride', {'width': 1280, 'height': 1000,
                                                      'deviceScaleFactor': 1, 'mobile': False})
        b.call('Page.navigate', {'url': 'file://' + page})
        state = None
        for _ in range(600):  # up to a minute on a busy machine
            state = b.eval('document.readyState + " " + (document.body ? '
                           'document.body.getAttribute("data-plots") : "")')
            if state and state.split(' ')[0] == 'complete' and state.split(' ')[1] != 'pending':
                break
            time.sleep(0.1)
        b.pump(0.5)
        print('page loaded in %.2f s: %s' % (time.time() - t0, state))
        expected = int(b.eval('document.body.getAttribute("data-plots-expected")') or 0)
        rendered = b.eval('document.body.getAttribute("data-plots-rendered")')
        check('data-plots="ok" (got %s; error: %s)' % (
            b.eval('document.body.getAttribute("data-plots")'),
            b.eval('document.body.getAttribute("data-plots-error")')),
            b.eval('document.body.getAttribute("data-plots")') == 'ok')
        check('plots rendered: expected %d, got %s' % (expected, rendered),
              expected > 0 and str(expected) == rendered)
        # every plot: one canvas of the plot's size, with ink (non-white pixels)
        ink = b.eval('''spallPlots.map(function (p) {
            var c = p.u.root.querySelector("canvas"), g = c.getContext("2d");
            var d = g.getImageData(0, 0, c.width, c.height).data, k = 0;
            for (var i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) k++;
            return [p.figure, c.width, c.height, k];
        })''')
        for fig, w, h, k in ink:
            check('plot of figure %d drew ink: %d dark pixels on %dx%d' % (fig, k, w, h), w > 100 and h > 100 and k > 500)
        shots = os.environ.get('SPALL_SCREENSHOTS')  # for a person: one PNG per plot
        screenshots(b, shots, len(ink), 'plot')
        if sweep:
            sweep_checks(b, S, summary)
        else:
            spectrum_checks(b, S)
        screenshots(b, shots, len(ink), 'after')
        if '--perf' in sys.argv[4:]:
            perf_checks(b)
        # print: the static pictures, not the canvases
        b.call('Emulation.setEmulatedMedia', {'media': 'print'})
        shown = b.eval('''[getComputedStyle(document.querySelector("figure.live .static")).display,
                           getComputedStyle(document.querySelector("figure.live .iplot")).display]''')
        b.call('Emulation.setEmulatedMedia', {'media': ''})
        check('print shows the static figure and hides the plot (display %s)' % shown, shown == ['block', 'none'])
        # console: a probe error must be seen, then nothing else may have been reported
        b.eval('console.error("spall-probe-error")')
        b.pump(0.3)
        errors, probe, requests = [], False, []
        for e in b.events:
            m, p = e.get('method'), e.get('params', {})
            if m == 'Runtime.consoleAPICalled' and p.get('type') in ('error', 'assert'):
                text = ' '.join(str(a.get('value', a.get('description', ''))) for a in p.get('args', []))
                if 'spall-probe-error' in text:
                    probe = True
                else:
                    errors.append(text)
            elif m == 'Runtime.exceptionThrown':
                errors.append(json.dumps(p.get('exceptionDetails', {}))[:400])
            elif m == 'Log.entryAdded' and p.get('entry', {}).get('level') == 'error':
                errors.append(p['entry'].get('text', ''))
            elif m == 'Network.requestWillBeSent':
                url = p.get('request', {}).get('url', '')
                if not url.startswith('file://') and not url.startswith('data:') and url != 'about:blank':
                    requests.append(url)
        check('the console probe error was caught (the listener works)', probe)
        check('no console error or exception (got %d: %s)' % (len(errors), errors[:3]), not errors)
        check('no request other than file:// (got %s)' % requests[:3], not requests)
        # without JavaScript: the static pictures, and no plot host in the way
        b.call('Emulation.setScriptExecutionDisabled', {'value': True})
        b.call('Page.reload', {'ignoreCache': True})
        time.sleep(0.3)
        for _ in range(300):
            if b.eval('document.readyState') == 'complete':
                break
            time.sleep(0.1)
        nojs = b.eval('''(function () { var f = document.querySelectorAll("figure"), s = 0, l = 0, i = 0, img = 0;
            for (var k = 0; k < f.length; k++) { var st = f[k].querySelector(".static"), ip = f[k].querySelector(".iplot");
                if (st && getComputedStyle(st).display !== "none") s++; if (ip) { i++; if (getComputedStyle(ip).display !== "none") l++; } }
            var im = document.images; for (var j = 0; j < im.length; j++) if (im[j].complete && im[j].naturalWidth > 0) img++;
            return [f.length, s, i, l, img, im.length]; })()''')
        check('without JavaScript: %d of %d figures static, %d plot hosts all hidden (%d shown), images %d/%d loaded' % (
            nojs[1], nojs[0], nojs[2], nojs[3], nojs[4], nojs[5]),
            nojs[0] > 0 and nojs[1] == nojs[0] and nojs[3] == 0 and nojs[4] == nojs[5])
    finally:
        b.close()
        shutil.rmtree(profile, ignore_errors=True)
    print('%d passed, %d failed' % (passed, failed))
    return 1 if failed else 0


def screenshots(b, folder, n, tag):
    if not folder:
        return
    import base64
    os.makedirs(folder, exist_ok=True)
    for i in range(n):
        r = b.eval('(function(){var r=spallPlots[%d].host.parentNode.getBoundingClientRect();'
                   'return [r.left+scrollX,r.top+scrollY,r.width,r.height];})()' % i)
        png = b.call('Page.captureScreenshot', {'format': 'png', 'captureBeyondViewport': True,
                     'clip': {'x': r[0], 'y': r[1], 'width': r[2], 'height': r[3], 'scale': 1}})
        open(os.path.join(folder, '%s%d.png' % (tag, i)), 'wb').write(base64.b64decode(png['data']))


def find_plot(b, title_part):
    """Index in spallPlots of the plot whose figure caption contains title_part."""
    return b.eval('''spallPlots.findIndex(function (p) {
        var c = p.host.parentNode.querySelector("figcaption");
        return c && c.textContent.indexOf(%s) >= 0; })''' % json.dumps(title_part))


def plot_geom(b, k):
    return b.eval('''(function () { var p = spallPlots[%d], r = p.u.over.getBoundingClientRect();
        return {left: r.left, top: r.top, width: r.width, height: r.height,
                x: p.u.scales.x.min, X: p.u.scales.x.max, y: p.u.scales.y.min, Y: p.u.scales.y.max}; })()''' % k)


def to_px(b, k, xv, yv=None):
    return b.eval('''(function () { var p = spallPlots[%d], r = p.u.over.getBoundingClientRect();
        return [r.left + p.u.valToPos(%r, "x"), %s]; })()''' % (
        k, xv, 'r.top + r.height / 2' if yv is None else 'r.top + p.u.valToPos(%r, "y")' % yv))


def drag(b, a, y, z, dy, steps, pause):
    """A real horizontal mouse drag: press at (a, y), move in `steps` steps to x = z at
    y + dy, release there, and let the page react for `pause` seconds."""
    b.mouse('mouseMoved', a, y)
    b.mouse('mousePressed', a, y, clickCount=1, buttons=1)
    for i in range(1, steps + 1):
        b.mouse('mouseMoved', a + (z - a) * i / steps, y + dy, buttons=1)
    b.mouse('mouseReleased', z, y + dy, clickCount=1)
    time.sleep(pause)


def scroll_to(b, k):
    b.eval('spallPlots[%d].u.root.scrollIntoView({block: "center"})' % k)
    time.sleep(0.1)


def spectrum_checks(b, S):
    bpfo = S['frequencies']['bpfo_hz']
    k = find_plot(b, 'Squared-envelope spectrum')
    check('the envelope spectrum is interactive (plot index %s)' % k, k is not None and k >= 0)
    if k is None or k < 0:
        return
    scroll_to(b, k)
    df = b.eval('spallPlots[%d].spec.dx' % k)
    g0 = plot_geom(b, k)
    print('envelope spectrum: bin %.6g Hz, x range %.6g..%.6g Hz' % (df, g0['x'], g0['X']))
    # box zoom: a real drag from 0.8 BPFO to 1.25 BPFO
    a, y = to_px(b, k, 0.8 * bpfo)
    z, _ = to_px(b, k, 1.25 * bpfo)
    drag(b, a, y, z, dy=5, steps=10, pause=0.2)
    g1 = plot_geom(b, k)
    tol = 2 * (g0['X'] - g0['x']) / g0['width']  # two pixels of the old range
    check('box zoom: x range %.6g..%.6g Hz, dragged %.6g..%.6g Hz (+-%.3g)' % (
        g1['x'], g1['X'], 0.8 * bpfo, 1.25 * bpfo, tol),
        abs(g1['x'] - 0.8 * bpfo) < tol and abs(g1['X'] - 1.25 * bpfo) < tol)
    # the readout with the pointer on BPFO
    px, py = to_px(b, k, bpfo)
    b.mouse('mouseMoved', px, py)
    time.sleep(0.15)
    peak = b.eval('Number(spallPlots[%d].readout.dataset.peakX)' % k)
    text = b.eval('spallPlots[%d].readout.textContent' % k)
    print('readout: ' + text)
    check('readout peak %.6f Hz within one bin (%.4f Hz) of BPFO %.6f Hz' % (peak, df, bpfo),
          abs(peak - bpfo) <= df)
    ref = b.eval('''(function () { var p = spallPlots[%d], y = p.y[0], dx = p.spec.dx, c = Math.round(%r / dx), best = c;
        for (var i = c - 3; i <= c + 3; i++) if (y[i] > y[best]) best = i; return best * dx; })()''' % (k, bpfo))
    check('readout peak = the largest bin within 3 bins of BPFO (%.6f Hz)' % ref, abs(peak - ref) < 1e-6 * bpfo)
    check('readout text names the peak in Hz', 'peak: ' in text and 'Hz' in text)
    # wheel: zoom in about the pointer
    b.mouse('mouseWheel', px, py, deltaX=0, deltaY=-120)
    time.sleep(0.15)
    g2 = plot_geom(b, k)
    check('wheel zoom in: range %.6g -> %.6g Hz, still around BPFO' % (g1['X'] - g1['x'], g2['X'] - g2['x']),
          g2['X'] - g2['x'] < 0.9 * (g1['X'] - g1['x']) and g2['x'] < bpfo < g2['X'])
    # double-click: back to the first view
    b.mouse('mousePressed', px, py, clickCount=1)
    b.mouse('mouseReleased', px, py, clickCount=1)
    b.mouse('mousePressed', px, py, clickCount=2)
    b.mouse('mouseReleased', px, py, clickCount=2)
    time.sleep(0.2)
    g3 = plot_geom(b, k)
    check('double-click resets: %.6g..%.6g Hz (first view %.6g..%.6g)' % (g3['x'], g3['X'], g0['x'], g0['X']),
          abs(g3['x'] - g0['x']) < 1e-6 * g0['X'] and abs(g3['X'] - g0['X']) < 1e-6 * g0['X'])
    # harmonic cursor: switch it on, drag its 2nd line (at 2 f) onto 2 BPFO
    b.eval('''(function () { var p = spallPlots[%d], hc = p.hc; hc.f = %r; hc.inF.value = hc.f;
        var boxes = p.host.querySelectorAll("input[type=checkbox]");
        for (var i = 0; i < boxes.length; i++) if (boxes[i].parentNode.textContent.indexOf("harmonic cursor") >= 0) boxes[i].click();
        })()''' % (k, 0.93 * bpfo))
    on = b.eval('spallPlots[%d].hc.on' % k)
    check('harmonic cursor switched on by its checkbox', on is True)
    a, y = to_px(b, k, 2 * 0.93 * bpfo)
    z, _ = to_px(b, k, 2 * bpfo)
    drag(b, a, y, z, dy=0, steps=5, pause=0.15)
    f = b.eval('spallPlots[%d].hc.f' % k)
    g4 = plot_geom(b, k)
    onepx = (g4['X'] - g4['x']) / g4['width']
    check('harmonic cursor dragged by its 2nd line: f = %.6g Hz, BPFO %.6g Hz (+- one pixel / 2 = %.3g Hz)' % (
        f, bpfo, onepx / 2 + 1e-9), abs(f - bpfo) <= onepx / 2 + 1e-9)
    check('dragging the cursor did not zoom (range %.6g..%.6g)' % (g4['x'], g4['X']),
          abs(g4['x'] - g0['x']) < 1e-6 * g0['X'] and abs(g4['X'] - g0['X']) < 1e-6 * g0['X'])
    # sideband cursor: switch it on (spacing 0.6 shaft), drag the upper sideband of the 3rd
    # harmonic to 3 f + shaft: the spacing becomes the shaft frequency
    fs_ = S['frequencies']['shaft_hz']
    b.eval('''(function () { var p = spallPlots[%d], hc = p.hc; hc.s = %r;
        var boxes = p.host.querySelectorAll("input[type=checkbox]");
        for (var i = 0; i < boxes.length; i++) if (boxes[i].parentNode.textContent.indexOf("sideband cursor") >= 0) boxes[i].click();
        })()''' % (k, 0.6 * fs_))
    f = b.eval('spallPlots[%d].hc.f' % k)
    a, y = to_px(b, k, 3 * f + 0.6 * fs_)
    z, _ = to_px(b, k, 3 * f + fs_)
    drag(b, a, y, z, dy=0, steps=5, pause=0.15)
    sp = b.eval('spallPlots[%d].hc.s' % k)
    check('sideband cursor dragged: spacing %.6g Hz, shaft %.6g Hz (+- one pixel = %.3g Hz)' % (sp, fs_, onepx),
          b.eval('spallPlots[%d].hc.sbOn' % k) is True and abs(sp - fs_) <= onepx)
    # pan: shift + drag by a quarter of the plot width moves the range by a quarter of its span
    b.eval('''(function () { var boxes = spallPlots[%d].host.querySelectorAll("input[type=checkbox]");
        for (var i = 0; i < boxes.length; i++) if (boxes[i].parentNode.textContent.indexOf("harmonic cursor") >= 0) boxes[i].click();
        })()''' % k)
    check('harmonic cursor switched off again', b.eval('spallPlots[%d].hc.on' % k) is False)
    g5 = plot_geom(b, k)
    a = g5['left'] + 0.5 * g5['width']
    y = g5['top'] + 0.5 * g5['height']
    b.mouse('mouseMoved', a, y, modifiers=8)
    b.mouse('mousePressed', a, y, clickCount=1, buttons=1, modifiers=8)
    for i in range(1, 6):
        b.mouse('mouseMoved', a - 0.25 * g5['width'] * i / 5, y, buttons=1, modifiers=8)
    b.mouse('mouseReleased', a - 0.25 * g5['width'], y, clickCount=1, modifiers=8)
    time.sleep(0.15)
    g6 = plot_geom(b, k)
    shift = 0.25 * (g5['X'] - g5['x'])
    check('shift+drag pans: range %.6g..%.6g -> %.6g..%.6g Hz (expected +%.6g Hz)' % (
        g5['x'], g5['X'], g6['x'], g6['X'], shift),
        abs((g6['x'] - g5['x']) - shift) < 0.02 * shift and abs((g6['X'] - g6['x']) - (g5['X'] - g5['x'])) < 1e-6 * g5['X'])
    b.eval('spallPlots[%d].reset()' % k)
    time.sleep(0.1)
    # a layer toggle: unticking BPFO removes its red marker pixels
    red = '''(function () { var c = spallPlots[%d].u.root.querySelector("canvas"), d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data, n = 0;
        for (var i = 0; i < d.length; i += 4) if (d[i] > 190 && d[i + 1] < 70 && d[i + 2] < 70) n++; return n; })()''' % k
    r0 = b.eval(red)
    b.eval('''(function () { var l = spallPlots[%d].host.querySelectorAll(".iplot-layers label");
        for (var i = 0; i < l.length; i++) if (l[i].textContent.trim() === "BPFO") l[i].querySelector("input").click(); })()''' % k)
    time.sleep(0.15)
    r1 = b.eval(red)
    check('unticking the BPFO layer removes its red markers (%d -> %d red pixels)' % (r0, r1), r0 > 100 and r1 < 0.1 * r0)
    # log/linear toggle
    d0 = b.eval('spallPlots[%d].u.scales.y.distr' % k)
    b.eval('spallPlots[%d].logBox.click()' % k)
    time.sleep(0.15)
    d1 = b.eval('spallPlots[%d].u.scales.y.distr' % k)
    check('log/linear toggle: y distribution %s -> %s (3 = log, 1 = linear)' % (d0, d1), d0 == 3 and d1 == 1)
    # the orbit keeps equal scales, also after a box zoom of a flat box
    ko = find_plot(b, 'Shaft-centre orbit')
    if ko is not None and ko >= 0:
        scroll_to(b, ko)
        def aspect():
            g = plot_geom(b, ko)
            return ((g['X'] - g['x']) / g['width']) / ((g['Y'] - g['y']) / g['height']), g
        r0, g = aspect()
        a, c = g['left'] + 0.3 * g['width'], g['top'] + 0.4 * g['height']
        b.mouse('mouseMoved', a, c)
        b.mouse('mousePressed', a, c, clickCount=1, buttons=1)
        for i in range(1, 6):
            b.mouse('mouseMoved', a + 0.4 * g['width'] * i / 5, c + 0.1 * g['height'] * i / 5, buttons=1)
        b.mouse('mouseReleased', a + 0.4 * g['width'], c + 0.1 * g['height'], clickCount=1)
        time.sleep(0.2)
        r1, g1 = aspect()
        check('orbit: equal scales (m per pixel x / y = %.4f at first, %.4f after a 4:1 box zoom)' % (r0, r1),
              abs(r0 - 1) < 0.01 and abs(r1 - 1) < 0.01 and g1['X'] - g1['x'] < 0.6 * (g['X'] - g['x']))
    # the kurtogram's readout names the band under the pointer
    kk = find_plot(b, 'Fast kurtogram')
    if kk is not None and kk >= 0:
        scroll_to(b, kk)
        gk = plot_geom(b, kk)
        b.mouse('mouseMoved', gk['left'] + 0.3 * gk['width'], gk['top'] + 0.05 * gk['height'])
        time.sleep(0.1)
        t = b.eval('spallPlots[%d].readout.textContent' % kk)
        check('kurtogram readout: level, band in Hz and kurtosis (%s)' % t,
              t.startswith('level ') and ' Hz ' in t and 'spectral kurtosis = ' in t)
    # the marker layers exist for the families of the bearing
    labs = b.eval('''Array.prototype.map.call(spallPlots[%d].host.querySelectorAll(".iplot-layers label"),
        function (l) { return l.textContent.trim(); })''' % k)
    check('fault-frequency layers BPFO, BPFI, BSF, 2xBSF, FTF, shaft offered (%s)' % labs,
          all(any(l == n for l in labs) for n in ('BPFO', 'BPFI', 'BSF', '2xBSF', 'FTF', 'shaft')))


PAN_MS = 50.0  # chosen: the most the median pan step may take (20 frames per second)


def perf_checks(b):
    """A 2^20-point spectrum and a 181 x 500-point bifurcation diagram built in the page
    with the viewer, then panned 30 steps each: the median step (re-decimation + redraw)
    must take under PAN_MS (the median, so that a busy test machine does not decide), and the lines plot must hand uPlot at most 2 points per pixel column."""
    r = b.eval('''(async function () {
        function host() { var h = document.createElement("div"); h.className = "iplot";
            h.style.display = "block"; h.style.width = "1100px"; document.querySelector("main").appendChild(h); return h; }
        var n = 1 << 20, x = new Float64Array(n), y = new Float64Array(n), i, k;
        for (i = 0; i < n; i++) { x[i] = 0.5 * i; y[i] = 1e-3 * (1 + Math.sin(0.37 * i)) + (i % 4099 === 0 ? 1 : 0); }
        var t0 = performance.now();
        var p = new spallViewer.Plot(host(), {kind: "lines", xlabel: "frequency f (Hz)", ylabel: "a (1)", names: ["a"], n: n},
                                     {raw: {x: x, y: [y]}});
        await Promise.resolve();
        var build = performance.now() - t0, span = 0.5 * n / 4, pts = 0;
        t0 = performance.now();
        var steps = [], steps2 = [];
        function median(v) { v = v.slice().sort(function (a, b) { return a - b; }); return v[v.length >> 1]; }
        for (k = 0; k < 30; k++) { var a = k * span / 10, t = performance.now();
            p.setView([a, a + span]); await Promise.resolve(); steps.push(performance.now() - t);
            pts = Math.max(pts, p.u.data[0].length); }
        var pan = median(steps), worst = Math.max.apply(null, steps), dec = p.decimated, width = p.width;
        var m = 181 * 500, bx = new Float64Array(m), by = new Float64Array(m), g = new Float64Array(m);
        for (i = 0; i < m; i++) { var c = Math.floor(i / 500); bx[i] = 7000 + 50 * c; by[i] = Math.sin(i * 0.7) * (1 + c / 181); }
        t0 = performance.now();
        var q = new spallViewer.Plot(host(), {kind: "points", xlabel: "speed (rpm)", ylabel: "x (m)", names: ["x (m)"], n: m},
                                     {raw: {x: bx, y: [by]}});
        await Promise.resolve();
        var build2 = performance.now() - t0;
        for (k = 0; k < 30; k++) { var t2 = performance.now(), o = 7000 + 100 * k;
            q.setView([o, o + 4500], [-1.5, 1.5]); await Promise.resolve(); steps2.push(performance.now() - t2); }
        var pan2 = median(steps2), worst2 = Math.max.apply(null, steps2);
        return {build: build, pan: pan, worst: worst, pts: pts, dec: dec, width: width,
                build2: build2, pan2: pan2, worst2: worst2};
    })()''')
    print('2^20-point lines: built in %.1f ms, pan step median %.2f ms (worst %.2f), %d points to uPlot for %d px' % (
        r['build'], r['pan'], r['worst'], r['pts'], r['width']))
    print('181 x 500-point diagram: built in %.1f ms, pan step median %.2f ms (worst %.2f)' % (
        r['build2'], r['pan2'], r['worst2']))
    check('2^20 points decimated to <= 2 per pixel column (%d points for %d px)' % (r['pts'], r['width']),
          r['dec'] is True and r['pts'] <= 2 * r['width'] + 2)
    check('2^20-point pan step median %.2f ms < %.0f ms' % (r['pan'], PAN_MS), r['pan'] < PAN_MS)
    check('181 x 500-point pan step median %.2f ms < %.0f ms' % (r['pan2'], PAN_MS), r['pan2'] < PAN_MS)


def sweep_checks(b, S, summary_path):
    k = find_plot(b, 'Poincare points of')
    check('the bifurcation diagram is interactive (plot index %s)' % k, k is not None and k >= 0)
    if k is None or k < 0:
        return
    scroll_to(b, k)
    g0 = plot_geom(b, k)
    n = b.eval('spallPlots[%d].x.length' % k)
    print('bifurcation: %d points, x %.6g..%.6g, y %.6g..%.6g' % (n, g0['x'], g0['X'], g0['y'], g0['Y']))
    # box zoom on the middle half in x and y
    xa, xb = g0['x'] + 0.25 * (g0['X'] - g0['x']), g0['x'] + 0.75 * (g0['X'] - g0['x'])
    ya, yb = g0['y'] + 0.25 * (g0['Y'] - g0['y']), g0['y'] + 0.75 * (g0['Y'] - g0['y'])
    a, c = to_px(b, k, xa, ya)
    z, d = to_px(b, k, xb, yb)
    b.mouse('mouseMoved', a, c)
    b.mouse('mousePressed', a, c, clickCount=1, buttons=1)
    for i in range(1, 11):
        b.mouse('mouseMoved', a + (z - a) * i / 10, c + (d - c) * i / 10, buttons=1)
    b.mouse('mouseReleased', z, d, clickCount=1)
    time.sleep(0.2)
    g1 = plot_geom(b, k)
    tx, ty = 2 * (g0['X'] - g0['x']) / g0['width'], 2 * (g0['Y'] - g0['y']) / g0['height']
    check('bifurcation box zoom: x %.6g..%.6g (dragged %.6g..%.6g), y %.6g..%.6g (dragged %.6g..%.6g)' % (
        g1['x'], g1['X'], xa, xb, g1['y'], g1['Y'], ya, yb),
        abs(g1['x'] - xa) < tx and abs(g1['X'] - xb) < tx and abs(g1['y'] - ya) < ty and abs(g1['Y'] - yb) < ty)
    b.eval('spallPlots[%d].reset()' % k)
    time.sleep(0.1)
    # click on the first point of the last sweep point: its label must appear
    i, gx, gy, grp = b.eval('''(function () { var p = spallPlots[%d], g = p.spec.labels.length - 1;
        for (var i = 0; i < p.x.length; i++) if (p.group[i] === g) return [i, p.x[i], p.y[0][i], g]; })()''' % k)
    px, py = to_px(b, k, gx, gy)
    b.mouse('mouseMoved', px, py)
    b.mouse('mousePressed', px, py, clickCount=1, buttons=1)
    b.mouse('mouseReleased', px, py, clickCount=1)
    time.sleep(0.3)
    shown = b.eval('spallPlots[%d].panel.dataset.group' % k)
    label = b.eval('spallPlots[%d].spec.labels[%d]' % (k, grp))
    text = b.eval('spallPlots[%d].panel.textContent' % k)
    print('clicked point: ' + (text or '')[:200])
    rows = S.get('points') or []
    check('click on a point shows its sweep point (group %s, shown %s)' % (grp, shown), str(grp) == shown)
    check('the panel names its motion (%s)' % label, label and label in (text or ''))
    sub = b.eval('''Array.prototype.map.call(spallPlots[%d].panel.querySelectorAll("canvas"), function (c) {
        var d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data, k = 0;
        for (var i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && d[i + 2] > 80 && d[i] < 60) k++;
        return k; })''' % k)
    check('the panel draws its Poincare section, spectral lines and spectrum (series-coloured pixels per canvas, 3 canvases expected: %s)' % sub,
          len(sub) == 3 and all(v > 20 for v in sub))
    spectrum_panel_checks(b, k, grp, os.path.dirname(os.path.abspath(summary_path)))
    # a second click, on the first sweep point, replaces the panel
    gx, gy = b.eval('''(function () { var p = spallPlots[%d];
        for (var i = 0; i < p.x.length; i++) if (p.group[i] === 0) return [p.x[i], p.y[0][i]]; })()''' % k)
    px, py = to_px(b, k, gx, gy)
    b.mouse('mouseMoved', px, py)
    b.mouse('mousePressed', px, py, clickCount=1, buttons=1)
    b.mouse('mouseReleased', px, py, clickCount=1)
    time.sleep(0.3)
    shown = b.eval('spallPlots[%d].panel.dataset.group' % k)
    n2 = b.eval('spallPlots[%d].panel.querySelectorAll("canvas").length' % k)
    check('a second click shows the first sweep point instead (group %s, %d canvases, expected 3)' % (shown, n2),
          shown == '0' and n2 == 3)

SPECTRUM_ORDERS = 32  # SPALL_SWEEP_SPECTRUM_ORDERS (include/spall/sweep.h)


def spectrum_panel_checks(b, k, grp, folder):
    """The clicked point's spectrum: its size and peak against what the sweep folder says."""
    import csv
    import re
    man = json.load(open(os.path.join(folder, 'manifest.json')))

    def key(name):
        m = re.search(r'^%s = ([0-9.eE+-]+)' % name, man['case'], re.M)
        return float(m.group(1)) if m else None
    periods, transient = key('periods'), key('transient_periods')
    rows = list(csv.DictReader(open(os.path.join(folder, 'sweep.csv'))))
    f1 = float(rows[grp]['f1_hz [Hz]'])
    ref = 'spallPlots[%d].sub3' % k
    have = b.eval('!!(%s && %s.u)' % (ref, ref))
    check('the clicked point has an interactive spectrum plot (expected true, got %s)' % have, have is True)
    if not have:
        return
    n, df, kind = b.eval('[%s.x.length, %s.spec.dx, %s.kind]' % (ref, ref, ref))
    expected = int(round(SPECTRUM_ORDERS * (periods - transient))) + 1
    print('spectrum of group %d: %d bins of %.6g Hz; strongest line (sweep.csv) %.6g Hz' % (grp, n, df, f1))
    check('spectrum plot kind: expected lines, got %s' % kind, kind == 'lines')
    check('spectrum bins: expected %d (= %d orders x (%g - %g) steady periods + 1), got %d' % (
        expected, SPECTRUM_ORDERS, periods, transient, n), n == expected)
    check('spectrum range: expected to contain the strongest line %.6g Hz, got 0..%.6g Hz' % (f1, (n - 1) * df),
          0 < f1 < (n - 1) * df)
    b.eval('%s.u.root.scrollIntoView({block: "center"})' % ref)
    time.sleep(0.1)

    def geom():
        return b.eval('(function () { var p = %s, r = p.u.over.getBoundingClientRect();'
                      'return {left: r.left, top: r.top, width: r.width, height: r.height,'
                      'x: p.u.scales.x.min, X: p.u.scales.x.max}; })()' % ref)

    def px(xv):
        return b.eval('(function () { var p = %s, r = p.u.over.getBoundingClientRect();'
                      'return [r.left + p.u.valToPos(%r, "x"), r.top + r.height / 2]; })()' % (ref, xv))
    g0 = geom()
    # box zoom (a real drag) from 0.5 f1 to 1.5 f1
    a, y = px(0.5 * f1)
    z, _ = px(1.5 * f1)
    drag(b, a, y, z, dy=5, steps=10, pause=0.2)
    g1 = geom()
    tol = 2 * (g0['X'] - g0['x']) / g0['width']
    check('spectrum box zoom: expected x %.6g..%.6g Hz (+-%.3g), got %.6g..%.6g Hz' % (
        0.5 * f1, 1.5 * f1, tol, g1['x'], g1['X']),
        abs(g1['x'] - 0.5 * f1) < tol and abs(g1['X'] - 1.5 * f1) < tol)
    # the readout with the pointer on the strongest line
    qx, qy = px(f1)
    b.mouse('mouseMoved', qx, qy)
    time.sleep(0.15)
    peak = b.eval('Number(%s.readout.dataset.peakX)' % ref)
    print('spectrum readout: ' + (b.eval('%s.readout.textContent' % ref) or ''))
    check('spectrum readout peak: expected %.6f Hz (sweep.csv f1_hz) +- one bin %.4f Hz, got %.6f Hz' % (f1, df, peak),
          abs(peak - f1) <= df)
    best = b.eval('(function () { var p = %s, y = p.y[0], i, b = 3;'
                  'for (i = 3; i < y.length; i++) if (y[i] > y[b]) b = i; return [b, p.x[b]]; })()' % ref)
    check('largest bin above bin 2 (the mean leaks into bins 0-1): expected f1 %.6f Hz +- one bin, got %.6f Hz (bin %d)' % (
        f1, best[1], best[0]), abs(best[1] - f1) <= df)
    d0 = b.eval('%s.u.scales.y.distr' % ref)
    b.eval('%s.logBox.click()' % ref)
    time.sleep(0.15)
    d1 = b.eval('%s.u.scales.y.distr' % ref)
    check('spectrum log/linear toggle: y distribution expected 3 -> 1, got %s -> %s' % (d0, d1), d0 == 3 and d1 == 1)
    g2 = geom()
    qx, qy = px(0.5 * (g2['x'] + g2['X']))
    b.mouse('mousePressed', qx, qy, clickCount=1)
    b.mouse('mouseReleased', qx, qy, clickCount=1)
    b.mouse('mousePressed', qx, qy, clickCount=2)
    b.mouse('mouseReleased', qx, qy, clickCount=2)
    time.sleep(0.2)
    g3 = geom()
    check('spectrum double-click resets: expected %.6g..%.6g Hz, got %.6g..%.6g Hz' % (g0['x'], g0['X'], g3['x'], g3['X']),
          abs(g3['x'] - g0['x']) < 1e-6 * g0['X'] and abs(g3['X'] - g0['X']) < 1e-6 * g0['X'])
    b.eval('spallPlots[%d].u.root.scrollIntoView({block: "center"})' % k)
    time.sleep(0.1)


if __name__ == '__main__':
    sys.exit(main())
