#!/usr/bin/env node
// Development helper: writes a plan page the way dexplan's C++ side does (framework/viewer/view.cc).
//   node dev/make-page.mjs BUNDLE.js VIEW.json OUT.html
import { readFileSync, writeFileSync } from 'node:fs';

function fail(message) {
  process.stderr.write(`make-page.mjs: ${message}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
if (args.length !== 3) fail('usage: node dev/make-page.mjs BUNDLE.js VIEW.json OUT.html');
const [bundlePath, viewPath, outPath] = args;

let bundle, viewText, view;
try {
  bundle = readFileSync(bundlePath, 'utf8');
  viewText = readFileSync(viewPath, 'utf8');
} catch (e) {
  fail(e.message);
}
try {
  view = JSON.parse(viewText);
} catch (e) {
  fail(`${viewPath} is not JSON: ${e.message}`);
}
if (bundle.includes(')dexplan_js"')) fail(`${bundlePath} contains the raw string delimiter )dexplan_js"`);

// As the C++ side: compact JSON with every "</" written "<\/"; the title HTML-escaped.
const data = JSON.stringify(view).replace(/<\//g, '<\\/');
const title = String(typeof view.title === 'string' && view.title ? view.title : 'plan').replace(/[<>&]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;' })[c]);
const html =
  `<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>dexplan plan: ${title}</title>\n` +
  `<meta name="viewport" content="width=device-width, initial-scale=1"></head>\n` +
  `<body><div id="dexplan-viewer"></div>\n<script id="dexplan-data" type="application/json">${data}</script>\n` +
  `<script>${bundle}</script></body></html>\n`;
try {
  writeFileSync(outPath, html);
} catch (e) {
  fail(e.message);
}
