#!/usr/bin/env node
// Bundles the plan viewer (src/main.js, its CSS and uPlot's CSS) into ONE minified IIFE script:
//   node build.mjs --out FILE
// Works from any current directory. Prints nothing on success; on failure prints why and exits non-zero.
import { existsSync, mkdirSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const USAGE = 'usage: node build.mjs --out FILE';

function fail(message) {
  process.stderr.write(`build.mjs: ${message}\n`);
  process.exit(1);
}

function parseArgs(argv) {
  let out = null;
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--out') {
      if (i + 1 >= argv.length || argv[i + 1] === '') fail(`--out needs a file name\n${USAGE}`);
      out = argv[++i];
    } else if (a.startsWith('--out=')) {
      out = a.slice('--out='.length);
      if (!out) fail(`--out needs a file name\n${USAGE}`);
    } else if (a === '--help' || a === '-h') {
      process.stdout.write(USAGE + '\n');
      process.exit(0);
    } else {
      fail(`unknown argument '${a}'\n${USAGE}`);
    }
  }
  if (!out) fail(`no output file given\n${USAGE}`);
  return { out: resolve(process.cwd(), out) };
}

// Sequences the bundle must not contain: the C++ side puts it in raw string literals R"dexplan_js(...)dexplan_js"
// and the page puts it inside <script>...</script>.
const FORBIDDEN = [
  { text: ')dexplan_js"', why: 'it would end the C++ raw string literal that embeds the bundle' },
  { text: '</script', why: 'it would end the <script> element of plan.html', caseless: true },
  { text: '<!--', why: 'it would change how the HTML parser reads the <script> element', caseless: true },
];

// mkdir -p, one level at a time (Node's recursive mkdirSync can spin forever under /proc and the like).
function makeDirs(dir) {
  const missing = [];
  for (let d = dir; !existsSync(d); d = dirname(d)) {
    if (dirname(d) === d) break;
    missing.unshift(d);
  }
  for (const d of missing) mkdirSync(d);
}

async function main() {
  const { out } = parseArgs(process.argv.slice(2));
  let esbuild;
  try {
    esbuild = await import('esbuild');
  } catch (e) {
    fail(`esbuild is not installed (run 'npm ci' in ${here}): ${e && e.message ? e.message : e}`);
  }
  let result;
  try {
    result = await esbuild.build({
      absWorkingDir: here,
      entryPoints: [resolve(here, 'src/main.js')],
      bundle: true,
      format: 'iife',
      platform: 'browser',
      target: ['es2020'],
      minify: true,
      sourcemap: false,
      legalComments: 'none',
      charset: 'ascii',
      loader: { '.css': 'text' },
      define: { 'process.env.NODE_ENV': '"production"' },
      write: false,
      logLevel: 'silent',
    });
  } catch (e) {
    const errors = e && Array.isArray(e.errors) ? e.errors : null;
    if (errors && errors.length) {
      const text = await esbuild.formatMessages(errors, { kind: 'error', color: false });
      fail(`bundling failed:\n${text.join('')}`);
    }
    fail(`bundling failed: ${e && e.message ? e.message : e}`);
  }
  if (result.warnings.length) {
    const text = await esbuild.formatMessages(result.warnings, { kind: 'warning', color: false });
    fail(`bundling gave warnings (treated as errors):\n${text.join('')}`);
  }
  if (result.outputFiles.length !== 1) fail(`expected one output file, esbuild made ${result.outputFiles.length}`);
  const code = result.outputFiles[0].text;
  for (const f of FORBIDDEN) {
    const at = f.caseless ? code.toLowerCase().indexOf(f.text.toLowerCase()) : code.indexOf(f.text);
    if (at >= 0) fail(`the bundle contains '${f.text}' at offset ${at}: ${f.why}`);
  }
  if (/[^\x09\x0a\x0d\x20-\x7e]/.test(code)) fail('the bundle contains characters other than printable ASCII');
  try {
    makeDirs(dirname(out));
    const tmp = `${out}.tmp-${process.pid}`;
    writeFileSync(tmp, code);
    try {
      renameSync(tmp, out);
    } catch (e) {
      rmSync(tmp, { force: true });
      throw e;
    }
  } catch (e) {
    fail(`cannot write ${out}: ${e && e.message ? e.message : e}`);
  }
}

main().catch((e) => fail(e && e.stack ? e.stack : String(e)));
