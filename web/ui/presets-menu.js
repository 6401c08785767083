// The presets menu (model/presets.js): choose one, then set q₁ or q₂ to it.
// It goes through the page's state like any edit — one undo step — and
// turns "keep normalized" off (in the same step) for the two presets that
// must stay un-normalized.
import { h, setText } from './dom.js';
import { presets, presetById, lockAngle } from '../model/presets.js';

export function createPresetsMenu(container, app) {
  const { qk } = app;
  const select = h('select', { id: 'preset' });
  const label = h('label', { for: 'preset' });
  const buttons = ['q1', 'q2'].map((key) => h('button', { type: 'button', id: `preset-${key}`, onclick: () => apply(key) }));
  const note = h('p', { class: 'hint', id: 'preset-note' });
  const options = presets.map((p) => h('option', { value: p.id }));
  select.append(...options);
  container.append(h('div', { class: 'preset-row' }, label, select, ...buttons), note);

  function apply(key) {
    const p = presetById(select.value);
    const patch = { [key]: p.make(qk, app.state) };
    if (p.unit === false && app.state.keepNormalized) patch.keepNormalized = false;
    app.update(patch);
    app.commit();
  }

  let renderedFor = '';
  return {
    render() {
      const { i18n, state } = app;
      const key = `${state.lang} ${state.eulerSeq}`;
      if (key === renderedFor) return;
      renderedFor = key;
      setText(label, i18n.t('presetLabel'));
      presets.forEach((p, i) => {
        const text = p.label
          ? i18n.t('presetTurn', { angle: p.label.angle, axis: p.label.axis })
          : i18n.t(`preset_${p.id}`, { seq: state.eulerSeq, angle: lockAngle(state.eulerSeq) });
        setText(options[i], text);
      });
      buttons.forEach((b, i) => setText(b, i18n.t('presetSet', { name: i === 0 ? 'q₁' : 'q₂' })));
      setText(note, i18n.t('presetNote'));
    },
  };
}
