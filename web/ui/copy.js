// The copy panel: q₁, q₂ or the quaternion in the view, as a wxyz or xyzw
// array, in the sheet's notation, as a C++ or JavaScript snippet using
// quatkit, as its matrix (flat row- or column-major, GLSL, numpy, in the
// chosen layout), as Euler angles or axis–angle (in the chosen sequence and
// unit), or the page's link (model/snippets.js).  The text is shown, then put on the
// clipboard when the browser allows it.
import { h, setText, setValue, setAttr } from './dom.js';
import { copyFormats, snippet } from '../model/snippets.js';
import { toUnit } from './angles.js';

const labels = {
  wxyz: 'copyWxyz',
  xyzw: 'copyXyzw',
  sheet: 'copySheet',
  cpp: 'copyCpp',
  js: 'copyJs',
  matRow: 'copyMatRow',
  matCol: 'copyMatCol',
  glsl: 'copyGlsl',
  numpy: 'copyNumpy',
  euler: 'copyEuler',
  axisAngle: 'copyAxisAngle',
  link: 'copyLink',
};

export function createCopy(container, app) {
  const { qk } = app;
  const title = h('h2');
  const sourceLabel = h('span');
  const source = h('select', { id: 'copy-source' }, h('option', { value: 'current' }), h('option', { value: 'q1' }, 'q₁'), h('option', { value: 'q2' }, 'q₂'));
  const buttons = Object.fromEntries(copyFormats.map((f) => [f, h('button', { type: 'button', id: `copy-${f}`, onclick: () => copy(f) })]));
  const out = h('pre', { id: 'copy-out', class: 'copy-out', tabindex: '0' });
  const status = h('p', { class: 'hint', role: 'status', 'aria-live': 'polite' });
  let last = 'wxyz'; // the format last chosen (shown from the start: no empty box)
  let statusKey = null;
  container.append(
    title,
    h('label', { class: 'field-inline' }, sourceLabel, source),
    h('div', { class: 'button-row' }, Object.values(buttons)),
    out,
    status,
  );
  source.addEventListener('change', () => app.update({ copySource: source.value }));

  const text = (f) => {
    const q = app.quatOf(app.state.copySource);
    const { state } = app;
    const context = { layout: state.matrixLayout, seq: state.eulerSeq, unit: state.angleUnit, toUnit: (a) => toUnit(qk, a, state.angleUnit), link: location.href };
    return q === null ? '—' : snippet(qk, q, f, context);
  };

  async function copy(f) {
    last = f;
    const value = text(f);
    out.textContent = value;
    statusKey = 'copyManual';
    try {
      await navigator.clipboard.writeText(value);
      statusKey = 'copied';
    } catch {
      /* no clipboard permission (e.g. an insecure origin): the text is shown */
    }
    setText(status, app.i18n.t(statusKey));
  }

  return {
    render() {
      const { i18n, state } = app;
      setText(title, i18n.t('copyTitle'));
      setText(sourceLabel, i18n.t('copySource'));
      setText(source.options[0], i18n.t('copyCurrent'));
      setValue(source, state.copySource, true);
      setAttr(out, 'aria-label', i18n.t('copyOutput'));
      for (const f of copyFormats) setText(buttons[f], i18n.t(labels[f]));
      if (last !== null) setText(out, text(last));
      if (statusKey !== null) setText(status, i18n.t(statusKey));
    },
  };
}
