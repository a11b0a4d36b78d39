// Opens the report of a long session (hundreds of kicks) in headless Chromium
// (Debian's /usr/bin/chromium via playwright-core, as report_test.mjs) and uses
// it as a coach would:
//   node session_test.mjs REPORT_HTML SCREENSHOT_DIR [--min-kicks N]
// Checks: the page size (< 10 MB with everything it loads at first), no console
// message of any kind, no network request, no text of a figure outside its SVG
// or over another text, the kick table sorts, the km/h / m/s switch, a kick's
// detail opens on demand (its 3D view drawn, the kick highlighted in the
// comparison figures), the wheel over the 3D view scrolls the page (Ctrl + wheel
// zooms), nothing overflows horizontally at 390 px and 768 px. The load time
// (navigation start to window.ktReady) is measured and printed, not asserted:
// speed is a benchmark's business. Measurements go to SCREENSHOT_DIR/measured.json.
import { statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { checkNarrowScreens, closeChecked, makeChecker, openBrowser, openReport, parseArguments, textProblems } from './harness.mjs';

const { report, shots: shotsArg, value } = parseArguments('node session_test.mjs REPORT_HTML SCREENSHOT_DIR [--min-kicks N]');
const minKicks = parseInt(value('--min-kicks', '100'), 10);
const { check, finish } = makeChecker();
const browser = await openBrowser({ consoleTypes: 'all' });
const { page, loaded } = browser;
const measured = { page_bytes: statSync(report).size };
try {
  await openReport(page, report, 60000);
  measured.load_ms = await page.evaluate(() => performance.now());
  console.log(`# load time (navigation start to ktReady): ${measured.load_ms.toFixed(0)} ms`);
  console.log(`# report.html: ${(measured.page_bytes / 1e6).toFixed(2)} MB`);
  check(measured.page_bytes < 10e6, 'the page is under 10 MB', `${measured.page_bytes} bytes`);
  check(loaded.length === 1, 'opening the page loads nothing but report.html', loaded.join(' '));

  const info = await page.evaluate(() => ({
    rows: document.querySelectorAll('table.kt-summary tbody tr').length,
    details: document.querySelectorAll('section.kt-kick').length,
    lazy: window.ktLazyKicks,
    height: document.documentElement.scrollHeight,
    figures: document.querySelectorAll('figure > svg').length,
  }));
  measured.kicks = info.rows;
  measured.page_height_px = info.height;
  check(info.rows >= minKicks, `the kick table has a row per kick (at least ${minKicks})`, `${info.rows} rows`);
  check(info.lazy === true && info.details === 0, 'no kick detail is in the page before one is chosen', JSON.stringify(info));
  check(info.height < 20000, 'the page is a session summary, not every kick', `${info.height} px tall`);
  await page.screenshot({ path: join(shotsArg, 'session_top.png') });
  await page.screenshot({ path: join(shotsArg, 'session_full.png'), fullPage: true });

  const t = await textProblems(page);
  check(t.texts > 100 && t.problems.length === 0, 'every figure text is inside its figure and over no other (km/h)',
        t.problems.slice(0, 8).join(' | ') || `${t.texts} texts`);

  // units: km/h by default, m/s after the switch (table and figures)
  const cell = () => page.evaluate(() => document.querySelector('table.kt-summary tbody tr td:nth-child(3)').innerText.trim());
  const kmh = await cell();
  await page.locator('[data-units="mps"]').click();
  const mps = await cell();
  check(Math.abs(parseFloat(kmh) - 3.6 * parseFloat(mps)) < 0.1, 'the m/s switch shows the table in m/s', `${kmh} km/h -> ${mps} m/s`);
  const axis = await page.evaluate(() => [...document.querySelectorAll('figure[data-file="kicks_speed.svg"] text')]
    .filter((e) => e.getBoundingClientRect().width > 0).map((e) => e.textContent).join(' | '));
  check(/speed \(m\/s\)/.test(axis) && !/km\/h/.test(axis), 'the m/s switch relabels the figures', axis.slice(0, 120));
  const t2 = await textProblems(page);
  check(t2.problems.length === 0, 'no figure text out of place in m/s either', t2.problems.slice(0, 8).join(' | '));
  await page.locator('[data-units="kmh"]').click();
  check(await cell() === kmh, 'and back to km/h');
  const clock = await page.locator('[data-time="elapsed"]').count();
  if (clock) {
    const time = () => page.evaluate(() => document.querySelector('table.kt-summary tbody tr td:nth-child(2)').innerText.trim());
    const c0 = await time();
    await page.locator('[data-time="elapsed"]').click();
    const c1 = await time();
    check(/^\d\d:\d\d:\d\d$/.test(c0) && /^\d+:\d\d$/.test(c1), 'clock time or m:ss', `${c0} -> ${c1}`);
    await page.locator('[data-time="clock"]').click();
  }

  // sorting by peak speed, both ways
  const speeds = () => page.evaluate(() =>
    [...document.querySelectorAll('table.kt-summary tbody tr')].map((r) => parseFloat(r.cells[2].getAttribute('data-v'))));
  const header = page.locator('table.kt-summary thead th', { hasText: 'peak speed' });
  await header.click();
  const up = await speeds();
  check(up.every((v, i) => i === 0 || up[i - 1] <= v), 'a click on "peak speed" sorts the kicks up');
  await header.click();
  const down = await speeds();
  check(down.every((v, i) => i === 0 || down[i - 1] >= v), 'a second click sorts them down');
  const fastest = await page.evaluate(() => parseInt(document.querySelector('table.kt-summary tbody tr').getAttribute('data-kick'), 10));

  // the fastest kick's detail, on demand
  const start = Date.now();
  await page.locator(`table.kt-summary tbody tr[data-kick="${fastest}"]`).click();
  await page.waitForFunction((n) => window.ktDetailLoaded === n && window.ktViewers[n - 1], fastest, { timeout: 10000 });
  measured.detail_ms = Date.now() - start;
  console.log(`# kick ${fastest}'s detail opened in ${measured.detail_ms} ms`);
  const detail = await page.evaluate((n) => ({
    sections: document.querySelectorAll('section.kt-kick').length,
    figures: document.querySelectorAll(`#kick${n} figure > svg`).length,
    highlight: document.querySelectorAll('g.kt-highlight polyline, g.kt-highlight circle').length,
    selected: document.querySelectorAll('tr.selected').length,
  }), fastest);
  check(detail.sections === 1 && detail.figures >= 4, `kick ${fastest}'s detail opens with its figures`, JSON.stringify(detail));
  check(detail.highlight >= 2 && detail.selected >= 1, 'the chosen kick is highlighted in the figures and the table', JSON.stringify(detail));
  const viewer = page.locator(`#kick${fastest} .kt-viewer`);
  const canvas = viewer.locator('canvas');
  await canvas.scrollIntoViewIfNeeded();
  const red = await page.evaluate((n) => {
    const c = document.querySelector(`#kick${n} canvas`);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let k = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 150 && d[i + 1] < 90 && d[i + 2] < 90) k++;
    return k;
  }, fastest);
  check(red > 200, 'its 3D view is drawn', `${red} red pixels`);
  const td = await textProblems(page);
  check(td.problems.length === 0, 'the detail figures\' texts are in place', td.problems.slice(0, 8).join(' | '));
  await page.screenshot({ path: join(shotsArg, 'session_detail.png') });

  // the wheel over the 3D view scrolls the page; Ctrl + wheel zooms
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const cam0 = await page.evaluate((n) => window.ktViewers[n - 1].camera(), fastest);
  const y0 = await page.evaluate(() => window.scrollY);
  await page.mouse.wheel(0, 400);
  await page.waitForTimeout(200);
  const y1 = await page.evaluate(() => window.scrollY);
  const cam1 = await page.evaluate((n) => window.ktViewers[n - 1].camera(), fastest);
  check(y1 > y0 + 100 && cam1.distance === cam0.distance, 'the wheel over the 3D view scrolls the page', `scrollY ${y0} -> ${y1}`);
  await canvas.scrollIntoViewIfNeeded();
  const box2 = await canvas.boundingBox();
  await page.mouse.move(box2.x + box2.width / 2, box2.y + box2.height / 2);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, 400);
  await page.keyboard.up('Control');
  await page.waitForTimeout(100);
  const cam2 = await page.evaluate((n) => window.ktViewers[n - 1].camera(), fastest);
  check(cam2.distance > cam0.distance * 1.2, 'Ctrl + wheel zooms the 3D view', `${cam0.distance} -> ${cam2.distance}`);

  // another kick replaces the detail (one at a time)
  await page.locator('table.kt-summary tbody tr').nth(5).click();
  await page.waitForFunction((n) => window.ktDetailLoaded !== n, fastest, { timeout: 10000 });
  check(await page.locator('section.kt-kick').count() === 1, 'choosing another kick replaces the detail');

  // narrow screens: nothing wider than the window
  await checkNarrowScreens(page, check, shotsArg, 'session');
} catch (e) {
  check(false, 'the page could be driven', String(e && e.stack || e));
} finally {
  await closeChecked(browser, check);
}
writeFileSync(join(shotsArg, 'measured.json'), JSON.stringify(measured, null, 2) + '\n');
finish('browser (session)');
