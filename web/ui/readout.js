// What one quaternion measures (model/measure.js), shown: its text, ‖q‖,
// the unit flag, M_q (and the 4×4 form on request), det M_q, the
// orthogonality error, and — when q is not unit — the sheet's note 8 made
// explicit (unit within the stated tolerance of model/measure.js).  Exact values are kept in data-value / data-q for tests and
// for anyone inspecting the page.
import { h, setText, setData, show } from './dom.js';
import { fixed, small, displayMinus } from './numbers.js';

function matrixTable(size) {
  const cells = [];
  const rows = [];
  for (let r = 0; r < size; ++r) {
    const tds = [];
    for (let c = 0; c < size; ++c) {
      const td = h('td', { 'data-index': String(c * size + r) });
      cells[c * size + r] = td; // column-major, as quatkit returns it
      tds.push(td);
    }
    rows.push(h('tr', {}, tds));
  }
  return { table: h('table', { class: 'matrix', 'data-role': `m${size}` }, h('tbody', {}, rows)), cells };
}

export function createReadout(container, { id, onNormalize } = {}) {
  const m3 = matrixTable(3);
  const m4 = matrixTable(4);
  const el = {
    qtext: h('code', { class: 'qtext' }),
    norm: h('dd', { 'data-role': 'norm' }),
    unit: h('span', { class: 'badge', 'data-role': 'unit' }),
    unitRule: h('span', { class: 'hint', 'data-role': 'unit-rule' }),
    det: h('dd', { 'data-role': 'det' }),
    ortho: h('dd', { 'data-role': 'ortho' }),
    normLabel: h('dt'),
    detLabel: h('dt'),
    orthoLabel: h('dt'),
    m3Caption: h('figcaption'),
    m4Caption: h('figcaption'),
    stretchTitle: h('h3'),
    stretchText: h('p', { 'data-role': 'stretch-text' }),
    stretchView: h('p', { class: 'hint' }),
    normalize: onNormalize ? h('button', { type: 'button', class: 'primary', onclick: onNormalize }) : null,
  };
  el.m4Figure = h('figure', { class: 'matrix-figure' }, el.m4Caption, m4.table);
  el.stretch = h(
    'div',
    { class: 'stretch', role: 'note', 'data-role': 'stretch', hidden: true },
    el.stretchTitle,
    el.stretchText,
    el.stretchView,
    el.normalize,
  );
  const root = h(
    'div',
    { class: 'readout', id },
    h('p', { class: 'qline' }, el.qtext, ' ', el.unit, ' ', el.unitRule),
    h(
      'dl',
      { class: 'stats' },
      h('div', {}, el.normLabel, el.norm),
      h('div', {}, el.detLabel, el.det),
      h('div', {}, el.orthoLabel, el.ortho),
    ),
    h('div', { class: 'matrices' }, h('figure', { class: 'matrix-figure' }, el.m3Caption, m3.table), el.m4Figure),
    el.stretch,
  );
  container.append(root);

  const fill = (cells, values) => {
    values.forEach((v, i) => {
      const cell = cells[i];
      const exact = String(v);
      if (cell.dataset.value !== exact) {
        cell.dataset.value = exact;
        setText(cell, fixed(v, 4));
      }
    });
  };

  return {
    root,
    /**
     * @param m   measure(qk, q) (or null when it could not be computed)
     * @param o   { i18n, text: formatted q, show4x4, kind: 'quat' | 'lerp', viewHint: string | null }
     */
    render(m, { i18n, text, show4x4, kind = 'quat', viewHint = null }) {
      setText(el.normLabel, i18n.t('norm'));
      setText(el.detLabel, i18n.t('det'));
      setText(el.orthoLabel, i18n.t('orthoError'));
      setText(el.m3Caption, i18n.t('matrixTitle'));
      setText(el.m4Caption, i18n.t('matrix4Title'));
      setText(el.stretchTitle, i18n.t('stretchTitle'));
      if (el.normalize) setText(el.normalize, i18n.t('normalize'));
      setText(el.qtext, displayMinus(text));
      setData(root, 'q', JSON.stringify([m.q.w, m.q.x, m.q.y, m.q.z]));
      setText(el.norm, fixed(m.norm, 6));
      setData(el.norm, 'value', String(m.norm));
      setText(el.unit, i18n.t(m.unit ? 'unit' : 'notUnit'));
      setText(el.unitRule, i18n.t('unitRule'));
      el.unit.classList.toggle('bad', !m.unit);
      setData(root, 'unit', String(m.unit));
      setText(el.det, fixed(m.det, 6));
      setData(el.det, 'value', String(m.det));
      setText(el.ortho, small(m.orthoError));
      setData(el.ortho, 'value', String(m.orthoError));
      fill(m3.cells, m.m3);
      show(el.m4Figure, show4x4);
      if (show4x4) fill(m4.cells, m.m4);

      show(el.stretch, !m.unit);
      root.classList.toggle('non-unit', !m.unit);
      if (!m.unit) {
        const params = { norm: fixed(m.norm, 6), det: fixed(m.det, 4), err: small(m.orthoError) };
        // Which explanation is true here: lerp's norm went below or above 1;
        // q/‖q‖ is the identity (decided on the rotation, not on M_q looking
        // orthogonal: [1e-7, (0, 0, 1)] is a half-turn, its M_q diag(−1, −1, 1));
        // or the general stretch.
        let key = 'stretchText';
        if (kind === 'lerp') key = m.norm < 1 ? 'stretchLerpShrinks' : 'stretchLerpGrows';
        else if (m.identity) key = 'stretchIdentity';
        setText(el.stretchText, i18n.t(key, params));
        setText(el.stretchView, viewHint ?? '');
        show(el.stretchView, viewHint !== null);
      }
    },
  };
}
