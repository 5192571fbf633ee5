// The plan viewer in a real browser: `dexplan plan` writes plan.html for a shipped task; Debian's chromium, headless,
// opens it from file:// at the first and the last step (?frame=N); the page must load with no console errors,
// show the frame asked for, and its screenshot must not be blank and must show the object (its colour) where the
// plan puts it, having moved between the two frames.
//
// Usage: node browser_test.mjs DEXPLAN_EXE TASK_FILE OUT_DIR [SCREENSHOT.png]
// Exit status: 0 pass, 1 fail, 77 skipped (no chromium, or no playwright-core in framework/viewer/node_modules).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { check, finish, launchBrowser, newWatchedPage } from './browser_support.mjs';

const [exe, task, out, screenshotCopy] = process.argv.slice(2);
if (!exe || !task || !out) {
  console.error('usage: node browser_test.mjs DEXPLAN_EXE TASK_FILE OUT_DIR [SCREENSHOT.png]');
  process.exit(1);
}

fs.rmSync(out, { recursive: true, force: true });
execFileSync(exe, ['plan', task, '--seed', '1', '--time-budget', '60', '-q', '--out', out], { stdio: 'inherit' });
const page_file = path.join(out, 'plan.html');
check(fs.existsSync(page_file), 'dexplan plan wrote plan.html');
const plan = JSON.parse(fs.readFileSync(path.join(out, 'plan.json'), 'utf8'));
const last = plan.steps.length - 1;

const browser = await launchBrowser();
const positions = {};
try {
  for (const frame of [0, last]) {
    const { page, errors } = await newWatchedPage(browser);
    await page.goto(`${pathToFileURL(page_file).href}?frame=${frame}`);
    await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
    check((await page.getAttribute('body', 'data-frame')) === String(frame), `frame ${frame}: the page shows the frame asked for`);
    const shot = await page.screenshot();
    if (frame === last && screenshotCopy) fs.writeFileSync(screenshotCopy, shot);
    const where = await page.evaluate(() => window.dexplanViewer.objectScreenPosition());
    positions[frame] = where;
    // Decode the screenshot in the page itself and look at its pixels.
    const pixels = await page.evaluate(async ({ data, x, y }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${data}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d', { willReadFrequently: true });
      g.drawImage(img, 0, 0);
      const all = g.getImageData(0, 0, c.width, c.height).data;
      const colours = new Set();
      for (let i = 0; i < all.length; i += 4 * 97) colours.add((all[i] << 16) | (all[i + 1] << 8) | all[i + 2]);
      // The object's colour (#e07b39, lit): red well above blue, around the object's centre.
      let orange = 0;
      for (let dy = -3; dy <= 3; ++dy) {
        for (let dx = -3; dx <= 3; ++dx) {
          const p = g.getImageData(Math.round(x) + dx, Math.round(y) + dy, 1, 1).data;
          if (p[0] > p[2] + 60 && p[0] > 90 && p[1] > p[2]) ++orange;
        }
      }
      return { colours: colours.size, orange };
    }, { data: shot.toString('base64'), x: where.x, y: where.y });
    check(pixels.colours > 50, `frame ${frame}: the screenshot is not blank (${pixels.colours} colours sampled)`);
    check(pixels.orange >= 25, `frame ${frame}: the object's colour is at its projected centre (${pixels.orange}/49 pixels)`);
    check(errors.length === 0, `frame ${frame}: no console errors, warnings or network requests${errors.length ? ': ' + errors.join('; ') : ''}`);
    await page.close();
  }
} finally {
  await browser.close();
}
const moved = Math.hypot(positions[last].x - positions[0].x, positions[last].y - positions[0].y);
check(moved > 20, `the object moved on the screen between the first and the last step (${moved.toFixed(0)} px)`);
finish();
