// What the viewer's browser tests share: Debian's chromium and playwright-core (a missing one skips the test, exit
// 77, saying why), the checks with their report and exit status, and pages that record console errors, warnings
// and network requests.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// Headless chromium (software GL), or exit 77 when chromium or playwright-core is not installed.
export async function launchBrowser() {
  const chromium = ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => fs.existsSync(p));
  if (!chromium) {
    console.log("SKIP: Debian's chromium is not installed (setup.sh installs the package chromium)");
    process.exit(77);
  }
  let playwright;
  try {
    const require = createRequire(path.join(here, '../../framework/viewer/package.json'));
    playwright = require('playwright-core');
  } catch (e) {
    console.log('SKIP: playwright-core is not installed in framework/viewer/node_modules (setup.sh runs npm ci there)');
    process.exit(77);
  }
  return playwright.chromium.launch({
    executablePath: chromium,
    args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

const failures = [];

// One check: printed as ok or FAIL, and counted.
export function check(ok, what) {
  if (!ok) failures.push(what);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// Ends the test: exit 1 when a check failed.
export function finish() {
  if (failures.length) {
    console.log(`${failures.length} check(s) failed`);
    process.exit(1);
  }
  console.log('all checks passed');
}

// A 1280 x 800 page, and the list its console errors and warnings, page errors and non-file requests go to.
export async function newWatchedPage(browser) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(`${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('request', (r) => { if (!r.url().startsWith('file:')) errors.push(`network request: ${r.url()}`); });
  return { page, errors };
}
