// kicktrack report: interactive 3D view of each kick, hand-written on a 2D
// canvas (no library, no WebGL; docs/report.md says why). Reads the JSON in #kt-data:
//   {kicks: [{id, t[], p[x,y,z,...], q[w,x,y,z,...], speed[], peak, top, dir[2],
//             video[x,y,z,...]|null, vt[]|null}]}
// Each .kt-viewer[data-kick=k] gets a canvas that rotates with a drag, zooms
// with Ctrl + wheel or, after a click on it, with the wheel alone (until the
// pointer leaves it: otherwise the wheel and a vertical swipe scroll the page), has view presets (3D, side, top), and a time slider / play
// button that moves the foot along the path: its position, the sensor box and
// the sensor's axes (its orientation). Floor and height axes carry ticks in
// metres. window.ktViewers[k] exposes the camera and state for the tests;
// window.ktInitViewer(root, kick) starts a viewer for a kick's section loaded later
// (web/session.js; the kick's data then comes with it, not from #kt-data).
//
// Camera: orbit about the centre of the kick at `distance`, azimuth `yaw` and
// elevation `pitch`; the eye is centre + distance (cos p cos y, cos p sin y, sin p).
// Screen right r = f x z / |f x z| for the viewing direction f, screen up
// u = r x f; a point lands at focal * (d.r, d.u) / (d.f) (perspective, 40°).
(function () {
  'use strict';
  var COL = { imu: '#d62728', imuFaint: 'rgba(214,39,40,0.30)', video: '#1f77b4',
              ax: ['#e69f00', '#009e73', '#7b3294'], grid: '#e2e2e2', frame: '#777777',
              text: '#222222', muted: '#666666', shadow: 'rgba(120,120,120,0.40)' };
  var FONT = '12px "DejaVu Sans", Helvetica, Arial, sans-serif';
  var data = JSON.parse(document.getElementById('kt-data').textContent);
  window.ktViewers = [];

  function niceStep(span, count) {
    var raw = span / count, e = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / e;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * e;
  }
  function fmtTick(v, step) {
    var d = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    var s = v.toFixed(d);
    return s === '-0' || /^-0\.0*$/.test(s) ? s.slice(1) : s;
  }
  function rotate(q, v) {  // q = [w,x,y,z] Hamilton, v sensor -> world
    var w = q[0], x = q[1], y = q[2], z = q[3];
    var tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
    return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
  }
  function add(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
  function triples(flat) {
    var out = [];
    for (var i = 0; flat && i + 2 < flat.length; i += 3) out.push([flat[i], flat[i + 1], flat[i + 2]]);
    return out;
  }

  function Viewer(root, kick) {
    var canvas = root.querySelector('canvas'), ctx = canvas.getContext('2d');
    var slider = root.querySelector('input[type=range]'), play = root.querySelector('.kt-play');
    var rate = root.querySelector('.kt-rate'), readout = root.querySelector('.kt-readout');
    var n = kick.t.length, P = triples(kick.p), V = triples(kick.video), hasQ = kick.q.length === 4 * n;
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    P.concat(V).forEach(function (p) {
      for (var a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], p[a]); hi[a] = Math.max(hi[a], p[a]); }
    });
    var extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.2);
    var kickYaw = Math.atan2(kick.dir[1], kick.dir[0]);
    // the floor grid covers the path with a margin, in whole ticks; the camera looks at the box's centre
    var step = niceStep(extent, 5), z0 = Math.min(lo[2], 0);
    var g0 = [Math.floor((lo[0] - 0.15 * extent) / step) * step, Math.floor((lo[1] - 0.15 * extent) / step) * step];
    var g1 = [Math.ceil((hi[0] + 0.15 * extent) / step) * step, Math.ceil((hi[1] + 0.15 * extent) / step) * step];
    var zTop = Math.ceil(hi[2] / step - 1e-9) * step;
    var centre = [0.5 * (g0[0] + g1[0]), 0.5 * (g0[1] + g1[1]), 0.5 * (z0 + zTop)];
    var presets = {
      '3d': { yaw: kickYaw - Math.PI / 3, pitch: 0.35 },
      side: { yaw: kickYaw - Math.PI / 2, pitch: 0.0 },
      top: { yaw: kickYaw - Math.PI / 2, pitch: 1.56 }
    };
    var TAN = Math.tan(0.5 * 40 * Math.PI / 180);
    // the distance at which the box's eight corners fill the canvas with a margin
    function fit(view) {
      var cy = Math.cos(view.yaw), sy = Math.sin(view.yaw), cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
      var f = [-cp * cy, -cp * sy, -sp], r = [sy, -cy, 0], u = [r[1] * f[2], -r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
      var aspect = Math.max(canvas.clientWidth, 1) / Math.max(canvas.clientHeight, 1), d = 0;
      for (var k = 0; k < 8; k++) {
        var c = [(k & 1 ? g1[0] : g0[0]) - centre[0], (k & 2 ? g1[1] : g0[1]) - centre[1], (k & 4 ? zTop : z0) - centre[2]];
        var cr = Math.abs(c[0] * r[0] + c[1] * r[1]), cu = Math.abs(c[0] * u[0] + c[1] * u[1] + c[2] * u[2]);
        var cf = c[0] * f[0] + c[1] * f[1] + c[2] * f[2];
        d = Math.max(d, cu / (0.85 * TAN) - cf, cr / (0.85 * TAN * aspect) - cf);
      }
      return { yaw: view.yaw, pitch: view.pitch, distance: Math.max(d, 0.5 * extent) };
    }
    var cam = fit(presets['3d']);
    var home = Object.assign({}, cam);
    var state = { index: kick.peak, playing: false, draws: 0, lastTime: 0 };
    slider.max = String(n - 1);
    slider.value = String(state.index);

    function projector(W, H) {
      var cp = Math.cos(cam.pitch);
      var eye = [centre[0] + cam.distance * cp * Math.cos(cam.yaw), centre[1] + cam.distance * cp * Math.sin(cam.yaw),
                 centre[2] + cam.distance * Math.sin(cam.pitch)];
      var f = [centre[0] - eye[0], centre[1] - eye[1], centre[2] - eye[2]], fl = Math.hypot(f[0], f[1], f[2]);
      f = [f[0] / fl, f[1] / fl, f[2] / fl];
      var r = [f[1], -f[0], 0], rl = Math.hypot(r[0], r[1]) || 1;
      r = [r[0] / rl, r[1] / rl, 0];
      var u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
      var focal = 0.5 * H / TAN;
      var pr = function (p) {
        var d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
        var zc = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
        if (zc < 1e-3) return null;
        return [0.5 * W + focal * (d[0] * r[0] + d[1] * r[1] + d[2] * r[2]) / zc,
                0.5 * H - focal * (d[0] * u[0] + d[1] * u[1] + d[2] * u[2]) / zc, zc];
      };
      pr.forward = f;
      return pr;
    }
    function path(pr, pts, upto) {
      ctx.beginPath();
      var started = false;
      for (var k = 0; k < Math.min(pts.length, upto); k++) {
        var s = pr(pts[k]);
        if (!s || pts[k].some(function (c) { return c === null; })) { started = false; continue; }
        if (started) ctx.lineTo(s[0], s[1]); else ctx.moveTo(s[0], s[1]);
        started = true;
      }
      ctx.stroke();
    }
    function segment(pr, a, b, col, width, dash) {
      ctx.strokeStyle = col; ctx.lineWidth = width; ctx.setLineDash(dash || []);
      path(pr, [a, b], 2);
      ctx.setLineDash([]);
    }
    function text(s, x, y, col, align, bold) {  // with a white halo so that lines never hide it
      ctx.font = (bold ? 'bold ' : '') + FONT; ctx.textAlign = align || 'left'; ctx.textBaseline = 'middle';
      ctx.lineWidth = 3.5; ctx.strokeStyle = 'rgba(255,255,255,0.9)'; ctx.lineJoin = 'round';
      ctx.strokeText(s, x, y);
      ctx.fillStyle = col || COL.text; ctx.fillText(s, x, y);
    }
    function label3(pr, p, s, col, dx, dy, align, bold) {
      var q = pr(p);
      if (q) text(s, q[0] + (dx || 0), q[1] + (dy || 0), col, align, bold);
    }
    // a tick label is left out where it would overlap one already written (edge-on axes)
    var placed = [];
    function tickLabel(pr, p, s, dx, align) {
      var q = pr(p);
      if (!q) return;
      ctx.font = FONT;
      var w = ctx.measureText(s).width, x = q[0] + (dx || 0);
      var x0 = align === 'right' ? x - w : align === 'center' ? x - 0.5 * w : x;
      var box = [x0 - 3, q[1] - 8, x0 + w + 3, q[1] + 8];
      if (placed.some(function (b) { return box[0] < b[2] && b[0] < box[2] && box[1] < b[3] && b[1] < box[3]; })) return;
      placed.push(box);
      text(s, x, q[1], COL.muted, align);
    }
    function screenLength(pr, a, b) {
      var p = pr(a), q = pr(b);
      return p && q ? Math.hypot(p[0] - q[0], p[1] - q[1]) : 0;
    }
    function marker(pr, p, fill, stroke, shape, size) {
      var s = pr(p);
      if (!s) return;
      ctx.fillStyle = fill; ctx.strokeStyle = stroke; ctx.lineWidth = 1.6;
      ctx.beginPath();
      if (shape === 'diamond') {
        ctx.moveTo(s[0], s[1] - size * 1.3); ctx.lineTo(s[0] + size, s[1]);
        ctx.lineTo(s[0], s[1] + size * 1.3); ctx.lineTo(s[0] - size, s[1]); ctx.closePath();
      } else if (shape === 'triangle') {
        ctx.moveTo(s[0], s[1] - size * 1.2); ctx.lineTo(s[0] + size * 1.1, s[1] + size * 0.8);
        ctx.lineTo(s[0] - size * 1.1, s[1] + size * 0.8); ctx.closePath();
      } else {
        ctx.arc(s[0], s[1], size, 0, 2 * Math.PI);
      }
      ctx.fill(); ctx.stroke();
    }

    // floor grid, its x and y ticks along two edges, a height axis with ticks
    function axes(pr) {
      var g;
      placed = [];
      ctx.lineWidth = 1;
      for (g = g0[0]; g <= g1[0] + 1e-9; g += step) segment(pr, [g, g0[1], z0], [g, g1[1], z0], COL.grid, 1);
      for (g = g0[1]; g <= g1[1] + 1e-9; g += step) segment(pr, [g0[0], g, z0], [g1[0], g, z0], COL.grid, 1);
      // the edges nearest the viewer carry the labels
      var f = pr.forward, yEdge = f[1] > 0 ? g0[1] : g1[1], xEdge = f[0] > 0 ? g0[0] : g1[0];
      segment(pr, [g0[0], yEdge, z0], [g1[0], yEdge, z0], COL.frame, 1.2);
      segment(pr, [xEdge, g0[1], z0], [xEdge, g1[1], z0], COL.frame, 1.2);
      var out = 0.06 * extent;
      var ySide = yEdge === g0[1] ? -out : out, xSide = xEdge === g0[0] ? -out : out;
      // an axis seen end-on (shorter on screen than 60 px) gets no labels
      var showX = screenLength(pr, [g0[0], yEdge, z0], [g1[0], yEdge, z0]) > 60;
      var showY = screenLength(pr, [xEdge, g0[1], z0], [xEdge, g1[1], z0]) > 60;
      if (showX) {
        for (g = g0[0]; g <= g1[0] + 1e-9; g += step) tickLabel(pr, [g, yEdge + ySide, z0], fmtTick(g, step), 0, 'center');
        label3(pr, [0.5 * (g0[0] + g1[0]), yEdge + 3 * ySide, z0], 'x (m)', COL.text, 0, 0, 'center', true);
      }
      if (showY) {
        for (g = g0[1]; g <= g1[1] + 1e-9; g += step) tickLabel(pr, [xEdge + xSide, g, z0], fmtTick(g, step), 0, 'center');
        label3(pr, [xEdge + 3 * xSide, 0.5 * (g0[1] + g1[1]), z0], 'y (m)', COL.text, 0, 0, 'center', true);
      }
      // height axis at the far corner, so that it stands behind the path
      var zc = [f[0] > 0 ? g1[0] : g0[0], f[1] > 0 ? g1[1] : g0[1]];
      if (Math.abs(cam.pitch) > 1.2 || screenLength(pr, [zc[0], zc[1], z0], [zc[0], zc[1], zTop]) < 60) return;  // looking down
      segment(pr, [zc[0], zc[1], z0], [zc[0], zc[1], zTop], COL.frame, 1.2);
      for (g = Math.ceil(z0 / step - 1e-9) * step; g <= zTop + 1e-9; g += step) {
        segment(pr, [zc[0], zc[1], g], [zc[0] + 0.03 * extent, zc[1], g], COL.frame, 1);
        tickLabel(pr, [zc[0], zc[1], g], fmtTick(g, step), -8, 'right');
      }
      label3(pr, [zc[0], zc[1], zTop + 0.6 * step], 'z (m)', COL.text, 0, 0, 'center', true);
    }

    // the sensor box (a flat cuboid in the sensor frame) and its axes at sample i
    function foot(pr, i) {
      var p = P[i];
      if (!hasQ) { marker(pr, p, '#ffffff', COL.text, 'circle', 5); return; }
      var q = kick.q.slice(4 * i, 4 * i + 4), h = [0.06 * extent, 0.035 * extent, 0.015 * extent];
      var corner = function (sx, sy, sz) { return add(p, rotate(q, [sx * h[0], sy * h[1], sz * h[2]])); };
      var faces = [[[1, -1, -1], [1, 1, -1], [1, 1, 1], [1, -1, 1]], [[-1, -1, -1], [-1, -1, 1], [-1, 1, 1], [-1, 1, -1]],
                   [[-1, 1, -1], [-1, 1, 1], [1, 1, 1], [1, 1, -1]], [[-1, -1, -1], [1, -1, -1], [1, -1, 1], [-1, -1, 1]],
                   [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], [[-1, -1, -1], [-1, 1, -1], [1, 1, -1], [1, -1, -1]]];
      var drawn = faces.map(function (fc) {
        var s = fc.map(function (c) { return pr(corner(c[0], c[1], c[2])); });
        return { s: s, depth: s.reduce(function (m, v) { return m + (v ? v[2] : 0); }, 0) };
      }).filter(function (d) { return d.s.every(Boolean); });
      drawn.sort(function (a, b) { return b.depth - a.depth; });  // far faces first
      drawn.forEach(function (d, k) {
        ctx.beginPath(); ctx.moveTo(d.s[0][0], d.s[0][1]);
        for (var j = 1; j < 4; j++) ctx.lineTo(d.s[j][0], d.s[j][1]);
        ctx.closePath();
        ctx.fillStyle = k >= drawn.length - 3 ? 'rgba(60,60,60,0.55)' : 'rgba(60,60,60,0.25)';
        ctx.strokeStyle = '#333'; ctx.lineWidth = 1; ctx.fill(); ctx.stroke();
      });
      for (var a = 0; a < 3; a++) {
        var e = [0, 0, 0]; e[a] = 0.2 * extent;
        var tip = add(p, rotate(q, e));
        segment(pr, p, tip, COL.ax[a], 3.5);
        label3(pr, tip, ['x', 'y', 'z'][a], COL.ax[a], 6, -6, 'left', true);
      }
    }

    function draw() {
      var dpr = window.devicePixelRatio || 1, W = canvas.clientWidth, H = canvas.clientHeight;
      if (canvas.width !== Math.round(W * dpr) || canvas.height !== Math.round(H * dpr)) {
        canvas.width = Math.round(W * dpr); canvas.height = Math.round(H * dpr);
      }
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, W, H);
      var pr = projector(W, H);
      axes(pr);
      ctx.lineJoin = 'round';
      ctx.strokeStyle = COL.shadow; ctx.lineWidth = 1.2;
      path(pr, P.map(function (p) { return [p[0], p[1], z0]; }), n);
      ctx.strokeStyle = COL.imuFaint; ctx.lineWidth = 2; path(pr, P, n);
      ctx.strokeStyle = COL.imu; ctx.lineWidth = 3; path(pr, P, state.index + 1);
      // the video on top, dashed, so that both show where they agree
      if (V.length) { ctx.strokeStyle = COL.video; ctx.lineWidth = 2; ctx.setLineDash([7, 5]); path(pr, V, V.length); ctx.setLineDash([]); }
      if (kick.vt && V.length) {  // the video's foot at the same time
        var j = 0, t = kick.t[state.index];
        while (j < kick.vt.length - 1 && kick.vt[j + 1] <= t) j++;
        if (Math.abs(kick.vt[j] - t) < 0.05) marker(pr, V[j], '#ffffff', COL.video, 'circle', 4.5);
      }
      foot(pr, state.index);
      marker(pr, P[kick.top], COL.imu, '#111', 'triangle', 6);
      marker(pr, P[kick.peak], COL.imu, '#111', 'diamond', 6);
      // the two marker labels: right of their points, the left one moved to its point's left when they collide
      var sp = pr(P[kick.peak]), st = pr(P[kick.top]);
      var vPeak = kick.speed[kick.peak], inMps = document.body.classList.contains('mps');
      var peakText = 'peak speed ' + (inMps ? vPeak.toFixed(2) + ' m/s' : (3.6 * vPeak).toFixed(1) + ' km/h');
      var topText = 'backswing top';
      if (sp && st) {
        ctx.font = FONT;
        var lt = { x: st[0] + 10, y: st[1] - 12, w: ctx.measureText(topText).width, align: 'left' };
        var lp = { x: sp[0] + 10, y: sp[1] + 14, w: ctx.measureText(peakText).width, align: 'left' };
        var hit = function () { return lt.x < lp.x + lp.w && lp.x < lt.x + lt.w && Math.abs(lt.y - lp.y) < 16; };
        if (hit()) {
          var left = st[0] <= sp[0] ? lt : lp, pt = left === lt ? st : sp;
          left.x = pt[0] - 10 - left.w; left.align = 'right';
          if (hit()) { lt.y -= 10; lp.y += 10; }
        }
        text(topText, lt.align === 'right' ? lt.x + lt.w : lt.x, lt.y, COL.text, lt.align);
        text(peakText, lp.align === 'right' ? lp.x + lp.w : lp.x, lp.y, COL.text, lp.align);
      }
      var p = P[state.index];
      var sp = kick.speed[state.index], mps = document.body.classList.contains('mps');
      readout.textContent = 't = ' + kick.t[state.index].toFixed(3) + ' s   speed = ' +
        (mps ? sp.toFixed(2) + ' m/s' : (3.6 * sp).toFixed(1) + ' km/h') + '   position = (' + p[0].toFixed(2) + ', ' + p[1].toFixed(2) +
        ', ' + p[2].toFixed(2) + ') m';
      state.draws++;
    }

    function setIndex(k) { state.index = Math.max(0, Math.min(n - 1, k)); slider.value = String(state.index); draw(); }
    function stop() { state.playing = false; play.textContent = '▶ play'; }
    function tick(now) {
      if (!state.playing) return;
      var dt = state.lastTime ? (now - state.lastTime) / 1000 : 0;
      state.lastTime = now;
      state.clock = (state.clock === undefined ? kick.t[state.index] : state.clock) + dt * parseFloat(rate.value);
      var k = state.index;
      while (k < n - 1 && kick.t[k + 1] <= state.clock) k++;
      if (k === n - 1) { setIndex(n - 1); stop(); return; }
      state.index = k; slider.value = String(k); draw();
      requestAnimationFrame(tick);
    }
    play.addEventListener('click', function () {
      if (state.playing) { stop(); return; }
      if (state.index >= n - 1) state.index = 0;
      state.playing = true; state.lastTime = 0; state.clock = undefined; play.textContent = '❚❚ pause';
      requestAnimationFrame(tick);
    });
    slider.addEventListener('input', function () { stop(); setIndex(parseInt(slider.value, 10)); });
    root.querySelectorAll('[data-view]').forEach(function (b) {
      b.addEventListener('click', function () { Object.assign(cam, fit(presets[b.getAttribute('data-view')])); draw(); });
    });
    var drag = null, active = false;
    function activate(on) { active = on; root.classList.toggle('kt-active', on); }
    canvas.addEventListener('pointerdown', function (ev) {
      activate(true);
      drag = { x: ev.clientX, y: ev.clientY };
      canvas.setPointerCapture(ev.pointerId);
    });
    canvas.addEventListener('pointerleave', function () { if (!drag) activate(false); });
    canvas.addEventListener('keydown', function (ev) { if (ev.key === 'Escape') activate(false); });
    canvas.addEventListener('pointermove', function (ev) {
      if (!drag) return;
      cam.yaw -= (ev.clientX - drag.x) * 0.01;
      cam.pitch = Math.max(-1.45, Math.min(1.56, cam.pitch + (ev.clientY - drag.y) * 0.01));
      drag = { x: ev.clientX, y: ev.clientY };
      draw();
    });
    function endDrag() { drag = null; }
    canvas.addEventListener('pointerup', endDrag);
    canvas.addEventListener('pointercancel', endDrag);
    canvas.addEventListener('wheel', function (ev) {
      if (!ev.ctrlKey && !active) return;  // the page scrolls
      ev.preventDefault();
      cam.distance = Math.max(0.3 * home.distance, Math.min(6 * home.distance, cam.distance * Math.exp(ev.deltaY * 0.001)));
      draw();
    }, { passive: false });
    window.addEventListener('resize', draw);
    draw();
    return { camera: function () { return { yaw: cam.yaw, pitch: cam.pitch, distance: cam.distance }; },
             active: function () { return active; },
             state: function () { return { index: state.index, playing: state.playing, draws: state.draws, samples: n }; },
             setIndex: setIndex };
  }

  window.ktInitViewer = function (root, kick) {
    var k = parseInt(root.getAttribute('data-kick'), 10);
    window.ktViewers[k] = Viewer(root, kick);
    return window.ktViewers[k];
  };
  document.querySelectorAll('.kt-viewer').forEach(function (root) {
    var k = parseInt(root.getAttribute('data-kick'), 10);
    if (data.kicks[k]) window.ktViewers[k] = Viewer(root, data.kicks[k]);
  });
})();
