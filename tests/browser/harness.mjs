// What the browser tests of the report share: the command line, Debian's headless
// Chromium driven by playwright-core with every request outside file: and data:
// refused, the console collected, tap-style checks, and the layout checks done on
// every page (figure texts in place, nothing wider than the window).
import { existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

/// `node NAME REPORT_HTML SCREENSHOT_DIR [flags]`: the report's absolute path, the
/// screenshot folder (made) and the flags; exits 2 on a bad command line and 1 when
/// the report, Chromium or playwright-core is missing.
export function parseArguments(usage) {
  const [reportArg, shotsArg, ...flags] = process.argv.slice(2);
  if (!reportArg || !shotsArg) {
    console.error(`usage: ${usage}`);
    process.exit(2);
  }
  const report = resolve(reportArg);
  if (!existsSync(report)) {
    console.error(`FAIL: no report at ${report}`);
    process.exit(1);
  }
  mkdirSync(shotsArg, { recursive: true });
  const value = (name, fallback) => (flags.includes(name) ? flags[flags.indexOf(name) + 1] : fallback);
  return { report, shots: shotsArg, flags, value };
}

/// Counts and prints `ok - what` / `not ok - what: detail` lines.
export function makeChecker() {
  let passed = 0, failed = 0;
  return {
    check(ok, what, detail = '') {
      if (ok) { passed++; console.log(`ok - ${what}${detail ? ' (' + detail + ')' : ''}`); }
      else { failed++; console.log(`not ok - ${what}${detail ? ': ' + detail : ''}`); }
    },
    /// Prints the tally and exits 0 only when every check passed.
    finish(name) {
      console.log(`${name}: ${passed} passed, ${failed} failed`);
      process.exit(failed === 0 ? 0 : 1);
    },
  };
}

/// A fresh headless Chromium with one page. `console` collects the page's console
/// messages ('error': errors only, 'all': every message) and page errors as text,
/// `requests` every refused request (anything but file: and data:), `loaded` every
/// file: or data: URL it loaded. close() ends the browser and removes its profile.
export async function openBrowser({ consoleTypes = 'error', viewport = { width: 1400, height: 1000 } } = {}) {
  const executablePath = process.env.KICKTRACK_CHROMIUM || '/usr/bin/chromium';
  if (!existsSync(executablePath)) {
    console.error(`FAIL: Chromium not found at ${executablePath} (apt-get install chromium; scripts/apt-packages.txt)`);
    process.exit(1);
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    console.error('FAIL: playwright-core is not installed in tests/browser/node_modules: run scripts/install-web.sh');
    process.exit(1);
  }
  const userDataDir = mkdtempSync(join(tmpdir(), 'kicktrack-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport,
    deviceScaleFactor: 1,
  });
  const console_ = [], requests = [], loaded = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) { loaded.push(url); return route.continue(); }
    requests.push(url);
    return route.abort();
  });
  const page = context.pages()[0] ?? (await context.newPage());
  page.on('console', (m) => {
    if (consoleTypes === 'all') console_.push(`${m.type()}: ${m.text()}`);
    else if (m.type() === 'error') console_.push(m.text());
  });
  page.on('pageerror', (e) => console_.push(String(e)));
  return {
    context, page, console: console_, requests, loaded,
    async close() {
      await context.close();
      rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

/// The checks every page test ends with, however it ended: no console message, no network
/// request (the page is self-contained); then the browser is closed.
export async function closeChecked(browser, check) {
  check(browser.console.length === 0, 'no console message', browser.console.slice(0, 5).join(' | '));
  check(browser.requests.length === 0, 'no network requests (self-contained page)', browser.requests.join(' '));
  await browser.close();
}

/// Opens a local page and waits for its script to set window.ktReady.
export async function openReport(page, path, timeoutMs = 10000) {
  await page.goto(pathToFileURL(path).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.ktReady === true, null, { timeout: timeoutMs });
}

/// Every visible <text> of every figure: inside its SVG, and not over another one.
/// Returns { problems: [...], texts: count }.
export async function textProblems(page) {
  return page.evaluate(() => {
    const problems = [];
    let texts = 0;
    document.querySelectorAll('figure > svg').forEach((svg) => {
      const box = svg.getBoundingClientRect();
      if (box.width === 0) return;
      const file = svg.parentElement.getAttribute('data-file');
      const rects = [];
      svg.querySelectorAll('text').forEach((t) => {
        const r = t.getBoundingClientRect();
        if (r.width === 0 || r.height === 0 || !t.textContent.trim()) return;  // hidden (other unit) or empty
        texts++;
        if (r.left < box.left - 0.5 || r.right > box.right + 0.5 || r.top < box.top - 0.5 || r.bottom > box.bottom + 0.5)
          problems.push(`${file}: "${t.textContent}" outside the figure`);
        rects.push({ r, s: t.textContent });
      });
      // glyph boxes include the line's ascent and descent: let neighbours touch by 2 px
      for (let i = 0; i < rects.length; i++)
        for (let j = i + 1; j < rects.length; j++) {
          const a = rects[i].r, b = rects[j].r;
          const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
          const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
          if (w > 2 && h > 2) problems.push(`${file}: "${rects[i].s}" over "${rects[j].s}"`);
        }
    });
    return { problems, texts };
  });
}

/// At the page's current viewport: the document's scroll width against the window's,
/// and up to 5 elements reaching beyond it (inside a horizontal scroller is fine: the tables).
export async function horizontalOverflow(page) {
  return page.evaluate(() => {
    const w = document.documentElement.clientWidth;
    const wide = [...document.querySelectorAll('body *')].filter((e) => {
      const r = e.getBoundingClientRect();
      if (r.width === 0) return false;
      let p = e.parentElement;
      while (p && p !== document.body) {
        if (getComputedStyle(p).overflowX !== 'visible') return false;
        p = p.parentElement;
      }
      return r.right > w + 1 || r.left < -1;
    });
    return { scroll: document.documentElement.scrollWidth, client: w,
             wide: wide.slice(0, 5).map((e) => e.tagName + '.' + e.className + ' ' + Math.round(e.getBoundingClientRect().right)) };
  });
}

/// Checks at 768 px and 390 px that nothing overflows horizontally; a screenshot of each.
export async function checkNarrowScreens(page, check, shotsDir, stem) {
  for (const width of [768, 390]) {
    await page.setViewportSize({ width, height: 900 });
    await page.waitForTimeout(200);
    const over = await horizontalOverflow(page);
    check(over.scroll <= over.client && over.wide.length === 0, `nothing overflows horizontally at ${width} px`,
          JSON.stringify(over));
    await page.screenshot({ path: join(shotsDir, `${stem}_${width}px.png`), fullPage: false });
  }
}
