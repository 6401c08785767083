// The JavaScript benchmark tables (batch and single-operation) from the rows
// of runJsBench: one place for their columns, used by bench/run.mjs for the
// Node and Chromium sections of bench/results.md and by the playground's
// benchmark page (web/bench.html) for what a visitor sees.

export const fmt = (x) => (x >= 100 ? x.toFixed(0) : x >= 10 ? x.toFixed(1) : x.toFixed(2));
/** "median (min–max)", or "–" for a missing row. */
export const cell = (m) => (m && m.median !== undefined ? `${fmt(m.median)} (${fmt(m.min)}–${fmt(m.max)})` : '–');
export const err = (e) => (e === undefined || e < 0 ? '–' : e === 0 ? '0' : e.toExponential(1));
export const ratio = (a, b) => (a && b && a.median !== undefined && b.median !== undefined ? (a.median / b.median).toFixed(2) : '–');
/** The row with the smallest median (the faster peer). */
export const best = (...ms) => {
  const timed = ms.filter((m) => m && m.median !== undefined);
  return timed.length === 0 ? undefined : timed.reduce((x, y) => (y.median < x.median ? y : x));
};

export const batchOps = ['rotate', 'multiply', 'slerp', 'normalize', 'toMat3', 'conjugate', 'inverse', 'angularDistance', 'fromMat3', 'fromEuler', 'toEuler'];
export const singleOps = ['multiply', 'rotate', 'normalize', 'conjugate', 'inverse', 'dot', 'fromAxisAngle', 'slerp'];

/** { headers, rows: string[][] } of the batch table (sizes: the N present in the rows). */
export function batchTable(rows) {
  const find = (op, kind, n, lib) => rows.find((r) => r.group === 'batch' && r.op === op && r.kind === kind && r.n === n && r.lib === lib);
  const sizes = [...new Set(rows.filter((r) => r.group === 'batch').map((r) => r.n))].sort((a, b) => a - b);
  const out = [];
  for (const kind of ['f32', 'f64'])
    for (const op of batchOps)
      for (const n of sizes) {
        const g = (lib) => find(op, kind, n, lib);
        const h = g('quatkit heap'), t = g('quatkit typed'), gl = g('gl-matrix'), th = g('three');
        if (!h && !t && !gl && !th) continue;
        const peer = best(gl, th);
        out.push([op, kind, n.toLocaleString('en'), cell(h), cell(t), cell(gl), cell(th), ratio(h, peer), ratio(t, peer), ratio(h, gl),
          err(h?.error), err(gl?.error), err(th?.error)]);
      }
  return {
    headers: ['op', 'type', 'N', 'quatkit heap', 'quatkit typed', 'gl-matrix', 'three.js', 'heap / best peer', 'typed / best peer',
      'heap / gl-matrix', 'max err quatkit', 'gl-matrix', 'three.js'],
    rows: out,
  };
}

/** { headers, rows } of the single-operation table (ns per call). */
export function singleTable(rows) {
  const out = [];
  for (const op of singleOps) {
    const g = (lib) => rows.find((r) => r.group === 'single' && r.op === op && r.lib === lib);
    const q = g('quatkit'), gl = g('gl-matrix'), th = g('three');
    if (!q && !gl && !th) continue;
    out.push([op, cell(q), cell(gl), cell(th), ratio(q, gl), ratio(q, best(gl, th)), err(q?.error), err(gl?.error), err(th?.error)]);
  }
  return {
    headers: ['op', 'quatkit', 'gl-matrix', 'three.js', 'quatkit / gl-matrix', 'quatkit / best peer', 'max err quatkit', 'gl-matrix', 'three.js'],
    rows: out,
  };
}

/** A table as Markdown lines (numeric columns right-aligned: all but the first `textColumns`). */
export function markdown({ headers, rows }, textColumns = 2) {
  const align = headers.map((_, i) => (i < textColumns ? '---' : '---:'));
  return [`| ${headers.join(' | ')} |`, `|${align.join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)];
}
