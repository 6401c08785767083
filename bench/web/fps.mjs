// Frames per second of the playground's animation in Debian's Chromium, at
// 1× and under Chromium's 4× CPU throttle (CDP Emulation.setCPUThrottlingRate),
// served from the static build (build/web) as `npm start` serves it.  The
// page counts the frames it paints (body[data-frame]) and the cost of its last
// paint (body[data-paint-ms]); this script plays the default state for a few
// seconds at each rate and reports painted frames per second and the mean
// and worst paint.  Used by bench/run.mjs; alone:
//
//   node bench/web/fps.mjs [--seconds=3] [--windows=3] [--width=1440 --height=900] [--web=folder] [--all-views]
//
// --all-views turns every picture on first (the rotation axis and arc, the
// vector v and its image, the q₁q₂ / q₂q₁ ghosts; quaternion space is always
// drawn) and opens the sheet panel, whose §7 follows t.
//
// --web serves a page built elsewhere (another commit's build/web), so that
// two builds can be measured turn about under the same load.
//
// Each rate is sampled over `windows` consecutive windows of `seconds`; the
// table shows the median window and the spread (min–max) of frames/s.
// bench/web/trace.mjs shows where a frame's time goes.
//
// It also reads, from a Chromium trace, the CPU time the renderer's main
// thread spends per frame (trace events' thread time, so time the process
// was descheduled on a loaded machine is not in it): the 4× throttle
// multiplies that time by 4, so a frame fits 60 Hz at 4× when it is under
// about 4 ms at 1×, and the figure can be compared between runs on a
// shared machine where frames per second cannot.
//
// A measurement, not a test: the figures depend on the machine and its load.
import { launchChromium } from '../../tests/browser/chromium.js';
import { buildWeb, ensureDist, distIsMissing, serveWeb } from '../../scripts/web.mjs';

const arg = (name, fallback) => {
  const a = process.argv.find((x) => x.startsWith(`--${name}=`));
  return a ? Number(a.split('=')[1]) : fallback;
};

/** Plays the page for `seconds` and samples it each frame: { fps, paintMean, paintMax, frames }. */
async function sample(page, seconds) {
  return page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const costs = [];
        const first = Number(document.body.dataset.frame);
        const start = performance.now();
        const tick = () => {
          costs.push(Number(document.body.dataset.paintMs));
          if (performance.now() - start < ms) requestAnimationFrame(tick);
          else {
            const elapsed = performance.now() - start;
            const frames = Number(document.body.dataset.frame) - first;
            resolve({ fps: (frames * 1000) / elapsed, frames, paintMean: costs.reduce((s, x) => s + x, 0) / costs.length, paintMax: Math.max(...costs) });
          }
        };
        requestAnimationFrame(tick);
      }),
    seconds * 1000,
  );
}

/** Main-thread CPU time (ms) per painted frame over `seconds`, from the trace's thread durations. */
async function mainThreadCpuPerFrame(page, cdp, seconds) {
  const events = [];
  const onData = (d) => events.push(...d.value);
  cdp.on('Tracing.dataCollected', onData);
  const done = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
  await cdp.send('Tracing.start', { categories: 'toplevel,devtools.timeline,disabled-by-default-devtools.timeline', transferMode: 'ReportEvents' });
  const first = Number(await page.$eval('body', (b) => b.dataset.frame));
  await page.waitForTimeout(seconds * 1000);
  const last = Number(await page.$eval('body', (b) => b.dataset.frame));
  await cdp.send('Tracing.end');
  await done;
  cdp.off('Tracing.dataCollected', onData);
  const main = new Set(events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  // Top-level tasks only (ThreadControllerImpl::RunTask nests inside RunTask).
  const cpu = events.filter((e) => e.ph === 'X' && e.name === 'RunTask' && e.tdur !== undefined && main.has(`${e.pid}:${e.tid}`)).reduce((s, e) => s + e.tdur / 1000, 0);
  return cpu / Math.max(1, last - first);
}

/**
 * Resolves to [{ rate, fps, frames, paintMean, paintMax, cpuPerFrame }] for each CPU
 * throttling rate, the page playing its default state at width × height
 * (cpuPerFrame: the renderer main thread's CPU time per frame, throttled
 * time included, in ms).
 */
export async function measureFps({ rates = [1, 4], seconds = 3, windows = 3, width = 1440, height = 900, folder = null, allViews = false } = {}) {
  if (folder === null) {
    if (distIsMissing()) await ensureDist({ force: true });
    await buildWeb({ quiet: true });
  }
  const server = await serveWeb({ port: 0, ...(folder === null ? {} : { folder }) });
  const browser = await launchChromium();
  const results = [];
  try {
    for (const rate of rates) {
      const page = await browser.newPage();
      await page.setViewportSize({ width, height });
      await page.goto(server.url);
      await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
      if (allViews) await showEveryView(page);
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Emulation.setCPUThrottlingRate', { rate });
      await page.click('#play');
      await page.waitForSelector('#play[aria-pressed="true"]');
      await page.waitForTimeout(500 * rate); // past the first frames (code optimized, caches warm, layout settled)
      const measured = [];
      for (let w = 0; w < windows; ++w) measured.push(await sample(page, seconds));
      measured.sort((a, b) => a.fps - b.fps);
      const median = measured[measured.length >> 1];
      const spread = { fpsMin: measured[0].fps, fpsMax: measured[measured.length - 1].fps };
      results.push({ rate, ...median, ...spread, cpuPerFrame: await mainThreadCpuPerFrame(page, cdp, Math.min(seconds, 2)) });
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
      await page.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return results;
}

/** Every picture of the 3-D view on, and the sheet panel open (built on first opening). */
async function showEveryView(page) {
  for (const id of ['show-axis', 'show-vector', 'show-compose']) await page.check(`#${id}`);
  await page.$eval('#sheet-panel', (d) => {
    d.open = true;
  });
  await page.waitForSelector('#sheet-panel[open] .sheet-section');
}

/** Markdown lines for bench/results.md. */
export function fpsTable(results) {
  return [
    '| CPU throttle | frames/s painted (min–max) | paint() mean (ms) | paint() max (ms) | main-thread CPU per frame (ms) |',
    '|---|---:|---:|---:|---:|',
    ...results.map(
      (r) => `| ${r.rate}× | ${r.fps.toFixed(1)} (${(r.fpsMin ?? r.fps).toFixed(1)}–${(r.fpsMax ?? r.fps).toFixed(1)}) | ${r.paintMean.toFixed(2)} | ${r.paintMax.toFixed(2)} | ${r.cpuPerFrame.toFixed(2)} |`,
    ),
  ];
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const web = process.argv.find((x) => x.startsWith('--web='));
  const results = await measureFps({
    seconds: arg('seconds', 3),
    windows: arg('windows', 3),
    width: arg('width', 1440),
    height: arg('height', 900),
    folder: web ? web.slice('--web='.length) : null,
    allViews: process.argv.includes('--all-views'),
  });
  console.log(fpsTable(results).join('\n'));
}
