// Opens a kicktrack report.html in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core) and checks it as a person would use it:
//   node report_test.mjs REPORT_HTML SCREENSHOT_DIR [--expect-video]
// Fails on any console error, page error or network request (the page must be
// self-contained), when the 3D view is missing, or when a drag, the wheel, the
// time slider, the play button or the view presets do not change the view, or
// when an IMU line is not red or a video line not blue. Saves screenshots of
// the page, the 3D view in several states and every figure (figures/*.png).
import { mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';

import { closeChecked, makeChecker, openBrowser, openReport, parseArguments } from './harness.mjs';

const { report, shots: shotsArg, flags } =
  parseArguments('node report_test.mjs REPORT_HTML SCREENSHOT_DIR [--expect-video]');
const expectVideo = flags.includes('--expect-video');
const { check, finish } = makeChecker();
const browser = await openBrowser({ consoleTypes: 'error' });
const { page } = browser;
try {
  await openReport(page, report);

  const info = await page.evaluate(() => ({
    viewers: document.querySelectorAll('.kt-viewer').length,
    api: (window.ktViewers || []).length,
    figures: document.querySelectorAll('figure[data-file] > svg.kt-figure').length,
    emptyFigures: [...document.querySelectorAll('figure[data-file] > svg.kt-figure')].filter((s) => s.getBoundingClientRect().width < 50).length,
    kicks: document.querySelectorAll('section.kt-kick').length,
    summaryRows: document.querySelectorAll('table.kt-summary tbody tr').length,
    videoLines: document.querySelectorAll('svg .series.video').length,
    title: document.title,
  }));
  check(info.kicks >= 1, 'the page has a section per kick', JSON.stringify(info));
  check(info.viewers === info.kicks && info.api === info.kicks, 'one interactive 3D view per kick', JSON.stringify(info));
  check(info.figures >= 1 + 6 * info.kicks, 'the figures are inline SVG', `${info.figures} figures`);
  check(info.emptyFigures === 0, 'every figure is laid out with a visible size');
  check(info.summaryRows >= info.kicks, 'the summary table lists every kick');
  if (expectVideo) check(info.videoLines > 0, 'the video trajectory is overlaid');

  await page.screenshot({ path: join(shotsArg, 'report_top.png') });
  await page.screenshot({ path: join(shotsArg, 'report_full.png'), fullPage: true });

  const viewer = page.locator('.kt-viewer[data-kick="0"]');
  const canvas = viewer.locator('canvas');
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  check(box && box.width > 300 && box.height > 200, 'the 3D canvas is visible', JSON.stringify(box));
  const pixels = () => page.evaluate(() => document.querySelector('.kt-viewer[data-kick="0"] canvas').toDataURL());
  const camera = () => page.evaluate(() => window.ktViewers[0].camera());
  const state = () => page.evaluate(() => window.ktViewers[0].state());
  const inked = await page.evaluate(() => {
    const c = document.querySelector('.kt-viewer[data-kick="0"] canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let red = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 150 && d[i + 1] < 90 && d[i + 2] < 90) red++;
    return red;
  });
  check(inked > 200, 'the IMU path is drawn in the 3D view (red pixels)', `${inked} red pixels`);
  await viewer.screenshot({ path: join(shotsArg, 'viewer_before.png') });

  const cam0 = await camera(), pix0 = await pixels();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(cx + 16 * k, cy + 5 * k);
  await page.mouse.up();
  const cam1 = await camera(), pix1 = await pixels();
  check(Math.abs(cam1.yaw - cam0.yaw) > 0.5, 'a drag rotates the camera (yaw)', `${cam0.yaw} -> ${cam1.yaw}`);
  check(Math.abs(cam1.pitch - cam0.pitch) > 0.1, 'a drag tilts the camera (pitch)', `${cam0.pitch} -> ${cam1.pitch}`);
  check(pix1 !== pix0, 'the canvas pixels change after the drag');
  await viewer.screenshot({ path: join(shotsArg, 'viewer_after_drag.png') });

  await page.mouse.move(cx, cy);
  await page.mouse.wheel(0, 500);
  await page.waitForTimeout(100);
  const cam2 = await camera();
  check(cam2.distance > cam1.distance * 1.2, 'the wheel zooms out', `${cam1.distance} -> ${cam2.distance}`);

  await viewer.locator('[data-view="3d"]').click();  // back to the first view for the time checks
  const readout0 = await viewer.locator('.kt-readout').textContent();
  await viewer.locator('input[type=range]').fill('0');
  const st0 = await state();
  const readout1 = await viewer.locator('.kt-readout').textContent();
  check(st0.index === 0 && readout1 !== readout0, 'the time slider moves the foot', `${readout0} -> ${readout1}`);
  await viewer.locator('.kt-play').click();
  await page.waitForTimeout(600);
  const st1 = await state();
  check(st1.index > 0, 'play animates the foot along the path', `index ${st1.index}`);
  await viewer.locator('.kt-play').click();
  await viewer.screenshot({ path: join(shotsArg, 'viewer_playing.png') });
  await viewer.locator('[data-view="side"]').click();
  const camSide = await camera();
  check(Math.abs(camSide.pitch) < 1e-6, 'the side preset looks horizontally', JSON.stringify(camSide));
  await viewer.screenshot({ path: join(shotsArg, 'viewer_side.png') });
  await viewer.locator('[data-view="top"]').click();
  const camTop = await camera();
  check(camTop.pitch > 1.5, 'the top preset looks down', JSON.stringify(camTop));
  await viewer.screenshot({ path: join(shotsArg, 'viewer_top.png') });
  await viewer.locator('[data-view="3d"]').click();
  const camBack = await camera();
  check(Math.abs(camBack.yaw - cam0.yaw) < 1e-9 && Math.abs(camBack.distance - cam0.distance) < 1e-9,
        'the 3D preset restores the first view', `${JSON.stringify(cam0)} vs ${JSON.stringify(camBack)}`);

  // one colour for each source in every figure: IMU in shades of red, video blue
  const colours = await page.evaluate(() => {
    const strokes = (sel) => [...document.querySelectorAll(sel)].map((e) => e.getAttribute('stroke'));
    return { imu: strokes('svg .series.imu polyline'), video: strokes('svg .series.video polyline') };
  });
  const reddish = (c) => /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.test(c) &&
    parseInt(c.slice(1, 3), 16) > 1.4 * Math.max(parseInt(c.slice(3, 5), 16), parseInt(c.slice(5, 7), 16));
  check(colours.imu.length > 0 && colours.imu.every(reddish), 'every IMU line is red',
        [...new Set(colours.imu)].join(' '));
  check(colours.video.every((c) => c === '#1f77b4'), 'every video line is blue', [...new Set(colours.video)].join(' '));

  // each figure on its own, for a person to look at
  const figDir = join(shotsArg, 'figures');
  mkdirSync(figDir, { recursive: true });
  const files = await page.evaluate(() => [...document.querySelectorAll('figure[data-file]')].map((f) => f.getAttribute('data-file')));
  for (const f of files)
    await page.locator(`figure[data-file="${f}"]`).screenshot({ path: join(figDir, f.replace(/\.svg$/, '.png')) });
  check(files.length === info.figures, 'every figure was photographed', `${files.length} of ${info.figures}`);

} catch (e) {
  check(false, 'the page could be driven', String(e && e.stack || e));
} finally {
  await closeChecked(browser, check);
}
console.log(`screenshots in ${resolve(shotsArg)}`);
finish('browser');
