// Browser test of a tau4d report: Debian's chromium driven by playwright-core loads the page,
// and the test asserts no console errors, a 3D canvas with non-blank pixels, UAVs that move with
// the timeline, and rendered figures; it saves a screenshot.
// Usage: node test/browser-test.mjs REPORT.html SCREENSHOT.png
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import path from 'node:path';
import fs from 'node:fs';

const [report, screenshot] = process.argv.slice(2);
if (!report || !screenshot) {
  console.error('usage: node test/browser-test.mjs REPORT.html SCREENSHOT.png');
  process.exit(2);
}
const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); };

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
    '--disable-quic'],  // playwright gives every launch a new empty profile
});
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push('network request: ' + r.url()); });
  await page.goto(pathToFileURL(path.resolve(report)).href);
  await page.waitForFunction(() => window.__tau4d && window.__tau4d.ready, null, { timeout: 30000 });
  check(errors.length === 0, `no console errors (${errors.join(' | ') || 'none'})`);

  const pixels = await page.evaluate(() => {
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width; c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) {
      // The clear colour is (244, 246, 248): count pixels that differ from it.
      if (Math.abs(d[i] - 244) + Math.abs(d[i + 1] - 246) + Math.abs(d[i + 2] - 248) > 30) lit++;
    }
    return { lit, total: d.length / 4 };
  });
  check(pixels.lit > 0.005 * pixels.total, `the 3D canvas has drawn pixels (${pixels.lit} of ${pixels.total})`);

  const [t0, t1] = await page.evaluate(() => window.__tau4d.timeRange);
  const before = await page.evaluate(() => window.__tau4d.uavPositions());
  // Move the timeline the way a user does: set the slider and fire its input event.
  await page.evaluate(() => {
    const s = document.getElementById('timeline');
    s.value = '600';
    s.dispatchEvent(new Event('input'));
  });
  const after = await page.evaluate(() => window.__tau4d.uavPositions());
  const moved = before.map((p, i) => Math.hypot(p[0] - after[i][0], p[1] - after[i][1], p[2] - after[i][2]));
  check(moved.some((m) => m > 1e-6), `moving the timeline moves the UAVs (max ${Math.max(...moved).toFixed(3)} m over ${(0.6 * (t1 - t0)).toFixed(1)} s)`);
  const clock = await page.textContent('#clock');
  check(/t = /.test(clock), `the clock shows the time (${clock})`);
  await page.click('#play');
  await page.waitForTimeout(400);
  const playing = await page.evaluate(() => window.__tau4d.time);
  check(playing > t0 + 0.6 * (t1 - t0), 'play advances the time');
  const figures = await page.evaluate(() => document.querySelectorAll('figure canvas').length);
  check(figures >= 4, `figures are drawn (${figures})`);
  const tables = await page.evaluate(() => document.querySelectorAll('table').length);
  console.log(`tables: ${tables}`);
  await page.screenshot({ path: screenshot, fullPage: false });
  check(fs.existsSync(screenshot), `screenshot saved to ${screenshot}`);
  check(errors.length === 0, `still no console errors (${errors.join(' | ') || 'none'})`);
} finally {
  await browser.close();
}
if (failures.length > 0) {
  console.error(`${failures.length} browser check(s) failed`);
  process.exit(1);
}
console.log('browser test passed');
