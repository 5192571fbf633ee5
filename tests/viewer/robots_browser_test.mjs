// The plan viewer draws the robot: `dexplan plan` writes plan.html for a DDHand task and for a 64-robot delta-array
// task; Debian's chromium, headless, opens each from file:// at the first and the last step. The page must load
// with no console errors, carry the robot's visual geometry (plan.json's robot_visual), and draw it: at the screen
// points where the page projects links (the DDHand's proximal and distal links, the rods of the delta robots that
// touch the block), the pixels have the links' blue, and they change when the robot is hidden. On the 64-robot
// task the camera frames the block and the robots, not the 200 x 200 plate (the block's projection is not tiny),
// and the legend of 64 fingers is a grid of numbered chips that fits its column.
//
// Usage: node robots_browser_test.mjs DEXPLAN_EXE DDHAND_TASK DELTA_64_TASK OUT_DIR
// Exit status: 0 pass, 1 fail, 77 skipped (no chromium, or no playwright-core in framework/viewer/node_modules).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { check, finish, launchBrowser, newWatchedPage } from './browser_support.mjs';

const [exe, ddhandTask, deltaTask, out] = process.argv.slice(2);
if (!exe || !ddhandTask || !deltaTask || !out) {
  console.error('usage: node robots_browser_test.mjs DEXPLAN_EXE DDHAND_TASK DELTA_64_TASK OUT_DIR');
  process.exit(1);
}

// The pixels of a screenshot in a (2r+1) x (2r+1) square around each point, decoded in the page itself.
async function pixelsAround(page, shot, points, r) {
  return page.evaluate(
    async ({ data, points, r }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${data}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d', { willReadFrequently: true });
      g.drawImage(img, 0, 0);
      return points.map((p) => {
        const d = g.getImageData(Math.round(p.x) - r, Math.round(p.y) - r, 2 * r + 1, 2 * r + 1).data;
        const px = [];
        for (let i = 0; i < d.length; i += 4) px.push([d[i], d[i + 1], d[i + 2]]);
        return px;
      });
    },
    { data: shot.toString('base64'), points, r },
  );
}

// The links' colour (#4a6fa5, lit): blue well above red.
const bluish = (p) => p[2] > p[0] + 25 && p[2] > 70;

const browser = await launchBrowser();
try {
  for (const [name, task, links, many] of [
    ['ddhand', ddhandTask, /^finger[01]_(proximal|distal)$/, false],
    ['delta64', deltaTask, /^robot\d+_\d_rod$/, true],
  ]) {
    const dir = path.join(out, name);
    fs.rmSync(dir, { recursive: true, force: true });
    execFileSync(exe, ['plan', task, '--seed', '1', '--time-budget', '60', '-q', '--out', dir], { stdio: 'inherit' });
    const plan = JSON.parse(fs.readFileSync(path.join(dir, 'plan.json'), 'utf8'));
    const rv = plan.robot_visual;
    check(rv && Array.isArray(rv.parts) && rv.parts.length > 0 && rv.steps.length === plan.steps.length,
      `${name}: plan.json carries the robot's visual geometry for every step (${rv ? rv.parts.length : 0} parts)`);
    const last = plan.steps.length - 1;
    // The fingers that touch the object in the plan: the page draws the others (idle delta robots) faded.
    const touching = new Set();
    for (const st of plan.steps) st.robot_contacts.forEach((c, i) => c && touching.add(i));
    for (const frame of [0, last]) {
      const { page, errors } = await newWatchedPage(browser);
      await page.goto(`${pathToFileURL(path.join(dir, 'plan.html')).href}?frame=${frame}`);
      await page.waitForSelector('body[data-ready="1"]', { timeout: 60000 });
      check((await page.getAttribute('body', 'data-frame')) === String(frame), `${name} frame ${frame}: the page shows the frame asked for`);
      const shot = await page.screenshot();
      fs.writeFileSync(path.join(dir, `frame-${frame}.png`), shot);
      const canvas = await page.evaluate(() => {
        const r = document.querySelector('canvas.dx-canvas').getBoundingClientRect();
        return { x0: r.left + window.scrollX, y0: r.top + window.scrollY, x1: r.right + window.scrollX, y1: r.bottom + window.scrollY };
      });
      const inside = (p) => p.inFront && p.x > canvas.x0 + 4 && p.x < canvas.x1 - 4 && p.y > canvas.y0 + 4 && p.y < canvas.y1 - 4;
      const parts = (await page.evaluate(() => window.dexplanViewer.robotScreenParts())).filter((p) => links.test(p.link) && touching.has(p.finger) && inside(p));
      check(parts.length > 0, `${name} frame ${frame}: the page projects ${parts.length} links into the view`);
      // The same view without the robot: the links' pixels must change.
      await page.evaluate(() => window.dexplanViewer.setRobotVisible(false));
      const bare = await page.screenshot();
      const withRobot = await pixelsAround(page, shot, parts, 2);
      const without = await pixelsAround(page, bare, parts, 2);
      let drawn = 0;
      parts.forEach((p, k) => {
        const n = withRobot[k].filter((px, i) => bluish(px) && px.some((v, c) => Math.abs(v - without[k][i][c]) > 20)).length;
        if (n >= 10) ++drawn;
      });
      // Links may hide each other (or be hidden by the object); most of them must show.
      check(drawn >= Math.max(1, Math.ceil(0.5 * parts.length)),
        `${name} frame ${frame}: the links' colour is where the page projects them, and goes when the robot is hidden (${drawn} of ${parts.length} links)`);
      if (many) {
        const box = await page.evaluate(() => window.dexplanViewer.objectScreenBox());
        const extent = Math.max(box.x1 - box.x0, box.y1 - box.y0) / Math.min(box.width, box.height);
        // The old framing (the environment within twice the path's size) had 2.6 times these bounds: about 4 %.
        check(extent > 0.08, `${name} frame ${frame}: the block's projection is not tiny (${(100 * extent).toFixed(1)}% of the view, more than 8 %)`);
        const legend = await page.evaluate(() => {
          const grid = document.querySelector('.dx-finger-grid');
          if (!grid) return null;
          const cells = [...grid.querySelectorAll('.dx-finger-cell')];
          const rects = cells.map((c) => c.getBoundingClientRect());
          let overlaps = 0;
          for (let i = 1; i < rects.length; i++) {
            const a = rects[i - 1], b = rects[i];
            if (a.top === b.top && b.left < a.right - 0.5) ++overlaps;
          }
          return {
            cells: cells.length,
            labels: cells.every((c, i) => c.textContent === String(i)),
            font: Math.min(...cells.map((c) => parseFloat(getComputedStyle(c).fontSize))),
            fits: grid.scrollWidth <= grid.clientWidth + 1 && grid.getBoundingClientRect().right <= document.querySelector('.dx-side').getBoundingClientRect().right + 1,
            overlaps,
          };
        });
        check(legend && legend.cells === 64 && legend.labels && legend.font >= 9 && legend.fits && legend.overlaps === 0,
          `${name} frame ${frame}: the legend shows the 64 fingers as a grid of numbered chips that fits its column (${JSON.stringify(legend)})`);
      }
      check(errors.length === 0, `${name} frame ${frame}: no console errors, warnings or network requests${errors.length ? ': ' + errors.join('; ') : ''}`);
      await page.close();
    }
  }
} finally {
  await browser.close();
}
finish();
