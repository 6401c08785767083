// One quaternion editor (q₁ or q₂): components (number fields + sliders),
// axis + angle (degrees), Euler angles in the chosen sequence, and a text
// field in any of the three notations.  Every edit goes through quatkit
// (fromWXYZ, normalize, fromAxisAngle, fromEuler, parse) and every field is
// refilled from quatkit (toAxisAngle, toEuler, format).  A field being
// typed in is not overwritten until the edit is committed (change / blur);
// an invalid edit shows its message inline and changes nothing.
import { h, setText, setValue, show, slots } from './dom.js';
import { inputValue } from './numbers.js';
import { errorMessage, showError } from './errors.js';
import { degrees, radians } from './angles.js';

const comps = ['w', 'x', 'y', 'z'];
const axes = ['x', 'y', 'z'];

export function createEditor(container, app, key) {
  const { qk } = app;
  container.append(document.getElementById('editor-template').content.cloneNode(true));
  const s = slots(container);
  const id = (name) => `${key}-${name}`;

  // ---- components ----
  const comp = {};
  for (const c of comps) {
    const label = h('label', { for: id(c), class: 'comp-label' }, c);
    const range = h('input', { type: 'range', id: id(`${c}-range`), min: '-1', max: '1', step: '0.001', dataset: { comp: c } });
    const num = h('input', { type: 'number', id: id(c), step: '0.01', class: 'num', dataset: { comp: c } });
    comp[c] = { range, num };
    s.components.append(label, range, num);
  }
  // ---- axis + angle ----
  const axis = {};
  for (const c of axes) {
    const num = h('input', { type: 'number', id: id(`axis-${c}`), step: '0.1', class: 'num' });
    axis[c] = num;
    s.axis.append(h('label', { class: 'stack' }, h('span', {}, c), num));
  }
  const angleNum = h('input', { type: 'number', id: id('angle'), step: '1', class: 'num' });
  const angleRange = h('input', { type: 'range', id: id('angle-range'), min: '-360', max: '360', step: '1' });
  const angleLabel = h('label', { for: id('angle') });
  s.angle.append(angleLabel, angleRange, angleNum);
  // ---- Euler ----
  const euler = [0, 1, 2].map((i) => h('input', { type: 'number', id: id(`euler-${i}`), step: '1', class: 'num' }));
  const eulerLabels = euler.map(() => h('span'));
  euler.forEach((input, i) => s.euler.append(h('label', { class: 'stack' }, eulerLabels[i], input)));
  // ---- text ----
  s.text.id = id('text');
  s.notation.id = id('notation');
  for (const n of ['sheet', 'hamilton', 'array_wxyz']) s.notation.append(h('option', { value: n }));
  s.title.id = id('title');
  container.setAttribute('role', 'group');
  container.setAttribute('aria-labelledby', id('title'));

  const readout = app.createReadout(s.readout, { id: id('readout'), onNormalize: () => normalizeNow() });

  const groups = {
    components: container.querySelector('fieldset.components'),
    axis: container.querySelector('fieldset.axis-angle'),
    euler: container.querySelector('fieldset.euler'),
    text: container.querySelector('fieldset.text'),
  };
  const errors = { components: s['components-error'], axis: s['axis-error'], euler: s['euler-error'], text: s['text-error'] };
  const fieldsOf = {
    components: comps.flatMap((c) => [comp[c].num, comp[c].range]),
    axis: [...axes.map((c) => axis[c]), angleNum, angleRange],
    euler,
    text: [s.text],
  };
  // Inline messages, as functions of the language so a switch re-translates them.
  const pending = { components: null, axis: null, euler: null, text: null };

  const setError = (group, message) => {
    pending[group] = message;
    showError(errors[group], message === null ? null : message(app.i18n), fieldsOf[group]);
  };
  const clearErrors = () => {
    for (const g of Object.keys(pending)) if (pending[g] !== null) setError(g, null);
  };

  /** Applies a new q from one group; other groups are refilled by render(). */
  function accept(group, compute, context, source) {
    let q;
    try {
      q = compute();
      if (qk.norm(q) === 0) return setError(group, (i18n) => i18n.t('zeroQuaternion'));
      if (app.state.keepNormalized) q = qk.normalize(q);
      if (!app.usable(q)) return setError(group, (i18n) => i18n.t('tooLarge'));
    } catch (error) {
      if (error instanceof TypeError || error instanceof RangeError) setError(group, (i18n) => i18n.t('notANumber'));
      else setError(group, (i18n) => errorMessage(i18n, error, context, source));
      return;
    }
    app.setQuat(key, q); // clears this editor's messages
  }

  function normalizeNow() {
    try {
      app.setQuat(key, qk.normalize(app.state[key]));
    } catch (error) {
      setError('components', (i18n) => errorMessage(i18n, error));
    }
    app.commit();
  }

  // Components: the edited one from its field, the others exactly from the state.
  for (const c of comps) {
    const onInput = (from, to) => () => {
      to.value = from.value;
      const v = from.valueAsNumber;
      if (!Number.isFinite(v)) return setError('components', (i18n) => i18n.t('notANumber'));
      const current = qk.toArray(app.state[key], 'wxyz');
      current[comps.indexOf(c)] = v;
      accept('components', () => qk.fromWXYZ(current));
    };
    comp[c].num.addEventListener('input', onInput(comp[c].num, comp[c].range));
    comp[c].range.addEventListener('input', onInput(comp[c].range, comp[c].num));
  }
  const readAxisAngle = () => {
    const a = axes.map((c) => axis[c].valueAsNumber);
    const angle = angleNum.valueAsNumber;
    if (![...a, angle].every(Number.isFinite)) throw new RangeError('not a number');
    return qk.fromAxisAngle(a, radians(qk, angle));
  };
  for (const c of axes) axis[c].addEventListener('input', () => accept('axis', readAxisAngle, 'axis'));
  angleNum.addEventListener('input', () => {
    angleRange.value = angleNum.value;
    accept('axis', readAxisAngle, 'axis');
  });
  angleRange.addEventListener('input', () => {
    angleNum.value = angleRange.value;
    accept('axis', readAxisAngle, 'axis');
  });
  for (const input of euler) {
    input.addEventListener('input', () =>
      accept('euler', () => {
        const deg = euler.map((e) => e.valueAsNumber);
        if (!deg.every(Number.isFinite)) throw new RangeError('not a number');
        return qk.fromEuler(deg.map((d) => radians(qk, d)), app.state.eulerSeq);
      }),
    );
  }
  s.text.addEventListener('input', () => accept('text', () => qk.parse(s.text.value), 'text', s.text.value));
  s.text.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') app.commit();
  });
  s.notation.addEventListener('change', () => app.update({ notation: s.notation.value }));
  // Committing an edit (change = Enter, blur, slider release) refills every
  // field, the edited one included — except a text field with an error,
  // which keeps what the user typed beside its message.
  for (const g of ['components', 'axis', 'euler', 'text']) groups[g].addEventListener('change', (e) => e.target !== s.notation && app.commit());
  s.normalize.addEventListener('click', normalizeNow);
  s.negate.addEventListener('click', () => {
    app.setQuat(key, qk.negate(app.state[key]));
    app.commit();
  });

  const editing = (group, force) => !force && groups[group].contains(document.activeElement);

  return {
    /** Refills the fields from state[key]; `force` also rewrites the field being edited. */
    render(force) {
      const { i18n, state } = app;
      const q = state[key];
      const name = i18n.t(`${key}Title`).split(' ')[0];
      setText(s.title, i18n.t(`${key}Title`));
      s.negate.title = i18n.t('negateTitle');
      // components
      const lim = state.keepNormalized ? '1' : '2';
      for (const c of comps) {
        const { range, num } = comp[c];
        if (range.max !== lim) {
          range.min = `-${lim}`;
          range.max = lim;
        }
        num.setAttribute('aria-label', i18n.t('componentAria', { name, c }));
        range.setAttribute('aria-label', i18n.t('componentSliderAria', { name, c }));
        setValue(num, inputValue(q[c], 6), force);
        setValue(range, String(q[c]), force);
      }
      // axis + angle (of q/‖q‖; quatkit's toAxisAngle normalizes)
      setText(angleLabel, i18n.t('angleDeg'));
      for (const c of axes) axis[c].setAttribute('aria-label', i18n.t('axisAria', { name, c }));
      angleNum.setAttribute('aria-label', i18n.t('angleAria', { name }));
      angleRange.setAttribute('aria-label', i18n.t('angleSliderAria', { name }));
      if (!editing('axis', force) && pending.axis === null) {
        const aa = qk.toAxisAngle(q); // q is never zero: the editors refuse it
        for (const c of axes) setValue(axis[c], inputValue(aa.axis[c], 4), true);
        const deg = inputValue(degrees(qk, aa.angle), 3);
        setValue(angleNum, deg, true);
        setValue(angleRange, deg, true);
      }
      // Euler
      const seq = state.eulerSeq;
      const kind = i18n.t(seq === seq.toUpperCase() ? 'intrinsic' : 'extrinsic');
      setText(s['euler-legend'], i18n.t('eulerLegend', { seq, kind }));
      eulerLabels.forEach((l, i) => setText(l, i18n.t('eulerAngle', { i: i + 1, axis: seq[i] })));
      euler.forEach((input, i) => input.setAttribute('aria-label', `${name}, ${i18n.t('eulerAngle', { i: i + 1, axis: seq[i] })}`));
      if (!editing('euler', force) && pending.euler === null) {
        const e = qk.toEuler(q, seq);
        e.angles.forEach((a, i) => setValue(euler[i], inputValue(degrees(qk, a), 3), true));
        show(s.gimbal, e.gimbalLock);
      }
      setText(s.gimbal, i18n.t('gimbalLock'));
      // text
      s.text.setAttribute('aria-label', i18n.t('textAria', { name }));
      s.notation.setAttribute('aria-label', i18n.t('notationAria'));
      const labels = { sheet: 'notationSheet', hamilton: 'notationHamilton', array_wxyz: 'notationArray' };
      for (const o of s.notation.options) setText(o, i18n.t(labels[o.value]));
      setValue(s.notation, state.notation, true);
      if (pending.text === null) setValue(s.text, qk.format(q, state.notation), force);
      // readout
      const m = app.measure(q);
      readout.render(m, {
        i18n,
        text: qk.format(q, 'sheet', 6),
        show4x4: state.show4x4,
        viewHint: state.subject === key ? null : i18n.t('stretchView', { subject: i18n.t(key === 'q1' ? 'subjectQ1' : 'subjectQ2') }),
      });
      // refresh translated error messages
      for (const g of Object.keys(pending)) if (pending[g] !== null) showError(errors[g], pending[g](i18n), fieldsOf[g]);
    },
    clearErrors,
  };
}
