// The plan viewer on a timed plan: a task with the ceres_trajectory optimiser (Level 3) is planned, and the page's
// plots must run against time: their x series is time in seconds (the legend's first column), and clicking a plot at a
// time picks the step at that time.
//
// Usage: node timed_browser_test.mjs DEXPLAN_EXE TASK_FILE OUT_DIR
// Exit status: 0 pass, 1 fail, 77 skipped (no chromium, or no playwright-core in framework/viewer/node_modules).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { check, finish, launchBrowser, newWatchedPage } from './browser_support.mjs';

const [exe, task, out] = process.argv.slice(2);
if (!exe || !task || !out) {
  console.error('usage: node timed_browser_test.mjs DEXPLAN_EXE TASK_FILE OUT_DIR');
  process.exit(1);
}

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const timedTask = path.join(out, 'timed.yaml');
fs.writeFileSync(timedTask, fs.readFileSync(task, 'utf8') + '\noptimizer: {plugin: ceres_trajectory}\n');
execFileSync(exe, ['plan', timedTask, '--seed', '1', '-q', '--out', path.join(out, 'plan')], { stdio: 'inherit' });
const plan = JSON.parse(fs.readFileSync(path.join(out, 'plan', 'plan.json'), 'utf8'));
const times = plan.steps.map((s) => s.time_s);
check(times.every((t) => typeof t === 'number'), 'the optimiser timed every step');

const browser = await launchBrowser();
try {
  const { page, errors } = await newWatchedPage(browser);
  await page.goto(pathToFileURL(path.join(out, 'plan', 'plan.html')).href);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
  const labels = await page.evaluate(() => [...document.querySelectorAll('.dx-plots .u-legend .u-series:first-child .u-label')].map((e) => e.textContent));
  check(labels.filter((l) => l === 'time (s)').length === 4, `the four step plots run against time (x labels: ${labels.join(', ')})`);
  // Click the position plot three quarters of the way along its time axis: the step whose time is nearest.
  const box = await page.evaluate(() => {
    const over = document.querySelector('.dx-plots .u-over');
    const r = over.getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  await page.mouse.click(box.x + 0.75 * box.w, box.y + 0.5 * box.h);
  const frame = Number(await page.getAttribute('body', 'data-frame'));
  const t = times[0] + 0.75 * (times[times.length - 1] - times[0]);
  let nearest = 0;
  times.forEach((x, k) => (Math.abs(x - t) < Math.abs(times[nearest] - t) ? (nearest = k) : null));
  check(Math.abs(frame - nearest) <= 1, `a click at ${t.toFixed(2)} s picks step ${frame}, the step nearest that time is ${nearest}`);
  check(errors.length === 0, `no console errors, warnings or network requests${errors.length ? ': ' + errors.join('; ') : ''}`);
} finally {
  await browser.close();
}
finish();
