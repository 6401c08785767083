// The benchmark page: runs bench/js/bench.mjs — the same code `npm run bench`
// runs in Node — in the visitor's browser and shows its tables
// (bench/js/table.mjs).  Query: ?sizes=1000,1000000&reps=7&only=f32,f64,single
// &check=1 (no timing, correctness only) &autorun=1 (start on load)
// &lang=fr (else the browser's language, as on the playground).  The
// finished rows are left in #bench-rows (JSON) and body[data-state="done"]
// for bench/run.mjs and tests/web/bench.test.js.
import { runJsBench } from '../bench/js/bench.mjs';
import { batchTable, singleTable } from '../bench/js/table.mjs';
import { createI18n, languages, preferredLanguage } from './ui/i18n.js';

const $ = (id) => document.getElementById(id);
const status = $('bench-status');
const query = new URLSearchParams(location.search);
const list = (s) => s.split(',').map((x) => x.trim()).filter(Boolean);
const i18n = createI18n(languages.includes(query.get('lang')) ? query.get('lang') : preferredLanguage(navigator.languages));
i18n.apply();
if (i18n.lang !== 'en') $('playground-link').href = `./index.html?lang=${i18n.lang}`;
/** A column title of bench/js/table.mjs in the page's language (the English title when it has no translation). */
const header = (h) => {
  const key = `benchHeader:${h}`;
  const text = i18n.t(key);
  return text === key ? h : text;
};

function render(container, { headers, rows }) {
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const h of headers) head.appendChild(Object.assign(document.createElement('th'), { textContent: header(h) }));
  const body = table.createTBody();
  for (const r of rows) {
    const tr = body.insertRow();
    r.forEach((c, i) => {
      const td = tr.insertCell();
      td.textContent = c;
      if (i >= 2) td.className = 'num';
    });
  }
  container.replaceChildren(table);
}

function show(rows) {
  render($('bench-batch'), batchTable(rows));
  render($('bench-single'), singleTable(rows));
}

async function run({ sizes, reps, groups, check }) {
  document.body.dataset.state = 'running';
  $('bench-run').disabled = true;
  const rows = [];
  const started = performance.now();
  try {
    const result = await runJsBench({
      sizes,
      reps,
      groups,
      check,
      log: (r) => {
        rows.push(r);
        status.textContent = i18n.t('benchRunning', { count: rows.length, what: `${r.group} ${r.op} ${r.kind} N = ${r.n} ${r.lib}` });
      },
      // Lets the page repaint between rows.
      yieldEvery: () => new Promise((resolve) => setTimeout(resolve, 0)),
    });
    show(result.rows);
    // quatkit is held to its stated accuracy; a peer's larger error is reported, not a failure of the page.
    const above = result.rows.filter((r) => !(r.error <= r.bound));
    const wrong = above.filter((r) => r.lib.startsWith('quatkit'));
    const peers = above.filter((r) => !r.lib.startsWith('quatkit')).map((r) => `${r.lib} ${r.op} ${r.kind} N = ${r.n}`);
    $('bench-rows').textContent = JSON.stringify({ build: result.build, userAgent: navigator.userAgent, rows: result.rows });
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    status.textContent =
      i18n.t('benchDone', { count: result.rows.length, seconds, build: result.build }) +
      (wrong.length ? i18n.t('benchWrong', { count: wrong.length }) : i18n.t('benchRight')) +
      (peers.length ? i18n.t('benchPeers', { list: peers.join(', ') }) : '');
    document.body.dataset.state = wrong.length ? 'wrong' : 'done';
  } catch (error) {
    status.textContent = i18n.t('benchFailed', { message: error.message });
    document.body.dataset.state = 'error';
    throw error;
  } finally {
    $('bench-run').disabled = false;
  }
}

const rowsOut = Object.assign(document.createElement('script'), { type: 'application/json', id: 'bench-rows' });
document.body.appendChild(rowsOut);
if (query.has('sizes')) $('bench-sizes').value = query.get('sizes');
if (query.has('reps')) $('bench-reps').value = query.get('reps');
const options = () => ({
  sizes: list(query.get('sizes') ?? $('bench-sizes').value).map(Number),
  reps: Math.max(1, Number($('bench-reps').value) || 7),
  groups: list(query.get('only') ?? 'f32,f64,single'),
  check: query.get('check') === '1',
});
$('bench-form').addEventListener('submit', (event) => {
  event.preventDefault();
  run(options());
});
$('bench-run').disabled = false;
status.textContent = i18n.t('benchReady');
document.body.dataset.state = 'ready';
if (query.get('autorun') === '1') run(options());
