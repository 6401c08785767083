// The pictures of the conventions guide (docs/conventions.md), drawn as SVG
// from the package's own values: every number and every arrow comes from a
// call to quatkit (dist/, as users import it), so a picture cannot disagree
// with the library.  Written by the docs build into guides/img/.
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;');
const n4 = (v) => (Math.abs(v) < 5e-13 ? '0' : String(+v.toFixed(4)));

const style = `<style>
  text { font: 14px system-ui, sans-serif; fill: #1d232b; }
  .mono { font-family: ui-monospace, Menlo, Consolas, monospace; }
  .muted { fill: #5b6673; font-size: 12px; }
  .title { font-weight: 600; }
  .axis { stroke: #8a96a3; stroke-width: 1.5; }
  .v { stroke: #1f5fa8; stroke-width: 3; }
  .v2 { stroke: #c2410c; stroke-width: 3; }
  .frame { stroke: #15803d; stroke-width: 2; stroke-dasharray: 6 4; }
  .cell { fill: #f2f4f7; stroke: #d9dee4; }
  .hl { fill: #dbeafe; stroke: #1f5fa8; }
  @media (prefers-color-scheme: dark) { text { fill: #e3e7ec; } .cell { fill: #1e242c; stroke: #2d3540; } .hl { fill: #1e3a5f; } .muted { fill: #9aa5b1; } }
</style>`;
const svg = (w, h, body, title) =>
  `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}" role="img" aria-label="${esc(title)}">\n<title>${esc(title)}</title>\n${style}\n<defs>${['v', 'v2', 'axis', 'frame'].map((c) => `<marker id="head-${c}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="4" markerHeight="4" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" stroke="none" fill="${{ v: '#1f5fa8', v2: '#c2410c', axis: '#8a96a3', frame: '#15803d' }[c]}" /></marker>`).join('')}</defs>\n${body}\n</svg>\n`;
const arrow = (x1, y1, x2, y2, cls) => `<line x1="${x1}" y1="${y1}" x2="${x2}" y2="${y2}" class="${cls}" marker-end="url(#head-${cls})" style="color:${{ v: '#1f5fa8', v2: '#c2410c', axis: '#8a96a3', frame: '#15803d' }[cls]}"/>`;
const text = (x, y, s, cls = '', anchor = 'start') => `<text x="${x}" y="${y}" class="${cls}" text-anchor="${anchor}">${esc(s)}</text>`;

/** Draws every picture with the API `qk`; returns { file name: svg text }. */
export function diagrams(qk) {
  const out = {};
  const deg = { degrees: true };

  // 1. Component orders: one rotation, two arrays.
  {
    const q = qk.fromAxisAngle([0, 0, 1], 90, deg);
    const rows = [
      ['wxyz', 'toArray(q) — quatkit, Eigen’s constructor, scipy (scalar_first=True)', qk.toArray(q)],
      ['xyzw', "toArray(q, 'xyzw') — three.js, gl-matrix, glTF, scipy's default, Unity", qk.toArray(q, 'xyzw')],
    ];
    const labels = { wxyz: ['w', 'x', 'y', 'z'], xyzw: ['x', 'y', 'z', 'w'] };
    let body = text(20, 28, 'q = fromAxisAngle([0, 0, 1], 90°): the same quaternion in both orders', 'title');
    rows.forEach(([order, caption, values], r) => {
      const y = 60 + r * 95;
      values.forEach((v, i) => {
        const x = 20 + i * 120;
        const isW = labels[order][i] === 'w';
        body += `<rect x="${x}" y="${y}" width="110" height="44" rx="6" class="${isW ? 'hl' : 'cell'}"/>`;
        body += text(x + 55, y + 18, `[${i}] ${labels[order][i]}`, 'muted', 'middle');
        body += text(x + 55, y + 37, n4(v), 'mono', 'middle');
      });
      body += text(20, y + 66, caption, 'muted');
    });
    out['component-orders.svg'] = svg(520, 240, body, 'The components of one quaternion in wxyz and xyzw order');
  }

  // 2. Active vs passive: one rotation, two readings.
  {
    const q = qk.fromAxisAngle([0, 0, 1], 60, deg);
    const v = [1, 0.25, 0];
    const active = qk.rotate(q, v);
    const passive = qk.rotateInverse(q, v);
    const ex = qk.rotate(q, [1, 0, 0]);
    const ey = qk.rotate(q, [0, 1, 0]);
    const panel = (ox, title, draw) => {
      const s = 110;
      const P = (x, y) => [ox + 150 + x * s, 200 - y * s];
      let b = text(ox + 20, 28, title, 'title');
      b += arrow(...P(-0.3, 0), ...P(1.3, 0), 'axis') + text(...P(1.32, -0.12), 'x', 'muted');
      b += arrow(...P(0, -0.3), ...P(0, 1.4), 'axis') + text(...P(0.05, 1.4), 'y', 'muted');
      return b + draw(P);
    };
    let body = panel(0, 'Active: rotate(q, v) moves the vector', (P) =>
      arrow(...P(0, 0), ...P(v[0], v[1]), 'v') + text(...P(v[0] + 0.03, v[1] - 0.12), 'v', 'mono') +
      arrow(...P(0, 0), ...P(active.x, active.y), 'v2') + text(...P(active.x + 0.08, active.y - 0.05), 'rotate(q, v)', 'mono'));
    body += text(20, 250, `rotate(q, v) = (${n4(active.x)}, ${n4(active.y)}, ${n4(active.z)})`, 'mono');
    body += panel(340, 'Passive: the same v, read in axes turned by q', (P) =>
      arrow(...P(0, 0), ...P(ex.x * 1.2, ex.y * 1.2), 'frame') + text(...P(ex.x * 1.25, ex.y * 1.25), "x'", 'muted') +
      arrow(...P(0, 0), ...P(ey.x * 1.2, ey.y * 1.2), 'frame') + text(...P(ey.x * 1.25 - 0.12, ey.y * 1.25), "y'", 'muted') +
      arrow(...P(0, 0), ...P(v[0], v[1]), 'v') + text(...P(v[0] + 0.03, v[1] - 0.12), 'v', 'mono'));
    body += text(360, 250, `rotateInverse(q, v) = (${n4(passive.x)}, ${n4(passive.y)}, ${n4(passive.z)})`, 'mono');
    body += text(20, 278, "q = fromAxisAngle([0, 0, 1], 60°), v = (1, 0.25, 0). Right: rotateInverse gives v's coordinates in the turned axes x', y', z'.", 'muted');
    out['active-passive.svg'] = svg(800, 292, body, 'Active and passive readings of one rotation');
  }

  // 3. Intrinsic vs extrinsic: the same rotation, the sequence read backwards.
  {
    const angles = [30, 20, 10];
    const intrinsic = qk.fromEuler(angles, 'ZYX', deg);
    const extrinsic = qk.fromEuler([...angles].reverse(), 'xyz', deg);
    const product = qk.multiply(qk.multiply(qk.fromAxisAngle([0, 0, 1], 30, deg), qk.fromAxisAngle([0, 1, 0], 20, deg)), qk.fromAxisAngle([1, 0, 0], 10, deg));
    const box = (x, y, label, sub, cls) => `<rect x="${x}" y="${y}" width="150" height="48" rx="6" class="${cls}"/>` + text(x + 75, y + 21, label, 'mono', 'middle') + text(x + 75, y + 39, sub, 'muted', 'middle');
    let body = text(20, 28, "fromEuler([30, 20, 10], 'ZYX') — intrinsic: about the moving axes, z first", 'title');
    body += box(20, 45, 'Z 30°', 'about z', 'hl') + arrow(172, 69, 198, 69, 'axis') + box(200, 45, 'Y 20°', "about the new y'", 'cell') + arrow(352, 69, 378, 69, 'axis') + box(380, 45, 'X 10°', "about the newer x''", 'cell');
    body += text(20, 130, "fromEuler([10, 20, 30], 'xyz') — extrinsic: about the fixed axes, x first", 'title');
    body += box(20, 147, 'x 10°', 'about fixed x', 'cell') + arrow(172, 171, 198, 171, 'axis') + box(200, 147, 'y 20°', 'about fixed y', 'cell') + arrow(352, 171, 378, 171, 'axis') + box(380, 147, 'z 30°', 'about fixed z', 'hl');
    body += text(20, 232, `'ZYX' [30, 20, 10] → ${qk.format(intrinsic, 'array_wxyz', 6)}`, 'mono');
    body += text(20, 254, `'xyz' [10, 20, 30] → ${qk.format(extrinsic, 'array_wxyz', 6)}`, 'mono');
    body += text(20, 276, `Rz(30°)·Ry(20°)·Rx(10°) → ${qk.format(product, 'array_wxyz', 6)}`, 'mono');
    body += text(20, 300, 'multiply(a, b) applies b first: the fixed-axes sequence x, y, z is the product Rz·Ry·Rx.', 'muted');
    out['intrinsic-extrinsic.svg'] = svg(620, 316, body, 'An intrinsic sequence equals the extrinsic one read backwards');
  }

  // 4. Matrix layouts: one matrix, two index orders.
  {
    const q = qk.fromAxisAngle([0, 0, 1], 90, deg);
    const col = qk.toMat3(q);
    const row = qk.toMat3(q, { layout: 'row-major' });
    const grid = (ox, title, values, indexOf) => {
      let b = text(ox, 28, title, 'title');
      for (let r = 0; r < 3; ++r) {
        for (let c = 0; c < 3; ++c) {
          const i = indexOf(r, c);
          const x = ox + c * 78;
          const y = 44 + r * 56;
          b += `<rect x="${x}" y="${y}" width="70" height="48" rx="6" class="${c === 0 ? 'hl' : 'cell'}"/>`;
          b += text(x + 35, y + 19, `[${i}]`, 'muted', 'middle') + text(x + 35, y + 39, n4(values[i]), 'mono', 'middle');
        }
      }
      return b;
    };
    let body = grid(20, "toMat3(q): column-major (default)", col, (r, c) => c * 3 + r);
    body += grid(330, "toMat3(q, { layout: 'row-major' })", row, (r, c) => r * 3 + c);
    body += text(20, 236, 'q = fromAxisAngle([0, 0, 1], 90°). The same matrix, drawn as it reads (row r, column c);', 'muted');
    body += text(20, 254, '[i] is where each element sits in the array. Column 0 (shaded) is the image of +x: (0, 1, 0).', 'muted');
    out['matrix-layouts.svg'] = svg(560, 270, body, 'Column-major and row-major storage of one rotation matrix');
  }
  return out;
}

/** Writes the pictures into `dir` with the package of dist/; returns their names. */
export async function writeDiagrams(dir) {
  const { createQuatkit } = await import(pathToFileURL(path.join(root, 'dist', 'create.js')).href);
  const qk = await createQuatkit();
  mkdirSync(dir, { recursive: true });
  const files = diagrams(qk);
  for (const [name, text] of Object.entries(files)) writeFileSync(path.join(dir, name), text);
  return Object.keys(files);
}
