// Opens the sessions comparison page (`kicktrack report --in DIR1 DIR2 ... --out DIR`,
// DIR/report.html) in headless Chromium (harness.mjs) and uses it as a coach would:
//   node sessions_test.mjs REPORT_HTML SCREENSHOT_DIR --sessions N [--players "A|B|..."]
// Checks: one table column per session with its player (in the order given) and a
// link that opens that session's own report; the four figures drawn, one colour
// per session in each and the table's colour keys the same colours; every figure
// text inside its figure and over no other, in km/h and m/s; the km/h / m/s switch
// converts the table; no console message, no network request; nothing overflows
// horizontally at 768 px and 390 px.
import { join } from 'node:path';

import { checkNarrowScreens, closeChecked, makeChecker, openBrowser, openReport, parseArguments, textProblems } from './harness.mjs';

const { report, shots, value } =
  parseArguments('node sessions_test.mjs REPORT_HTML SCREENSHOT_DIR --sessions N [--players "A|B|..."]');
const sessions = parseInt(value('--sessions', '0'), 10);
const players = value('--players', '').split('|').filter((p) => p);
const { check, finish } = makeChecker();
const browser = await openBrowser({ consoleTypes: 'all' });
const { page } = browser;
try {
  await openReport(page, report);
  const info = await page.evaluate(() => {
    const table = document.querySelector('table.kt-sessions');
    const rows = table ? [...table.querySelectorAll('tbody tr')] : [];
    const row = (label) => {
      const r = rows.find((tr) => tr.cells[0].textContent.trim().startsWith(label));
      return r ? [...r.cells].slice(1).map((c) => c.innerText.trim()) : [];
    };
    return {
      heads: table ? [...table.querySelectorAll('thead th')].slice(1).map((th) => ({
        text: th.textContent.trim(),
        href: th.querySelector('a') ? th.querySelector('a').href : '',
        key: th.querySelector('.legend-key') ? getComputedStyle(th.querySelector('.legend-key')).backgroundColor : '',
      })) : [],
      players: row('player'),
      kicks: row('kicks'),
      median: row('median peak speed'),
      figures: [...document.querySelectorAll('figure[data-file] > svg')].map((svg) => ({
        file: svg.parentElement.getAttribute('data-file'),
        width: svg.getBoundingClientRect().width,
        // the colours drawn: strokes and fills of lines, markers and bars, not the axes' greys and black
        colours: [...new Set([...svg.querySelectorAll('polyline, polygon, circle, rect, line, path')]
          .flatMap((e) => [e.getAttribute('stroke'), e.getAttribute('fill')])
          .filter((c) => c && /^#[0-9a-f]{6}$/i.test(c))
          .map((c) => c.toLowerCase())
          .filter((c) => { const v = [1, 3, 5].map((i) => parseInt(c.slice(i, i + 2), 16));
                           return Math.max(...v) - Math.min(...v) > 40; }))],
      })),
    };
  });
  check(info.heads.length === sessions, `one column per session (${sessions})`, info.heads.map((h) => h.text).join(' | '));
  if (players.length)
    check(JSON.stringify(info.players) === JSON.stringify(players), 'each column names its player, in the order given',
          info.players.join(' | '));
  check(info.kicks.length === sessions && info.kicks.every((k) => /^\d+ \(\d+\)$/.test(k) && parseInt(k, 10) > 0),
        'each session counts its kicks (and the flagged ones)', info.kicks.join(' | '));
  check(info.figures.length === 4 && info.figures.every((f) => f.width > 200), 'the four comparison figures are drawn',
        info.figures.map((f) => `${f.file} ${Math.round(f.width)} px`).join(', '));
  const keys = info.heads.map((h) => h.key);
  check(new Set(keys).size === sessions, 'each session has its own colour key in the table', keys.join(' '));
  const hex = (rgb) => '#' + (rgb.match(/\d+/g) || []).slice(0, 3).map((v) => Number(v).toString(16).padStart(2, '0')).join('');
  const keyHex = keys.map(hex);
  for (const f of info.figures)
    check(keyHex.every((k) => f.colours.includes(k)) && f.colours.every((c) => keyHex.includes(c)),
          `${f.file} draws each session in its table colour, and no other colour`, f.colours.join(' '));
  await page.screenshot({ path: join(shots, 'sessions_top.png') });
  await page.screenshot({ path: join(shots, 'sessions_full.png'), fullPage: true });

  const t = await textProblems(page);
  check(t.texts > 20 && t.problems.length === 0, 'every figure text is inside its figure and over no other (km/h)',
        t.problems.slice(0, 8).join(' | ') || `${t.texts} texts`);

  // units: km/h by default, m/s after the switch
  const medians = () => page.evaluate(() => {
    const r = [...document.querySelectorAll('table.kt-sessions tbody tr')]
      .find((tr) => tr.cells[0].textContent.trim().startsWith('median peak speed'));
    return [...r.cells].slice(1).map((c) => parseFloat(c.innerText));
  });
  const kmh = await medians();
  await page.locator('[data-units="mps"]').click();
  const mps = await medians();
  check(kmh.length === sessions && kmh.every((v, i) => Math.abs(v - 3.6 * mps[i]) < 0.2 && v > 0),
        'the m/s switch shows the medians in m/s', `${kmh.join(', ')} km/h -> ${mps.join(', ')} m/s`);
  const t2 = await textProblems(page);
  check(t2.problems.length === 0, 'no figure text out of place in m/s either', t2.problems.slice(0, 8).join(' | '));
  await page.locator('[data-units="kmh"]').click();
  check(JSON.stringify(await medians()) === JSON.stringify(kmh), 'and back to km/h');

  await checkNarrowScreens(page, check, shots, 'sessions');

  // each session's name opens its own report
  await page.setViewportSize({ width: 1400, height: 1000 });
  for (const [i, h] of info.heads.entries()) {
    const ok = h.href.startsWith('file:') && h.href.endsWith('/report.html');
    let rows = 0;
    if (ok) {
      await page.goto(h.href, { waitUntil: 'load' });
      await page.waitForFunction(() => window.ktReady === true, null, { timeout: 60000 });
      rows = await page.evaluate(() => document.querySelectorAll('table.kt-summary tbody tr').length);
    }
    check(ok && rows === parseInt(info.kicks[i], 10), `session ${i + 1}'s link opens its report with its kicks`,
          `${h.href}: ${rows} rows`);
  }
} catch (e) {
  check(false, 'the page could be driven', String(e && e.stack || e));
} finally {
  await closeChecked(browser, check);
}
finish('browser (sessions)');
