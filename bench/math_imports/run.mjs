// `node bench/math_imports/run.mjs [--chromium]`: idea A's micro-benchmark
// (bench/notes.md, issue 11).  Compiles loops.c with Emscripten (-O3, no FMA
// contraction) into a temporary folder, then runs measure.js in Node, or in
// Debian's Chromium (headless, about:blank) with --chromium.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const dir = mkdtempSync(path.join(os.tmpdir(), 'quatkit-math-imports-'));
try {
  const wasm = path.join(dir, 'loops.wasm');
  execFileSync('emcc', ['-O3', '-ffp-contract=off', '-sSTANDALONE_WASM', '-sERROR_ON_UNDEFINED_SYMBOLS=0', '--no-entry', '-o', wasm, path.join(here, 'loops.c')], { stdio: ['ignore', 'ignore', 'inherit'] });
  const source = readFileSync(path.join(here, 'measure.js'), 'utf8');
  const bytes = readFileSync(wasm);
  const body = `${source}; return [await microbench(bytes, now), jsloops(now)].join('\\n');`;
  if (process.argv.includes('--chromium')) {
    const { launchChromium } = await import('../../tests/browser/chromium.js');
    const browser = await launchChromium();
    try {
      const page = await browser.newPage();
      await page.goto('about:blank');
      const script = `(async () => { const bytes = Uint8Array.from(atob(${JSON.stringify(bytes.toString('base64'))}), (c) => c.charCodeAt(0)); const now = () => performance.now(); ${body} })()`;
      console.log(`${await page.evaluate(() => navigator.userAgent)}\n${await page.evaluate(script)}`);
    } finally {
      await browser.close();
    }
  } else {
    const run = new Function('bytes', 'now', `return (async () => { ${body} })();`);
    console.log(`Node ${process.version}\n${await run(bytes, () => performance.now())}`);
  }
} finally {
  rmSync(dir, { recursive: true, force: true });
}
