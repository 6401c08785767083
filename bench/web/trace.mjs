// Where a frame of the playing playground goes: records a Chromium trace
// while the default state plays, and prints, per thread (renderer main,
// compositor, raster workers, the GPU/viz process's threads), the CPU time
// per painted frame of each trace event, self time (its children's time
// taken out), largest first.  Thread time (tdur) is used, so time the
// process was descheduled on a loaded machine is not counted.
//
//   node bench/web/trace.mjs [--rate=1] [--seconds=2] [--top=25] [--width=1440 --height=900] [--save=trace.json] [--web=folder]
//
// --web serves a page built elsewhere (e.g. from another commit, to compare
// two builds turn about on a loaded machine) instead of building web/.
//
// A measuring tool for bench/notes.md, not a test.
import { writeFileSync } from 'node:fs';
import { launchChromium } from '../../tests/browser/chromium.js';
import { buildWeb, ensureDist, distIsMissing, serveWeb } from '../../scripts/web.mjs';

const arg = (name, fallback) => {
  const a = process.argv.find((x) => x.startsWith(`--${name}=`));
  return a ? a.split('=')[1] : fallback;
};
const rate = Number(arg('rate', 1));
const seconds = Number(arg('seconds', 2));
const top = Number(arg('top', 25));
const categories = [
  '*', // every default category (toplevel, cc, viz, blink, v8, …)
  'disabled-by-default-v8.gc',
  'disabled-by-default-devtools.timeline.invalidationTracking',
  'disabled-by-default-devtools.timeline.stack',
  'disabled-by-default-devtools.timeline',
  'disabled-by-default-devtools.timeline.frame',
].join(',');

/** { thread → [{ name, ms }] }: self CPU ms of complete events per name, over the whole trace. */
export function selfTimes(events) {
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  // B/E pairs become complete events.
  const open = new Map();
  const complete = [];
  for (const e of events) {
    const key = `${e.pid}:${e.tid}`;
    if (e.ph === 'X' && e.tdur !== undefined) complete.push({ key, name: e.name, ts: e.ts, end: e.ts + e.dur, tdur: e.tdur });
    else if (e.ph === 'B' && e.tts !== undefined) (open.get(key) ?? open.set(key, []).get(key)).push(e);
    else if (e.ph === 'E' && e.tts !== undefined) {
      const b = open.get(key)?.pop();
      if (b) complete.push({ key, name: b.name, ts: b.ts, end: e.ts, tdur: e.tts - b.tts });
    }
  }
  const byThread = new Map();
  for (const c of complete) (byThread.get(c.key) ?? byThread.set(c.key, []).get(c.key)).push(c);
  const out = {};
  for (const [key, list] of byThread) {
    list.sort((a, b) => a.ts - b.ts || b.end - a.end);
    const totals = new Map();
    const stack = [];
    for (const c of list) {
      while (stack.length && stack[stack.length - 1].end <= c.ts) stack.pop();
      const parent = stack[stack.length - 1];
      if (parent) totals.set(parent.name, (totals.get(parent.name) ?? 0) - c.tdur);
      totals.set(c.name, (totals.get(c.name) ?? 0) + c.tdur);
      stack.push(c);
    }
    const thread = `${names.get(key) ?? 'thread'} (${key})`;
    out[thread] = [...totals].map(([name, us]) => ({ name, ms: us / 1000 })).sort((a, b) => b.ms - a.ms);
  }
  return out;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const folder = arg('web', null);
  if (folder === null) {
    if (distIsMissing()) await ensureDist({ force: true });
    await buildWeb({ quiet: true });
  }
  const server = await serveWeb({ port: 0, ...(folder === null ? {} : { folder }) });
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    await page.setViewportSize({ width: Number(arg('width', 1440)), height: Number(arg('height', 900)) });
    await page.goto(server.url);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate });
    await page.click('#play');
    await page.waitForTimeout(500 * rate);
    const events = [];
    cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
    const done = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
    await cdp.send('Tracing.start', { categories, transferMode: 'ReportEvents' });
    const first = Number(await page.$eval('body', (b) => b.dataset.frame));
    await page.waitForTimeout(seconds * 1000);
    const frames = Number(await page.$eval('body', (b) => b.dataset.frame)) - first;
    await cdp.send('Tracing.end');
    await done;
    if (arg('save', null)) writeFileSync(arg('save'), JSON.stringify(events));
    const frameCpu = events.filter((e) => e.ph === 'X' && e.name === 'ProxyMain::BeginMainFrame' && e.tdur !== undefined).map((e) => e.tdur / 1000).sort((a, b) => a - b);
    const q = (p) => frameCpu[Math.floor(p * (frameCpu.length - 1))]?.toFixed(2);
    console.log(`${frames} frames painted in ${seconds} s at ${rate}× (${(frames / seconds).toFixed(1)} fps); the main thread's BeginMainFrame CPU ms: median ${q(0.5)}, 90th percentile ${q(0.9)}, max ${q(1)}`);
    console.log('self CPU ms per frame:');
    for (const [thread, list] of Object.entries(selfTimes(events))) {
      const total = list.reduce((s, x) => s + x.ms, 0) / frames;
      if (total < 0.05) continue;
      console.log(`\n${thread}: ${total.toFixed(2)} ms/frame`);
      for (const { name, ms } of list.slice(0, top)) if (ms / frames >= 0.01) console.log(`  ${(ms / frames).toFixed(3).padStart(8)}  ${name}`);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}
