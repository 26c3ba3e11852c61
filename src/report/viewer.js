/* spall report viewer: turns each <div class="iplot" data-plot="K"> of report.html into an
 * interactive plot drawn by uPlot (third_party/uplot, MIT licence), from the JSON in
 * <script id="spall-plot-K"> (written by src/report/report.c, plot_json). No network.
 *
 * Every plot: box zoom (drag), wheel zoom about the pointer, pan (shift + drag or middle
 * button), double-click to reset, a readout of the value under the pointer with units.
 * Lines (spectra, time histories): min/max decimation per pixel column of the visible
 * range, so 2^20 points pan without lag; the readout gives the value at the nearest sample
 * and the largest sample within 6 pixels ("peak"); spectra get a log/linear toggle,
 * fault-frequency layers (harmonics, sidebands, tolerance band) and a draggable harmonic
 * cursor with a sideband cursor. Points (orbit, Poincare, bifurcation): drawn once per
 * pixel; a sweep's bifurcation diagram shows a clicked point's motion, Poincare section,
 * strongest lines and its amplitude spectrum (a lines plot like the others). Bands (kurtogram): one rectangle per band, coloured by value.
 *
 * State for tests: <body data-plots="ok|error" data-plots-rendered="k">, window.spallPlots
 * (one entry per plot: the uPlot instance, its spec, reset(), the readout element). */
(function () {
  'use strict';
  var plots = [];
  window.spallPlots = plots;
  var FAM = [
    // key, label, colour; sidebands: the spacing's key (diagnosis: BPFI +- shaft, 2xBSF +- FTF)
    { k: 'bpfo', lab: 'BPFO', col: '#d62728', on: true },
    { k: 'bpfi', lab: 'BPFI', col: '#1f77b4', on: true, sb: 'shaft' },
    { k: 'bsf', lab: 'BSF', col: '#2ca02c', on: false },
    { k: 'bsf2', lab: '2xBSF', col: '#ff7f0e', on: true, sb: 'ftf' },
    { k: 'ftf', lab: 'FTF', col: '#9467bd', on: false },
    { k: 'shaft', lab: 'shaft', col: '#7f7f7f', on: false }
  ];
  var SERIES_COL = ['#14306e', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];

  function f32(s) {
    var bin = atob(s), n = bin.length >> 2, dv = new DataView(new ArrayBuffer(bin.length));
    for (var i = 0; i < bin.length; i++) dv.setUint8(i, bin.charCodeAt(i));
    var out = new Float32Array(n);
    for (var j = 0; j < n; j++) out[j] = dv.getFloat32(4 * j, true);
    return out;
  }
  function fmt(v) {
    if (v == null || !isFinite(v)) return '-';
    var a = Math.abs(v);
    if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(4);
    return String(Number(v.toPrecision(6)));
  }
  /* tick labels: as many digits as the tick spacing needs; exponents for tiny or huge values */
  function ticks(u, splits, ai, space, incr) {
    var m = 0;
    splits.forEach(function (v) { if (v != null && isFinite(v)) m = Math.max(m, Math.abs(v)); });
    var logax = u.scales[ai === 0 ? 'x' : 'y'] && u.scales[ai === 0 ? 'x' : 'y'].distr === 3;
    return splits.map(function (v) {
      if (v == null || !isFinite(v)) return '';
      if (logax) return Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5 ? String(Number(v.toPrecision(3))) : v.toExponential(0);
      if (!(incr > 0) || Math.abs(v) < incr * 1e-6) return '0';
      if (m >= 1e5 || m < 1e-3) return v.toExponential(Math.min(6, Math.max(1, Math.ceil(Math.log10(m / incr) - 1e-9))));
      return v.toFixed(Math.min(12, Math.max(0, -Math.floor(Math.log10(incr) + 1e-9))));
    });
  }
  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text != null) e.textContent = text;
    return e;
  }
  // "name (unit)" or "name (unit)^2" -> " unit" / " (unit)^2", and the name
  function unitOf(label) {
    var m = /\(([^()]*)\)(\^\d+)?\s*$/.exec(label || '');
    return m ? (m[2] ? ' (' + m[1] + ')' + m[2] : ' ' + m[1]) : '';
  }
  function nameOf(label) {
    return (label || '').replace(/\s*\([^()]*\)(\^\d+)?\s*$/, '');
  }
  function viridis(t) {
    // 5-stop approximation of matplotlib's viridis (van der Walt & Smith 2015)
    var c = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    t = Math.max(0, Math.min(1, t)) * 4;
    var i = Math.min(3, Math.floor(t)), u = t - i, a = c[i], b = c[i + 1];
    return 'rgb(' + Math.round(a[0] + u * (b[0] - a[0])) + ',' + Math.round(a[1] + u * (b[1] - a[1])) + ',' +
      Math.round(a[2] + u * (b[2] - a[2])) + ')';
  }
  function checkbox(parent, label, on, cb) {
    var l = el('label', 'ctl'), c = el('input');
    c.type = 'checkbox';
    c.checked = !!on;
    c.addEventListener('change', function () { cb(c.checked); });
    l.appendChild(c);
    l.appendChild(document.createTextNode(' ' + label));
    parent.appendChild(l);
    return c;
  }
  function numbox(parent, label, value, step, cb) {
    var l = el('label', 'ctl'), c = el('input');
    c.type = 'number';
    c.step = step;
    c.value = value;
    c.addEventListener('change', function () { var v = parseFloat(c.value); if (isFinite(v)) cb(v); });
    l.appendChild(document.createTextNode(label + ' '));
    l.appendChild(c);
    parent.appendChild(l);
    return c;
  }

  /* ---- one plot ---- */
  function Plot(host, spec, opts) {
    var P = this;
    P.host = host;
    P.spec = spec;
    P.kind = spec.kind;
    P.opts = opts || {};
    P.width = P.opts.width || Math.max(320, Math.min(1100, (host.clientWidth || 900) - 4));
    P.height = P.opts.height || (P.kind === 'bands' ? 380 : 420);
    P.controls = el('div', 'iplot-controls');
    P.readout = el('div', 'iplot-readout', '\u00a0');
    P.box = el('div', 'iplot-canvas');
    host.appendChild(P.controls);
    host.appendChild(P.box);
    host.appendChild(P.readout);
    if (spec.note) host.appendChild(el('div', 'iplot-note', spec.note));
    P.decode();
    if (P.kind === 'bands') host.appendChild(el('div', 'iplot-note', 'colour: ' + (spec.vlabel || 'value') + ' from ' + fmt(P.vmin) + ' (dark) to ' + fmt(P.vmax) + ' (yellow)'));
    P.log = !!spec.logy && P.allPositive;
    P.build(null);
    P.addControls();
  }

  Plot.prototype.decode = function () {
    var s = this.spec, P = this, i;
    if (s.kind === 'bands') {
      P.rows = s.rows.map(f32);
      P.vmin = Infinity; P.vmax = -Infinity;
      P.rows.forEach(function (r) { for (var j = 0; j < r.length; j++) if (isFinite(r[j])) { P.vmin = Math.min(P.vmin, r[j]); P.vmax = Math.max(P.vmax, r[j]); } });
      P.full = { x: [0, s.fmax], y: [-0.5, P.rows.length - 0.5] };
      return;
    }
    var n = s.n;
    // arrays come as float32 base64 from the page, or as typed arrays (a sweep point's spectrum)
    P.y = s.y.map(function (a) { return typeof a === 'string' ? f32(a) : a; });
    if (s.x != null) {
      P.x = typeof s.x === 'string' ? f32(s.x) : s.x;
    } else {
      P.x = new Float64Array(n);
      for (i = 0; i < n; i++) P.x[i] = s.x0 + i * s.dx;
      P.uniform = true;
    }
    if (s.group) P.group = f32(s.group);
    var xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity, pos = true, k;
    var lo = P.y.map(function () { return Infinity; }), hi = P.y.map(function () { return -Infinity; });
    for (i = 0; i < n; i++) {
      var xv = P.x[i];
      if (isFinite(xv)) { if (xv < xmin) xmin = xv; if (xv > xmax) xmax = xv; }
      for (k = 0; k < P.y.length; k++) {
        var v = P.y[k][i];
        if (isFinite(v)) { if (v < lo[k]) lo[k] = v; if (v > hi[k]) hi[k] = v; if (v < 0) pos = false; }
      }
    }
    if (!(xmax > xmin)) { var ex = Math.abs(xmin) * 0.01 || 1; xmin -= ex; xmax += ex; }
    P.yr = P.y.map(function (y, k) {
      var a = lo[k], b = hi[k];
      if (!(b > a)) { var e = Math.abs(a) * 0.01 || 1; if (!isFinite(a)) { a = 0; b = 0; } a -= e; b += e; }
      return [a - 0.04 * (b - a), b + 0.04 * (b - a)];
    });
    for (k = 0; k < P.y.length; k++) { ymin = Math.min(ymin, P.yr[k][0]); ymax = Math.max(ymax, P.yr[k][1]); }
    P.active = 0;
    var px = s.kind === 'points' ? 0.04 * (xmax - xmin) : 0;
    // points with several series show one at a time (their units differ)
    P.full = { x: [xmin - px, xmax + px], y: s.kind === 'points' ? P.yr[0].slice() : [ymin, ymax] };
    P.allPositive = pos;
    if (s.freqs) P.freqs = s.freqs;
    if (s.view) P.home = { x: [Math.max(P.full.x[0], s.view[0]), Math.min(P.full.x[1], s.view[1])], y: P.full.y.slice() };
  };

  /* visible samples of a lines plot, min/max per pixel column when denser than 2 per column */
  Plot.prototype.decimate = function (x0, x1) {
    var P = this, X = P.x, n = X.length, Y = P.y, ns = Y.length, i0, i1;
    if (P.uniform) {
      i0 = Math.floor((x0 - X[0]) / P.spec.dx) - 1;
      i1 = Math.ceil((x1 - X[0]) / P.spec.dx) + 1;
    } else {
      i0 = lowerBound(X, x0) - 1;
      i1 = lowerBound(X, x1) + 1;
    }
    i0 = Math.max(0, i0); i1 = Math.min(n - 1, i1);
    var cols = Math.max(50, Math.round(P.width)), cnt = i1 - i0 + 1, out = [[]], k, i;
    for (k = 0; k < ns; k++) out.push([]);
    var lg = P.log;
    function val(v) { return (lg && !(v > 0)) || !isFinite(v) ? null : v; }
    if (cnt <= 2 * cols) {
      for (i = i0; i <= i1; i++) {
        out[0].push(X[i]);
        for (k = 0; k < ns; k++) out[k + 1].push(val(Y[k][i]));
      }
      P.decimated = false;
      return out;
    }
    P.decimated = true;
    var per = cnt / cols;
    for (var c = 0; c < cols; c++) {
      var a = i0 + Math.floor(c * per), b = Math.min(i1 + 1, i0 + Math.floor((c + 1) * per));
      if (b <= a) continue;
      var lo = [], hi = [];
      for (k = 0; k < ns; k++) {
        var y = Y[k], mn = Infinity, mx = -Infinity, imn = a, imx = a;
        for (i = a; i < b; i++) {
          var v = y[i];
          if (lg && !(v > 0)) continue;
          if (v < mn) { mn = v; imn = i; }
          if (v > mx) { mx = v; imx = i; }
        }
        var first = imn <= imx;
        lo.push(val(first ? mn : mx));
        hi.push(val(first ? mx : mn));
      }
      out[0].push(X[a]); out[0].push(X[b - 1]);
      for (k = 0; k < ns; k++) { out[k + 1].push(lo[k]); out[k + 1].push(hi[k]); }
    }
    return out;
  };

  function lowerBound(X, v) {
    var lo = 0, hi = X.length;
    while (lo < hi) { var m = (lo + hi) >> 1; if (X[m] < v) lo = m + 1; else hi = m; }
    return lo;
  }

  Plot.prototype.build = function (keep) {
    var P = this, s = P.spec;
    if (P.u) { P.u.destroy(); P.u = null; }
    var home = P.home || P.full;
    var xr = keep ? keep.x : home.x.slice(), yr = keep ? keep.y : null;
    P.view = { x: xr.slice(), y: yr ? yr.slice() : home.y.slice() };
    var series = [{ label: nameOf(s.xlabel), value: function (u, v) { return fmt(v); } }], data;
    var scales = { x: { time: false, auto: false, range: function (u, a, b) { return [a, b]; } } };
    if (P.kind === 'lines') {
      data = P.decimate(xr[0], xr[1]);
      P.y.forEach(function (y, k) {
        series.push({ label: s.names[k], stroke: SERIES_COL[k % 8], width: 1, points: { show: false } });
      });
      scales.y = P.log ? { distr: 3 } : { auto: true };
    } else {
      // points and bands: uPlot keeps axes, scales, cursor and zoom; the samples are drawn
      // in the draw hook (one hidden series spans the full range)
      data = [P.full.x.slice(), P.full.y.slice()];
      series.push({ label: '', show: true, stroke: 'transparent', points: { show: false }, width: 0 });
      scales.y = { auto: false, range: function (u, a, b) { return [a, b]; } };
      if (P.kind === 'bands') scales.y.dir = -1; // level 0 on top, as in Antoni (2007)
    }
    var both = P.kind !== 'lines';
    var o = {
      width: P.width, height: P.height,
      scales: scales,
      series: series,
      legend: { show: false },
      axes: [
        { label: s.xlabel, stroke: '#333', grid: { stroke: '#eee' }, values: ticks },
        { label: P.kind === 'points' && P.y.length > 1 ? s.names[P.active] : s.ylabel, stroke: '#333', grid: { stroke: '#eee' }, size: 80,
          values: P.kind === 'bands' ? function (u, sp) { return sp.map(function (v) { var r = Math.round(v); return Math.abs(v - r) < 1e-9 && r >= 0 && r < P.rows.length ? String(Number(s.levels[r].toPrecision(3))) : ''; }); } : ticks }
      ],
      cursor: {
        drag: { x: true, y: both, setScale: true, uni: both ? 20 : null },
        points: { show: false },
        bind: { dblclick: function () { return function () { P.reset(); return null; }; } }
      },
      hooks: {
        setScale: [function (u, key) { P.onScale(u, key); }],
        setCursor: [function (u) { P.onCursor(u); }],
        draw: [function (u) { P.draw(u); }]
      }
    };
    P.u = new uPlot(o, data, P.box);
    if (s.equal && !keep) {
      // once uPlot has sized its axes: widen the narrower axis, and make that the home view
      setTimeout(function () {
        var eq = P.equalRanges(P.view.x, P.view.y);
        if (eq) { P.home = { x: eq.x.slice(), y: eq.y.slice() }; P.setView(eq.x, eq.y); }
      }, 0);
    }
    P.guard = true;
    P.u.batch(function () {
      P.u.setScale('x', { min: xr[0], max: xr[1] });
      if (both) P.u.setScale('y', { min: P.view.y[0], max: P.view.y[1] });
    });
    P.guard = false;
    P.bindMouse();
  };

  Plot.prototype.onScale = function (u, key) {
    var P = this;
    var sc = u.scales[key];
    if (key === 'x') P.view.x = [sc.min, sc.max];
    else P.view.y = [sc.min, sc.max];
    if (P.spec.equal && !P.guard && !P.eqPending) {
      // equal scales: after any zoom or pan, widen the narrower axis about its centre
      P.eqPending = true;
      Promise.resolve().then(function () { P.eqPending = false; P.enforceEqual(); });
    }
    if (P.guard || key !== 'x' || P.kind !== 'lines') return;
    // re-decimate the new visible range; the y axis then follows the visible data
    P.guard = true;
    var a = sc.min, b = sc.max;
    u.setData(P.decimate(a, b), false);
    u.setScale('x', { min: a, max: b });
    P.guard = false;
  };

  Plot.prototype.equalRanges = function (x, y) {
    var u = this.u, w = u.bbox.width, h = u.bbox.height, ux = (x[1] - x[0]) / w, uy = (y[1] - y[0]) / h;
    if (!(ux > 0 && uy > 0)) return null;
    if (Math.abs(ux / uy - 1) < 1e-3) return null;
    var c;
    if (ux > uy) { c = 0.5 * (y[0] + y[1]); return { x: x, y: [c - 0.5 * ux * h, c + 0.5 * ux * h] }; }
    c = 0.5 * (x[0] + x[1]);
    return { x: [c - 0.5 * uy * w, c + 0.5 * uy * w], y: y };
  };

  Plot.prototype.enforceEqual = function () {
    var r = this.equalRanges(this.view.x, this.view.y);
    if (r) this.setView(r.x, r.y);
  };

  Plot.prototype.setView = function (x, y) {
    var P = this, u = P.u;
    u.batch(function () {
      if (y && P.kind !== 'lines') u.setScale('y', { min: y[0], max: y[1] });
      u.setScale('x', { min: x[0], max: x[1] });
    });
  };

  Plot.prototype.reset = function () {
    var h = this.home || this.full;
    this.setView(h.x, h.y);
  };

  Plot.prototype.bindMouse = function () {
    var P = this, u = P.u, over = u.over;
    over.addEventListener('wheel', function (e) {
      e.preventDefault();
      var r = over.getBoundingClientRect(), f = e.deltaY < 0 ? 0.8 : 1.25;
      var xv = u.posToVal(e.clientX - r.left, 'x'), yv = u.posToVal(e.clientY - r.top, 'y');
      var X = P.view.x, Y = P.view.y;
      var nx = [xv - (xv - X[0]) * f, xv + (X[1] - xv) * f];
      var ny = [yv - (yv - Y[0]) * f, yv + (Y[1] - yv) * f];
      if (P.kind === 'lines') { nx[0] = Math.max(nx[0], P.full.x[0]); nx[1] = Math.min(nx[1], P.full.x[1]); }
      P.setView(nx, ny);
    }, { passive: false });
    // capture on the root: runs before uPlot's own mousedown (box zoom) on the overlay
    u.root.addEventListener('mousedown', function (e) {
      if (e.target !== over) return;
      var r = over.getBoundingClientRect(), px = e.clientX - r.left, py = e.clientY - r.top;
      var hit = P.cursorHit ? P.cursorHit(px) : null;
      if (hit || e.shiftKey || e.button === 1) {
        e.stopPropagation();
        e.preventDefault();
        P.drag = { hit: hit, px: px, py: py, x: P.view.x.slice(), y: P.view.y.slice(), r: r };
      }
      P.down = { px: px, py: py };
    }, true);
    if (P.winBound) return;
    P.winBound = true; // the window listeners outlive a rebuild (log toggle): they use P.u
    window.addEventListener('mousemove', function (e) {
      var drag = P.drag, u = P.u;
      if (!drag) return;
      var px = e.clientX - drag.r.left, py = e.clientY - drag.r.top;
      if (drag.hit) { P.cursorDrag(drag.hit, u.posToVal(px, 'x')); return; }
      var bw = u.bbox.width / devicePixelRatio, bh = u.bbox.height / devicePixelRatio;
      var dx = (px - drag.px) / bw * (drag.x[1] - drag.x[0]), dy = (py - drag.py) / bh * (drag.y[1] - drag.y[0]);
      P.setView([drag.x[0] - dx, drag.x[1] - dx], [drag.y[0] + dy, drag.y[1] + dy]);
    });
    window.addEventListener('mouseup', function () { P.drag = null; });
    over.addEventListener('click', function (e) {
      var r = over.getBoundingClientRect(), px = e.clientX - r.left, py = e.clientY - r.top;
      if (P.down && Math.abs(px - P.down.px) < 3 && Math.abs(py - P.down.py) < 3 && P.onClick) P.onClick(px, py);
    });
  };

  /* ---- readout ---- */
  Plot.prototype.onCursor = function (u) {
    var P = this, s = P.spec, l = u.cursor.left, t = u.cursor.top;
    if (l == null || l < 0) return;
    var xv = u.posToVal(l, 'x'), yv = u.posToVal(t, 'y'), txt;
    if (P.kind === 'lines') {
      var X = P.x, n = X.length, i = P.uniform ? Math.round((xv - X[0]) / s.dx) : lowerBound(X, xv);
      i = Math.max(0, Math.min(n - 1, i));
      if (!P.uniform && i > 0 && Math.abs(X[i - 1] - xv) < Math.abs(X[i] - xv)) i--;
      var parts = [nameOf(s.xlabel) + ' = ' + fmt(X[i]) + unitOf(s.xlabel)];
      for (var k = 0; k < P.y.length; k++) parts.push((P.y.length > 1 ? s.names[k] : nameOf(s.ylabel)) + ' = ' + fmt(P.y[k][i]) + unitOf(s.ylabel));
      // the largest sample of the first series within 6 pixels: the peak under the pointer
      var w = Math.max(1, Math.ceil(6 * (P.view.x[1] - P.view.x[0]) / (u.bbox.width / devicePixelRatio) / (P.uniform ? s.dx : (X[n - 1] - X[0]) / n)));
      var best = i, y0 = P.y[0];
      for (var j = Math.max(0, i - w); j <= Math.min(n - 1, i + w); j++) if (y0[j] > y0[best]) best = j;
      parts.push('peak: ' + fmt(X[best]) + unitOf(s.xlabel) + ', ' + fmt(y0[best]) + unitOf(s.ylabel));
      if (P.hc && P.hc.on) parts.push('harmonic cursor ' + fmt(P.hc.f) + unitOf(s.xlabel) + (P.hc.sbOn ? ', sidebands +-' + fmt(P.hc.s) : ''));
      txt = parts.join('   ');
      P.readout.dataset.x = X[i];
      P.readout.dataset.peakX = X[best];
      P.readout.dataset.peakY = y0[best];
    } else if (P.kind === 'bands') {
      var r = Math.round(yv);
      if (r < 0 || r >= P.rows.length) { txt = '\u00a0'; } else {
        var row = P.rows[r], bw = s.fmax / row.length, b = Math.max(0, Math.min(row.length - 1, Math.floor(xv / bw)));
        txt = 'level ' + fmt(s.levels[r]) + '   band ' + fmt(b * bw) + ' - ' + fmt((b + 1) * bw) + ' Hz   ' + (s.vlabel || 'value') + ' = ' + fmt(row[b]);
      }
    } else {
      txt = nameOf(s.xlabel) + ' = ' + fmt(xv) + unitOf(s.xlabel) + '   ' + nameOf(s.ylabel) + ' = ' + fmt(yv) + unitOf(s.ylabel);
      if (P.group) txt += '   (click a point for its motion, section and spectrum)';
    }
    P.readout.textContent = txt;
  };

  /* ---- drawing of points, bands, markers and cursors ---- */
  Plot.prototype.draw = function (u) {
    var P = this;
    if (P.kind === 'points') P.drawPoints(u);
    else if (P.kind === 'bands') P.drawBands(u);
    else { P.drawMarkers(u); P.drawCursor(u); }
  };

  Plot.prototype.drawPoints = function (u) {
    var P = this, s = P.spec, ctx = u.ctx, bb = u.bbox, X = P.x, n = X.length;
    var x0 = P.view.x[0], x1 = P.view.x[1], y0 = P.view.y[0], y1 = P.view.y[1];
    var sx = bb.width / (x1 - x0), sy = bb.height / (y1 - y0), W = Math.ceil(bb.width), H = Math.ceil(bb.height);
    var dpr = devicePixelRatio || 1, ds = Math.max(1, Math.round((s.stems ? 3 : 2) * dpr));
    ctx.save();
    ctx.beginPath();
    ctx.rect(bb.left, bb.top, bb.width, bb.height);
    ctx.clip();
    for (var k = 0; k < P.y.length; k++) {
      if (k !== P.active) continue;
      var Y = P.y[k], col = SERIES_COL[k % 8], i, px, py;
      ctx.fillStyle = col; ctx.strokeStyle = col; ctx.lineWidth = dpr;
      if (s.path) {
        // a path with consecutive samples in the same pixel merged
        ctx.beginPath();
        var lx = -1e9, ly = -1e9, started = false;
        for (i = 0; i < n; i++) {
          px = Math.round(bb.left + (X[i] - x0) * sx); py = Math.round(bb.top + (y1 - Y[i]) * sy);
          if (!isFinite(px) || !isFinite(py)) { started = false; continue; }
          if (px === lx && py === ly) continue;
          if (!started) { ctx.moveTo(px, py); started = true; } else ctx.lineTo(px, py);
          lx = px; ly = py;
        }
        ctx.stroke();
      } else if (s.stems) {
        for (i = 0; i < n; i++) {
          px = bb.left + (X[i] - x0) * sx; py = bb.top + (y1 - Y[i]) * sy;
          if (!(Y[i] > 0) || !isFinite(px)) continue;
          ctx.fillRect(px - dpr, py, 2 * dpr, bb.top + (y1 - 0) * sy - py);
        }
      } else {
        // the points are painted into a pixel buffer (a ds x ds square each) that is then
        // drawn over the grid in one call: O(n) whatever the zoom and the point count
        if (!P.off || P.off.width !== W || P.off.height !== H) {
          P.off = document.createElement('canvas');
          P.off.width = W; P.off.height = H;
          P.img = P.off.getContext('2d').createImageData(W, H);
        }
        var buf = new Uint32Array(P.img.data.buffer), rgb = parseInt(col.slice(1), 16);
        var pix = (255 << 24 | (rgb & 255) << 16 | (rgb & 0xff00) | rgb >> 16) >>> 0; // little-endian RGBA
        buf.fill(0);
        var h0 = ds >> 1;
        for (i = 0; i < n; i++) {
          var qx = Math.floor((X[i] - x0) * sx) - h0, qy = Math.floor((y1 - Y[i]) * sy) - h0;
          if (!(qx > -ds && qx < W && qy > -ds && qy < H)) continue;
          for (var a = Math.max(0, qy); a < Math.min(H, qy + ds); a++)
            for (var c = Math.max(0, qx), row = a * W; c < Math.min(W, qx + ds); c++) buf[row + c] = pix;
        }
        P.off.getContext('2d').putImageData(P.img, 0, 0);
        ctx.drawImage(P.off, bb.left, bb.top);
      }
    }
    if (P.sel != null && P.group) {
      ctx.fillStyle = '#e6194b';
      for (var j = 0; j < n; j++) {
        if (P.group[j] !== P.sel) continue;
        ctx.fillRect(bb.left + (X[j] - x0) * sx - 2 * dpr, bb.top + (y1 - P.y[P.active][j]) * sy - 2 * dpr, 4 * dpr, 4 * dpr);
      }
    }
    ctx.restore();
  };

  Plot.prototype.drawBands = function (u) {
    var P = this, s = P.spec, ctx = u.ctx, span = P.vmax - P.vmin || 1;
    ctx.save();
    ctx.beginPath();
    ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    ctx.clip();
    P.rows.forEach(function (row, r) {
      var bw = s.fmax / row.length;
      var ya = u.valToPos(r - 0.5, 'y', true), yb = u.valToPos(r + 0.5, 'y', true);
      for (var b = 0; b < row.length; b++) {
        var xa = u.valToPos(b * bw, 'x', true), xb = u.valToPos((b + 1) * bw, 'x', true);
        ctx.fillStyle = viridis((row[b] - P.vmin) / span);
        ctx.fillRect(xa, Math.min(ya, yb), Math.max(1, xb - xa + 0.5), Math.abs(yb - ya) + 0.5);
      }
    });
    ctx.restore();
  };

  Plot.prototype.drawMarkers = function (u) {
    var P = this, F = P.freqs;
    if (!F || !P.layers) return;
    var ctx = u.ctx, bb = u.bbox, dpr = devicePixelRatio || 1, x0 = P.view.x[0], x1 = P.view.x[1];
    var tol = P.spec.tol || 0, nh = P.nharm || 5;
    ctx.save();
    ctx.beginPath();
    ctx.rect(bb.left, bb.top, bb.width, bb.height);
    ctx.clip();
    ctx.font = Math.round(11 * dpr) + 'px sans-serif';
    FAM.forEach(function (fam, fi) {
      var f = F[fam.k];
      if (!P.layers[fam.k] || !(f > 0)) return;
      for (var h = 1; h <= nh; h++) {
        var c = h * f;
        if (c < x0 - f || c > x1 + f) continue;
        var px = u.valToPos(c, 'x', true);
        if (P.showTol && tol > 0) {
          var pa = u.valToPos(c * (1 - tol), 'x', true), pb = u.valToPos(c * (1 + tol), 'x', true);
          ctx.globalAlpha = 0.12; ctx.fillStyle = fam.col;
          ctx.fillRect(pa, bb.top, Math.max(1, pb - pa), bb.height);
          ctx.globalAlpha = 1;
        }
        ctx.strokeStyle = fam.col; ctx.lineWidth = dpr; ctx.setLineDash([]);
        ctx.beginPath(); ctx.moveTo(px, bb.top); ctx.lineTo(px, bb.top + bb.height); ctx.stroke();
        ctx.fillStyle = fam.col;
        ctx.fillText((h > 1 ? h + 'x' : '') + fam.lab, px + 2 * dpr, bb.top + (12 + 12 * fi) * dpr);
        if (P.showSb && fam.sb && F[fam.sb] > 0) {
          ctx.setLineDash([3 * dpr, 3 * dpr]);
          for (var m = -2; m <= 2; m++) {
            if (!m) continue;
            var ps = u.valToPos(c + m * F[fam.sb], 'x', true);
            if (P.showTol && tol > 0 && (m === -1 || m === 1)) {
              // the diagnosis searches the first sidebands within +-tol of the spacing
              var sa = u.valToPos(c + m * F[fam.sb] * (1 + (m < 0 ? 1 : -1) * tol), 'x', true);
              var sb = u.valToPos(c + m * F[fam.sb] * (1 + (m < 0 ? -1 : 1) * tol), 'x', true);
              ctx.globalAlpha = 0.12; ctx.fillStyle = fam.col;
              ctx.fillRect(Math.min(sa, sb), bb.top, Math.max(1, Math.abs(sb - sa)), bb.height);
              ctx.globalAlpha = 1;
            }
            ctx.beginPath(); ctx.moveTo(ps, bb.top + 0.3 * bb.height); ctx.lineTo(ps, bb.top + bb.height); ctx.stroke();
          }
          ctx.setLineDash([]);
        }
      }
    });
    ctx.restore();
  };

  Plot.prototype.drawCursor = function (u) {
    var P = this, hc = P.hc;
    if (!hc || !hc.on) return;
    var ctx = u.ctx, bb = u.bbox, dpr = devicePixelRatio || 1;
    ctx.save();
    ctx.beginPath();
    ctx.rect(bb.left, bb.top, bb.width, bb.height);
    ctx.clip();
    ctx.font = Math.round(11 * dpr) + 'px sans-serif';
    for (var k = 1; k <= hc.n; k++) {
      var px = u.valToPos(k * hc.f, 'x', true);
      ctx.strokeStyle = '#000'; ctx.lineWidth = 2 * dpr; ctx.setLineDash([6 * dpr, 4 * dpr]);
      ctx.beginPath(); ctx.moveTo(px, bb.top); ctx.lineTo(px, bb.top + bb.height); ctx.stroke();
      ctx.fillStyle = '#000';
      ctx.fillText(k + 'f', px + 3 * dpr, bb.top + bb.height - 6 * dpr);
      if (hc.sbOn) {
        ctx.strokeStyle = '#555'; ctx.lineWidth = dpr; ctx.setLineDash([2 * dpr, 3 * dpr]);
        [-1, 1].forEach(function (m) {
          var ps = u.valToPos(k * hc.f + m * hc.s, 'x', true);
          ctx.beginPath(); ctx.moveTo(ps, bb.top + 0.15 * bb.height); ctx.lineTo(ps, bb.top + bb.height); ctx.stroke();
        });
      }
    }
    ctx.restore();
  };

  /* which cursor line (harmonic k or sideband of harmonic k) is within 5 pixels of px */
  Plot.prototype.cursorHitAt = function (px) {
    var P = this, hc = P.hc, u = P.u, best = null, bd = 5;
    if (!hc || !hc.on) return null;
    for (var k = 1; k <= hc.n; k++) {
      var d = Math.abs(u.valToPos(k * hc.f, 'x') - px);
      if (d < bd) { bd = d; best = { t: 'h', k: k }; }
      if (hc.sbOn) [-1, 1].forEach(function (m) {
        var ds = Math.abs(u.valToPos(k * hc.f + m * hc.s, 'x') - px);
        if (ds < bd) { bd = ds; best = { t: 's', k: k }; }
      });
    }
    return best;
  };

  Plot.prototype.cursorDragTo = function (hit, xv) {
    var P = this, hc = P.hc;
    if (hit.t === 'h') { if (xv > 0) hc.f = xv / hit.k; } else hc.s = Math.abs(xv - hit.k * hc.f);
    hc.inF.value = Number(hc.f.toPrecision(7));
    hc.inS.value = Number(hc.s.toPrecision(7));
    P.u.redraw(false);
    P.onCursor(P.u);
  };

  /* ---- controls ---- */
  Plot.prototype.addControls = function () {
    var P = this, s = P.spec, c = P.controls;
    var btn = el('button', 'ctl', 'reset view');
    btn.type = 'button';
    btn.addEventListener('click', function () { P.reset(); });
    c.appendChild(btn);
    if (P.kind === 'lines' && P.allPositive) {
      P.logBox = checkbox(c, 'log amplitude', P.log, function (on) {
        P.log = on;
        P.build({ x: P.view.x.slice(), y: null });
      });
    }
    if (P.kind === 'lines' && P.y.length > 1) {
      s.names.forEach(function (nm, k) {
        checkbox(c, nm, true, function (on) { P.u.setSeries(k + 1, { show: on }); }).parentNode.style.color = SERIES_COL[k % 8];
      });
    }
    if (P.kind === 'points' && P.y.length > 1) {
      var sel = el('select', 'ctl');
      s.names.forEach(function (nm, k) { var o = el('option', null, nm); o.value = k; sel.appendChild(o); });
      sel.addEventListener('change', function () {
        P.active = Number(sel.value);
        P.full.y = P.yr[P.active].slice();
        P.build(null);
      });
      var l = el('label', 'ctl', 'show ');
      l.appendChild(sel);
      c.appendChild(l);
      P.select = sel;
    }
    if (P.kind === 'lines' && P.freqs) {
      var row = el('div', 'iplot-layers');
      row.appendChild(el('span', 'ctl-head', 'fault frequencies:'));
      P.layers = {};
      FAM.forEach(function (fam) {
        if (!(P.freqs[fam.k] > 0)) return;
        P.layers[fam.k] = fam.on;
        checkbox(row, fam.lab, fam.on, function (on) { P.layers[fam.k] = on; P.u.redraw(false); }).parentNode.style.color = fam.col;
      });
      P.nharm = 5;
      numbox(row, 'harmonics', 5, 1, function (v) { P.nharm = Math.max(1, Math.min(50, Math.round(v))); P.u.redraw(false); });
      P.showSb = false;
      checkbox(row, 'sidebands (BPFI +-shaft, 2xBSF +-FTF)', false, function (on) { P.showSb = on; P.u.redraw(false); });
      P.showTol = s.tol > 0;
      if (s.tol > 0) checkbox(row, 'fault bands +-' + fmt(100 * s.tol) + ' % (shaded)', true, function (on) { P.showTol = on; P.u.redraw(false); });
      P.host.insertBefore(row, P.box);
      var hrow = el('div', 'iplot-layers');
      var f0 = P.freqs.bpfo > 0 ? P.freqs.bpfo : (P.freqs.shaft > 0 ? P.freqs.shaft : 0.1 * P.full.x[1]);
      var hc = P.hc = { on: false, f: f0, n: 5, sbOn: false, s: P.freqs.shaft > 0 ? P.freqs.shaft : 0.01 * P.full.x[1] };
      checkbox(hrow, 'harmonic cursor (drag a line)', false, function (on) { hc.on = on; P.u.redraw(false); });
      hc.inF = numbox(hrow, 'f =', Number(hc.f.toPrecision(7)), 'any', function (v) { if (v > 0) { hc.f = v; P.u.redraw(false); } });
      numbox(hrow, 'n =', 5, 1, function (v) { hc.n = Math.max(1, Math.min(50, Math.round(v))); P.u.redraw(false); });
      checkbox(hrow, 'sideband cursor', false, function (on) { hc.sbOn = on; P.u.redraw(false); });
      hc.inS = numbox(hrow, 'spacing =', Number(hc.s.toPrecision(7)), 'any', function (v) { hc.s = Math.abs(v); P.u.redraw(false); });
      P.host.insertBefore(hrow, P.box);
      P.cursorHit = function (px) { return P.cursorHitAt(px); };
      P.cursorDrag = function (hit, xv) { P.cursorDragTo(hit, xv); };
    }
    if (P.kind === 'points' && P.group) P.setupGroups();
    var help = el('span', 'iplot-help', 'drag: zoom box \u00b7 wheel: zoom \u00b7 shift+drag: pan \u00b7 double-click: reset');
    c.appendChild(help);
  };

  /* ---- a sweep's bifurcation diagram: click a point ---- */
  Plot.prototype.setupGroups = function () {
    var P = this, s = P.spec;
    P.panel = el('div', 'iplot-panel');
    P.panel.appendChild(el('p', 'iplot-help', 'Click a point of the diagram: its sweep point\u2019s motion type, Poincar\u00e9 section, strongest lines and amplitude spectrum appear here.'));
    P.host.appendChild(P.panel);
    P.onClick = function (px, py) {
      var u = P.u, X = P.x, Y = P.y[P.active], n = X.length, best = -1, bd = 64;
      for (var i = 0; i < n; i++) {
        var dx = u.valToPos(X[i], 'x') - px, dy = u.valToPos(Y[i], 'y') - py, d = dx * dx + dy * dy;
        if (d < bd) { bd = d; best = i; }
      }
      if (best < 0) return;
      P.showGroup(P.group[best]);
    };
    P.showGroup = function (g) {
      [P.sub1, P.sub2, P.sub3].forEach(function (q) { if (q && q.u) q.u.destroy(); });
      P.sub1 = P.sub2 = P.sub3 = null;
      P.sel = g;
      P.u.redraw(false);
      P.panel.textContent = '';
      var h = el('p', 'iplot-pick', s.labels[g]);
      P.panel.dataset.group = g;
      P.panel.appendChild(h);
      var xs = [], ys = [];
      for (var i = 0; i < P.x.length; i++) if (P.group[i] === g) { xs.push(P.y[0][i]); ys.push(P.y.length > 1 ? P.y[1][i] : i); }
      var wrap = el('div', 'iplot-sub');
      P.panel.appendChild(wrap);
      var half = Math.max(320, Math.floor((P.width - 24) / 2));
      if (xs.length >= 1) {
        var a = el('div', 'iplot-subplot');
        wrap.appendChild(a);
        if (xs.length === 1) { xs.push(xs[0]); ys.push(ys[0]); }
        P.sub1 = new Plot(a, {
          kind: 'points', xlabel: s.names[0], ylabel: P.y.length > 1 ? s.names[1] : 'k', n: xs.length,
          note: xs.length + ' Poincar\u00e9 point(s) of this sweep point',
          y: null, names: [s.labels[g]]
        }, { height: 300, width: half, raw: { x: xs, y: [ys] } });
      }
      if (s.nlines) {
        var lf = P.lineF || (P.lineF = f32(s.line_f)), la = P.lineA || (P.lineA = f32(s.line_a));
        var fx = [], fa = [];
        for (var k = 0; k < s.nlines; k++) { var f = lf[g * s.nlines + k]; if (f > 0) { fx.push(f); fa.push(la[g * s.nlines + k]); } }
        if (fx.length) {
          fx.push(0); fa.push(0);
          var b = el('div', 'iplot-subplot');
          wrap.appendChild(b);
          P.sub2 = new Plot(b, {
            kind: 'points', stems: true, xlabel: 'frequency f (Hz)', ylabel: s.line_label || 'amplitude', n: fx.length,
            note: 'the ' + (fx.length - 1) + ' strongest spectral line(s) of this point',
            y: null, names: ['lines']
          }, { height: 300, width: half, raw: { x: fx, y: [fa] } });
        }
      }
      var sp = P.spectrumOf(g);
      if (sp) {
        var c = el('div', 'iplot-subplot iplot-spectrum');
        P.panel.appendChild(c);
        P.sub3 = new Plot(c, sp, { height: 320, width: P.width });
      }
    };
  };

  /* the amplitude spectrum kept for sweep point g, as a lines plot spec (or null): the
   * page holds every point's bins in one float32 string (spec), spec_n[g] bins at spec_df[g]
   * Hz each; with spec_w[g] > 1 each column of spec_w[g] bins is its minimum and maximum,
   * placed at the column's first and last bin */
  Plot.prototype.spectrumOf = function (g) {
    var P = this, s = P.spec;
    if (!s.spec || !s.spec_n || !(s.spec_n[g] >= 2)) return null;
    if (!P.specAll) {
      P.specAll = f32(s.spec);
      P.specOff = [];
      for (var q = 0, o = 0; q < s.spec_n.length; q++) {
        P.specOff.push(o);
        var w = s.spec_w[q], nb = s.spec_n[q];
        o += w > 1 ? 2 * Math.ceil(nb / w) : nb;
      }
    }
    var n = s.spec_n[g], df = s.spec_df[g], w = s.spec_w[g], m = w > 1 ? 2 * Math.ceil(n / w) : n;
    var y = P.specAll.subarray(P.specOff[g], P.specOff[g] + m);
    var spec = {
      kind: 'lines', xlabel: 'frequency f (Hz)', ylabel: s.spec_label || 'amplitude', n: m, y: [y],
      names: [s.spec_label || 'amplitude'], logy: true,
      note: 'amplitude spectrum of this point: ' + n + ' bins of ' + fmt(df) + ' Hz up to ' + fmt((n - 1) * df) + ' Hz' +
        (w > 1 ? ' (shown as the minimum and maximum of every ' + w + ' bins)' : '')
    };
    if (w > 1) {
      var x = new Float64Array(m);
      for (var c = 0; 2 * c < m; c++) { x[2 * c] = c * w * df; x[2 * c + 1] = Math.min(n - 1, (c + 1) * w - 1) * df; }
      spec.x = x;
    } else { spec.x0 = 0; spec.dx = df; }
    return spec;
  };

  // a Plot from plain arrays (the click panel's sub-plots)
  var decode0 = Plot.prototype.decode;
  Plot.prototype.decode = function () {
    if (this.opts.raw) {
      var r = this.opts.raw;
      this.x = Float64Array.from(r.x);
      this.y = r.y.map(function (a) { return Float64Array.from(a); });
      var xs = this.x, ys = this.y[0], xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
      for (var i = 0; i < xs.length; i++) { xmin = Math.min(xmin, xs[i]); xmax = Math.max(xmax, xs[i]); ymin = Math.min(ymin, ys[i]); ymax = Math.max(ymax, ys[i]); }
      if (!(xmax > xmin)) { var dx = Math.abs(xmin) * 0.01 || 1; xmin -= dx; xmax += dx; }
      if (!(ymax > ymin)) { var dy = Math.abs(ymin) * 0.01 || 1; ymin -= dy; ymax += dy; }
      if (this.spec.stems) ymin = Math.min(0, ymin);
      this.active = 0;
      this.full = { x: [xmin - 0.05 * (xmax - xmin), xmax + 0.05 * (xmax - xmin)], y: [ymin - 0.05 * (ymax - ymin), ymax + 0.05 * (ymax - ymin)] };
      return;
    }
    decode0.call(this);
  };

  function start() {
    var hosts = document.querySelectorAll('div.iplot[data-plot]'), ok = 0;
    for (var i = 0; i < hosts.length; i++) {
      var h = hosts[i], id = h.getAttribute('data-plot');
      try {
        var spec = JSON.parse(document.getElementById('spall-plot-' + id).textContent);
        h.parentNode.classList.add('live');
        var p = new Plot(h, spec);
        p.figure = Number(id);
        plots.push(p);
        ok++;
      } catch (e) {
        h.parentNode.classList.remove('live');
        document.body.setAttribute('data-plots-error', String(e && e.message ? e.message : e));
        if (window.console) console.error('spall report: plot ' + id + ': ' + e);
      }
    }
    document.body.setAttribute('data-plots-rendered', String(ok));
    document.body.setAttribute('data-plots', ok === hosts.length ? 'ok' : 'error');
  }
  window.spallViewer = { Plot: Plot }; // for the browser test (tests/cli/report_browser.py)
  if (typeof uPlot === 'undefined') {
    document.body.setAttribute('data-plots', 'error');
    document.body.setAttribute('data-plots-error', 'uPlot missing');
    return;
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start); else start();
})();
