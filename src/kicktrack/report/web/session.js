// kicktrack report: the session part of the page. Sorts the tables (a click on
// a column heading), switches km/h / m/s and clock time / m:ss (classes on
// <body>, the style sheet shows one of each pair), and selects a kick (a click
// on its row or link, or #kick<N> in the address): the row is marked, the kick
// is drawn in black into every figure's highlight layer (<g class="kt-highlight"
// data-map="x0 x1 left width y0 y1 top height">, from the curves in #kt-session),
// and its detail is shown: the section in the page, or, for a long session
// (window.ktLazyKicks), kicks/kick<N>.js beside the page, which calls
// window.ktKickDetail(N, html, viewData). window.ktReady is set when done.
(function () {
  'use strict';
  var body = document.body;
  var session = JSON.parse(document.getElementById('kt-session').textContent);
  var SVGNS = 'http://www.w3.org/2000/svg';
  var pending = null;
  window.ktSelected = 0;

  function press(attr, value) {
    document.querySelectorAll('[' + attr + ']').forEach(function (b) {
      b.setAttribute('aria-pressed', String(b.getAttribute(attr) === value));
    });
  }
  document.querySelectorAll('[data-units]').forEach(function (b) {
    b.addEventListener('click', function () {
      var v = b.getAttribute('data-units');
      body.classList.toggle('kmh', v === 'kmh');
      body.classList.toggle('mps', v === 'mps');
      press('data-units', v);
      (window.ktViewers || []).forEach(function (w) { if (w && w.setIndex) w.setIndex(w.state().index); });
    });
  });
  document.querySelectorAll('[data-time]').forEach(function (b) {
    b.addEventListener('click', function () {
      var v = b.getAttribute('data-time');
      body.classList.toggle('clock', v === 'clock');
      press('data-time', v);
    });
  });
  document.querySelectorAll('.kt-print').forEach(function (b) { b.addEventListener('click', function () { window.print(); }); });

  function sortBy(table, col, th) {
    var asc = th.getAttribute('aria-sort') !== 'ascending';
    table.querySelectorAll('thead th').forEach(function (h) { h.removeAttribute('aria-sort'); });
    th.setAttribute('aria-sort', asc ? 'ascending' : 'descending');
    var num = th.getAttribute('data-sort') === 'num';
    var tbody = table.tBodies[0];
    var rows = Array.prototype.slice.call(tbody.rows);
    rows.sort(function (a, b) {
      var x = a.cells[col], y = b.cells[col], c;
      if (num) c = parseFloat(x.getAttribute('data-v')) - parseFloat(y.getAttribute('data-v'));
      else c = x.textContent.localeCompare(y.textContent);
      if (c === 0) c = parseInt(a.getAttribute('data-kick'), 10) - parseInt(b.getAttribute('data-kick'), 10);
      return asc ? c : -c;
    });
    var frag = document.createDocumentFragment();
    rows.forEach(function (r) { frag.appendChild(r); });
    tbody.appendChild(frag);
  }
  document.querySelectorAll('table.kt-sortable').forEach(function (table) {
    table.querySelectorAll('thead th').forEach(function (th, col) {
      th.tabIndex = 0;
      th.addEventListener('click', function () { sortBy(table, col, th); });
      th.addEventListener('keydown', function (ev) { if (ev.key === 'Enter') sortBy(table, col, th); });
    });
  });

  function el(name, attrs) {
    var e = document.createElementNS(SVGNS, name);
    Object.keys(attrs).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    return e;
  }
  function drawHighlights(n) {
    var kick = session.kicks[n - 1];
    document.querySelectorAll('g.kt-highlight').forEach(function (g) {
      while (g.firstChild) g.removeChild(g.firstChild);
      if (!kick) return;
      var m = g.getAttribute('data-map').split(' ').map(Number);
      var px = function (x) { return m[2] + (x - m[0]) / (m[1] - m[0]) * m[3]; };
      var py = function (y) { return m[6] + m[7] - (y - m[4]) / (m[5] - m[4]) * m[7]; };
      var fig = g.closest('figure'), file = fig ? fig.getAttribute('data-file') : '';
      if (file === 'kicks_speed.svg' || file === 'kicks_height.svg') {
        var ys = file === 'kicks_speed.svg' ? kick.speed : kick.height, pts = [];
        for (var i = 0; i < session.grid.length; i++)
          if (ys[i] !== null) pts.push(px(session.grid[i]).toFixed(1) + ',' + py(ys[i]).toFixed(1));
        g.appendChild(el('polyline', { points: pts.join(' '), fill: 'none', stroke: '#111111', 'stroke-width': 2 }));
      } else {
        var y = file === 'kicks_peak_speed_time.svg' ? kick.v : kick.h;
        g.appendChild(el('circle', { cx: px(kick.t), cy: py(y), r: 7, fill: 'none', stroke: '#111111', 'stroke-width': 2 }));
      }
    });
  }

  function showDetail(n, scroll) {
    var sec = document.getElementById('kick' + n);
    if (sec) { if (scroll) sec.scrollIntoView(); return; }
    if (!window.ktLazyKicks || !session.kicks[n - 1]) return;
    pending = { n: n, scroll: scroll };
    var s = document.createElement('script');
    s.src = 'kicks/kick' + n + '.js';
    s.onerror = function () {
      var hint = document.getElementById('kt-detail-hint');
      if (hint) hint.querySelector('p').textContent = 'Kick ' + n + '\u2019s detail could not be read from kicks/kick' +
        n + '.js: keep the kicks folder beside report.html.';
    };
    document.head.appendChild(s);
  }
  window.ktKickDetail = function (n, html, view) {
    var box = document.getElementById('kt-details');
    box.querySelectorAll('section.kt-kick').forEach(function (s) { s.remove(); });  // one detail at a time
    var hint = document.getElementById('kt-detail-hint');
    if (hint) hint.hidden = true;
    box.insertAdjacentHTML('beforeend', html);
    var sec = document.getElementById('kick' + n), root = sec && sec.querySelector('.kt-viewer');
    if (root && window.ktInitViewer) window.ktInitViewer(root, view);
    window.ktDetailLoaded = n;
    if (pending && pending.n === n && pending.scroll) sec.scrollIntoView();
    pending = null;
  };

  function select(n, scroll) {
    if (!session.kicks[n - 1]) return;
    window.ktSelected = n;
    document.querySelectorAll('tr.selected').forEach(function (r) { r.classList.remove('selected'); });
    document.querySelectorAll('tr[data-kick="' + n + '"]').forEach(function (r) { r.classList.add('selected'); });
    drawHighlights(n);
    showDetail(n, scroll);
  }
  window.ktSelect = select;
  document.addEventListener('click', function (ev) {
    var t = ev.target.closest('a.kt-open, table.kt-sortable tbody tr[data-kick]');
    if (!t) return;
    ev.preventDefault();
    var n = parseInt(t.getAttribute('data-kick'), 10);
    if (history.replaceState) history.replaceState(null, '', '#kick' + n);
    select(n, true);
  });
  var m = /^#kick(\d+)$/.exec(location.hash);
  if (m) select(parseInt(m[1], 10), true);
  else if (session.kicks.length) drawHighlights(0);
  window.ktReady = true;
})();
