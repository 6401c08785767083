// One quaternion editor (q₁ or q₂): components (number fields + sliders),
// axis + angle, Euler angles in the chosen sequence, and a text field that
// reads any notation or a pasted array in the chosen component order.
// Every edit goes through quatkit (fromWXYZ, normalize, fromAxisAngle,
// fromEuler, parse) and every field is filled from quatkit (toAxisAngle,
// toEuler, format).
//
// The editing model: each group keeps the user's own entry while it is
// being edited, and the other groups follow q.
//  - A group holding the focus is never rewritten (only undo/redo and the
//    page's own switches — unit, sequence, order — redisplay it).
//  - Axis + angle and Euler keep the entry after the user leaves, as long
//    as q is still the quaternion that entry made; they are redisplayed,
//    in a form that gives back q sign included, only when q changes
//    elsewhere.  The axis is the editor's own while the angle is 0 (q is
//    then the identity whatever the axis); a zero axis is an error only
//    when committed (Enter, or leaving the group) with a non-zero angle.
//  - A field shown by the page remembers the exact value behind its
//    rounded text, so typing back what is shown is an edit that changes
//    nothing: q keeps its bits, sign included (and so do q₁·q₂, the paths
//    and the URL).
//  - An emptied number field gets its last value back when it loses focus.
import { h, setText, show, slots } from './dom.js';
import { fieldText, parseNumber } from './numbers.js';
import { errorMessage, showError } from './errors.js';
import { toUnit, fromUnit, angleDecimals } from './angles.js';
import { readQuaternion, writeQuaternion, componentOrders } from '../model/quat-text.js';
import { axisAngleOf as axisAngleFromModel } from '../model/axis-angle-of.js';

const comps = ['w', 'x', 'y', 'z'];
const axes = ['x', 'y', 'z'];
const sliderStep = 0.01; // one arrow key on a component slider (Shift or Page keys: 0.1)

/** Same quaternion bit for bit (−0 and 0 differ, as the sign matters). */
export const sameQuat = (a, b) => a != null && b != null && comps.every((c) => Object.is(a[c], b[c]));

const numberInput = (id) => h('input', { type: 'text', inputmode: 'decimal', id, class: 'num', autocomplete: 'off', spellcheck: 'false' });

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
    const num = numberInput(id(c));
    num.dataset.comp = c;
    comp[c] = { range, num };
    s.components.append(label, range, num);
  }
  // ---- axis + angle ----
  const axis = {};
  for (const c of axes) {
    axis[c] = numberInput(id(`axis-${c}`));
    s.axis.append(h('label', { class: 'stack' }, h('span', {}, c), axis[c]));
  }
  const angleNum = numberInput(id('angle'));
  const angleRange = h('input', { type: 'range', id: id('angle-range'), min: '-360', max: '360', step: '1' });
  const angleLabel = h('label', { for: id('angle') });
  s.angle.append(angleLabel, angleRange, angleNum);
  // The other descriptions of q and of −q (sheet §4), a readout beside the entry: it does not edit.
  const axisAlt = h('p', { class: 'hint axis-alt', id: id('axis-alt'), 'aria-live': 'off' });
  s.angle.after(axisAlt);
  let axisAltFor = '';
  // ---- Euler ----
  const euler = [0, 1, 2].map((i) => numberInput(id(`euler-${i}`)));
  const eulerLabels = euler.map(() => h('span'));
  euler.forEach((input, i) => s.euler.append(h('label', { class: 'stack' }, eulerLabels[i], input)));
  // ---- text ----
  s.text.id = id('text');
  s.notation.id = id('notation');
  s.order.id = id('order');
  s['text-read'].id = id('text-read');
  for (const n of ['sheet', 'hamilton', 'array_wxyz']) s.notation.append(h('option', { value: n }));
  for (const o of componentOrders) s.order.append(h('option', { value: o }, o === 'wxyz' ? 'w, x, y, z' : 'x, y, z, w'));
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
  const typedFields = { components: comps.map((c) => comp[c].num), axis: [...axes.map((c) => axis[c]), angleNum], euler, text: [s.text] };

  // ---- what each field shows, and the exact value behind it ----
  const shown = new Map(); // input → { text, value }: what the page wrote there
  const lastGood = new Map(); // input → the last text it held that could be read
  function display(input, value, decimals) {
    const text = fieldText(value, decimals);
    shown.set(input, { text, value });
    lastGood.set(input, text);
    if (input.value !== text) input.value = text;
  }
  /** The field's number: the exact value when it still shows what the page wrote, else what was typed (NaN if unreadable). */
  function read(input) {
    const was = shown.get(input);
    return was !== undefined && input.value === was.text ? was.value : parseNumber(input.value);
  }
  const asShown = (input) => shown.get(input)?.text === input.value;

  // The q each group's display was made from, and the q the user's entry in it made.
  const base = { components: null, axis: null, euler: null, text: null };
  const entry = { components: null, axis: null, euler: null, text: null };
  let zeroAxisPending = false; // a zero axis with a non-zero angle: not applied, an error once committed
  let readAs = null; // how the text field's content was read ('xyzw', 'names', …), once the user typed

  // Inline messages, as functions of the language so a switch re-translates them.
  const pending = { components: null, axis: null, euler: null, text: null };
  const setError = (group, message) => {
    pending[group] = message;
    showError(errors[group], message === null ? null : message(app.i18n), fieldsOf[group]);
  };
  const clearErrors = () => {
    for (const g of Object.keys(pending)) if (pending[g] !== null) setError(g, null);
  };

  /**
   * Applies the q computed from one group.  `compute` returns a quaternion,
   * or null for an entry that is not finished (nothing changes, no message).
   */
  function accept(group, compute, { context = 'quaternion', source = '', typed = true } = {}) {
    let q;
    try {
      if (typed && base[group] !== null && typedFields[group].every(asShown)) q = base[group]; // what is shown: nothing changes
      else {
        q = compute();
        if (q === null) return setError(group, null);
        if (sameQuat(q, app.state[key])) q = app.state[key];
        else {
          if (qk.norm(q) === 0) return setError(group, (i18n) => i18n.t('zeroQuaternion'));
          if (app.state.keepNormalized && !qk.isUnit(q)) q = qk.normalize(q);
          if (!app.usable(q)) return setError(group, (i18n) => i18n.t('tooLarge'));
        }
      }
    } catch (error) {
      if (error instanceof TypeError || error instanceof RangeError) setError(group, (i18n) => i18n.t('notANumber'));
      else setError(group, (i18n) => errorMessage(i18n, error, context, source));
      return;
    }
    setError(group, null);
    entry[group] = q;
    app.setQuat(key, q, group);
    app.repaint(); // the same q still repaints this editor's notes (how the text was read)
  }

  function normalizeNow() {
    try {
      app.setQuat(key, qk.normalize(app.state[key]), 'normalize');
    } catch (error) {
      setError('components', (i18n) => errorMessage(i18n, error));
    }
    app.commit();
  }

  // ---- components: the edited one from its field, the others exactly from the state ----
  const withComponent = (c, v) => ({ ...app.state[key], [c]: v });
  /**
   * A slider moved component c to v: with keep-normalized on, c stays at v
   * (under the pointer) and the other three are rescaled to keep ‖q‖ = 1.
   */
  function sliderQuat(c, v) {
    if (!app.state.keepNormalized) return withComponent(c, v);
    const u = Math.max(-1, Math.min(1, v));
    const q = withComponent(c, u);
    const others = comps.filter((o) => o !== c);
    const rest = Math.sqrt(others.reduce((sum, o) => sum + q[o] * q[o], 0));
    const want = Math.sqrt(Math.max(0, 1 - u * u));
    if (rest > 0) for (const o of others) q[o] *= want / rest;
    else q[others[0]] = want; // from the identity (or a pure axis): the rest goes to the next component
    return q;
  }
  for (const c of comps) {
    const { num, range } = comp[c];
    // Typed: the four fields as they stand (the others are not rewritten while the group is in use).
    num.addEventListener('input', () =>
      accept('components', () => {
        const v = comps.map((o) => read(comp[o].num));
        if (!v.every(Number.isFinite)) throw new RangeError('not a number');
        return qk.fromWXYZ(v);
      }),
    );
    const fromSlider = (v) =>
      accept(
        'components',
        () => {
          const p = sliderQuat(c, v);
          return qk.fromWXYZ(comps.map((o) => p[o]));
        },
        { typed: false },
      );
    range.addEventListener('input', () => fromSlider(range.valueAsNumber));
    // The keyboard moves a component by a step one can see (0.01, or 0.1
    // with Shift / Page keys) from its exact value.
    range.addEventListener('keydown', (e) => {
      const big = e.shiftKey || e.key.startsWith('Page') ? 10 : 1;
      const steps = { ArrowRight: 1, ArrowUp: 1, PageUp: 1, ArrowLeft: -1, ArrowDown: -1, PageDown: -1 };
      const lim = Number(range.max);
      let v;
      if (e.key in steps) v = Math.round((app.state[key][c] + steps[e.key] * big * sliderStep) / sliderStep) * sliderStep;
      else if (e.key === 'Home') v = -lim;
      else if (e.key === 'End') v = lim;
      else return;
      e.preventDefault();
      v = Math.max(-lim, Math.min(lim, Number(v.toFixed(2))));
      range.value = String(v);
      fromSlider(v);
      app.commit();
    });
  }

  // ---- axis + angle ----
  const unit = () => app.state.angleUnit;
  const readAxisAngle = () => {
    const a = axes.map((c) => read(axis[c]));
    const angle = read(angleNum);
    if (![...a, angle].every(Number.isFinite)) throw new RangeError('not a number');
    zeroAxisPending = false;
    if (angle === 0) return qk.identity(); // any axis: the axis stays the editor's own
    if (a.every((v) => v === 0)) {
      zeroAxisPending = true; // maybe mid-entry: said only when committed
      return null;
    }
    return qk.fromAxisAngle(a, fromUnit(qk, angle, unit()));
  };
  for (const c of axes) axis[c].addEventListener('input', () => accept('axis', readAxisAngle, { context: 'axis' }));
  angleNum.addEventListener('input', () => {
    const v = read(angleNum);
    if (Number.isFinite(v)) angleRange.value = String(v);
    accept('axis', readAxisAngle, { context: 'axis' });
  });
  angleRange.addEventListener('input', () => {
    angleNum.value = fieldText(angleRange.valueAsNumber, angleDecimals(unit()));
    lastGood.set(angleNum, angleNum.value);
    accept('axis', readAxisAngle, { context: 'axis', typed: false });
  });

  // ---- Euler: the three fields as typed, in the chosen sequence ----
  for (const input of euler) {
    input.addEventListener('input', () =>
      accept('euler', () => {
        const a = euler.map(read);
        if (!a.every(Number.isFinite)) throw new RangeError('not a number');
        return qk.fromEuler(a.map((v) => fromUnit(qk, v, unit())), app.state.eulerSeq);
      }),
    );
  }

  // ---- text ----
  s.text.addEventListener('input', () =>
    accept('text', () => {
      const text = s.text.value;
      readAs = null;
      const r = readQuaternion(qk, text, app.state.order);
      readAs = r.read;
      return r.q;
    }, { context: 'text', source: s.text.value.replaceAll('−', '-') }),
  );
  s.notation.addEventListener('change', () => app.update({ notation: s.notation.value }));
  s.order.addEventListener('change', () => app.update({ order: s.order.value }));

  // ---- commits: Enter, slider release, leaving a group ----
  const groupNames = ['components', 'axis', 'euler', 'text'];
  function commitGroup(g) {
    if (g === 'axis' && zeroAxisPending) setError('axis', (i18n) => i18n.t('zeroAxis'));
    app.commit();
  }
  for (const g of groupNames) {
    groups[g].addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && e.target.tagName === 'INPUT') commitGroup(g);
    });
    groups[g].addEventListener('change', (e) => {
      if (e.target.type === 'range') app.commit(); // a slider released
    });
    groups[g].addEventListener('focusout', (e) => {
      const field = e.target;
      // An emptied number field gets its last value back (and the group its q).
      if (field.classList.contains('num') && field.value.trim() === '' && lastGood.has(field)) {
        field.value = lastGood.get(field);
        field.dispatchEvent(new Event('input', { bubbles: true }));
      }
      if (!groups[g].contains(e.relatedTarget)) commitGroup(g);
      else app.commit(); // each field left is an undo step of its own
    });
    for (const f of typedFields[g]) {
      f.addEventListener('input', () => {
        if (f !== s.text && Number.isFinite(parseNumber(f.value))) lastGood.set(f, f.value);
      });
    }
  }

  s.normalize.addEventListener('click', normalizeNow);
  s.negate.addEventListener('click', () => {
    app.setQuat(key, qk.negate(app.state[key]), 'negate');
    app.commit();
  });

  const focusIn = (g) => groups[g].contains(document.activeElement);
  /** Whether group g's fields still stand for q: they were made from it, or the user's entry made it. */
  const holds = (g, q) => sameQuat(base[g], q) || sameQuat(entry[g], q);

  const axisAngleOf = (q) => axisAngleFromModel(qk, q); // q is never zero: the editors refuse it
  /** Euler angles giving back q/‖q‖ sign included: scipy's, with 360° added to (or taken from) the first if they give −q. */
  function eulerOf(q, seq) {
    const e = qk.toEuler(q, seq);
    const a = [...e.angles];
    if (qk.dot(qk.fromEuler(a, seq), q) < 0) a[0] += a[0] <= 0 ? 2 * Math.PI : -2 * Math.PI;
    return { angles: a, gimbalLock: e.gimbalLock };
  }

  /** Writes a group from q (the page's display: it gives back q sign included). */
  const showGroup = {
    components(q) {
      for (const c of comps) display(comp[c].num, q[c], 6);
      base.components = q;
      entry.components = null;
    },
    axis(q) {
      const u = unit();
      const aa = axisAngleOf(q);
      axes.forEach((c, i) => display(axis[c], aa.axis[i], 4));
      const angle = toUnit(qk, aa.angle, u);
      display(angleNum, angle, angleDecimals(u));
      angleRange.value = String(angle);
      base.axis = q;
      entry.axis = null;
      zeroAxisPending = false;
      if (pending.axis !== null) setError('axis', null);
    },
    euler(q) {
      const u = unit();
      const e = eulerOf(q, app.state.eulerSeq);
      e.angles.forEach((a, i) => display(euler[i], toUnit(qk, a, u), angleDecimals(u)));
      base.euler = q;
      entry.euler = null;
      if (pending.euler !== null) setError('euler', null);
    },
    text(q) {
      // One minus sign on display, and never "−0" (a component −0 reads as 0 anyway).
      const text = writeQuaternion(qk, q, app.state.notation, app.state.order)
        .replaceAll('-', '−')
        .replace(/−0(?![\d.e])/gi, '0');
      shown.set(s.text, { text, value: q });
      if (s.text.value !== text) s.text.value = text;
      base.text = q;
      if (!sameQuat(entry.text, q)) readAs = null;
    },
  };
  // Entering a group that q has moved away from since the last paint (keys
  // typed faster than frames): it shows q before the user types in it.
  for (const g of groupNames) {
    groups[g].addEventListener('focusin', (e) => {
      if (groups[g].contains(e.relatedTarget) || pending[g] !== null) return;
      // The Euler sequence or the angle unit changed since the last paint: the
      // angle groups still show the old ones, so both are written in the new ones now
      // (and the next paint, seeing them current, leaves the group being typed in alone).
      const angles = `${app.state.eulerSeq} ${app.state.angleUnit}`;
      if ((g === 'axis' || g === 'euler') && angles !== shownWith) {
        showGroup.axis(app.state[key]);
        showGroup.euler(app.state[key]);
        shownWith = angles;
      } else if (!holds(g, app.state[key])) showGroup[g](app.state[key]);
      else return;
      // The field's text was just replaced, which drops the selection that focusing
      // it by Tab (or a tool's fill) made: select it again, so that typing replaces
      // the new text instead of being appended to it.
      if (e.target instanceof HTMLInputElement && e.target.type === 'text') e.target.select();
    });
  }

  let shownWith = ''; // the sequence and unit the angle groups were last written in
  /**
   * q = Rot[θ, n] is also Rot[−θ, −n] (what the sheet's §4 calls −q), and −q
   * is Rot[360° − θ, −n] = Rot[θ − 360°, n]: both checked by quatkit
   * (fromAxisAngle of each description, kept in data-same / data-negated).
   */
  function renderAxisAlt(q, u, uText) {
    const key = `${JSON.stringify(q)} ${u} ${app.state.lang}`;
    if (key === axisAltFor) return;
    axisAltFor = key;
    const { axis: n, angle } = axisAngleOf(q);
    const minusN = n.map((v) => -v);
    const vec = (a) => `(${a.map((v) => fieldText(v, 4)).join(', ')})`;
    const ang = (r) => `${fieldText(toUnit(qk, r, u), angleDecimals(u))}${u === 'rad' ? ' rad' : uText}`;
    const same = qk.fromAxisAngle(minusN, -angle);
    const negated = qk.fromAxisAngle(minusN, 2 * Math.PI - angle);
    axisAlt.dataset.same = JSON.stringify([same.w, same.x, same.y, same.z]);
    axisAlt.dataset.negated = JSON.stringify([negated.w, negated.x, negated.y, negated.z]);
    setText(
      axisAlt,
      app.i18n.t('axisAltText', {
        minusAngle: ang(-angle),
        minusAxis: vec(minusN),
        negAngle: ang(2 * Math.PI - angle),
        negAngle2: ang(angle - 2 * Math.PI),
        axis: vec(n),
      }),
    );
  }
  return {
    /** Refills the groups that follow q; `force` (undo, redo, the page's switches) rewrites every group. */
    render(force) {
      const { i18n, state } = app;
      const q = state[key];
      const name = i18n.t(`${key}Title`).split(' ')[0];
      const u = state.angleUnit;
      const uText = i18n.t(u === 'rad' ? 'unitRad' : 'unitDeg');
      const with_ = `${state.eulerSeq} ${u}`;
      const rewriteAngles = force || with_ !== shownWith;
      shownWith = with_;
      if (force) {
        clearErrors();
        zeroAxisPending = false;
        readAs = null;
      }
      setText(s.title, i18n.t(`${key}Title`));
      s.negate.title = i18n.t('negateTitle');
      // components: the sliders follow q (but the one in use); the number
      // fields too, except while the user types in them
      const inComponents = focusIn('components');
      const rewriteNumbers = force || !inComponents || document.activeElement.type === 'range' || !holds('components', q);
      const lim = state.keepNormalized ? '1' : '2';
      for (const c of comps) {
        const { range, num } = comp[c];
        if (range.max !== lim) {
          range.min = `-${lim}`;
          range.max = lim;
        }
        num.setAttribute('aria-label', i18n.t('componentAria', { name, c }));
        range.setAttribute('aria-label', i18n.t('componentSliderAria', { name, c }));
        if (force || document.activeElement !== range) {
          if (range.value !== String(q[c])) range.value = String(q[c]);
        }
      }
      if (rewriteNumbers) {
        showGroup.components(q);
        if (pending.components !== null && !force) setError('components', null);
      }
      // axis + angle (of q/‖q‖; quatkit's toAxisAngle normalizes)
      setText(angleLabel, i18n.t('angleIn', { unit: uText }));
      for (const c of axes) axis[c].setAttribute('aria-label', i18n.t('axisAria', { name, c }));
      angleNum.setAttribute('aria-label', i18n.t('angleAriaIn', { name, unit: uText }));
      angleRange.setAttribute('aria-label', i18n.t('angleSliderAriaIn', { name, unit: uText }));
      const turn = u === 'rad' ? 2 * Math.PI : 360;
      if (Number(angleRange.max) !== turn) {
        angleRange.min = String(-turn);
        angleRange.max = String(turn);
        angleRange.step = u === 'rad' ? '0.001' : '1';
      }
      if (rewriteAngles || (!focusIn('axis') && !holds('axis', q))) showGroup.axis(q);
      renderAxisAlt(q, u, uText);
      // Euler
      const seq = state.eulerSeq;
      const kind = i18n.t(seq === seq.toUpperCase() ? 'intrinsic' : 'extrinsic');
      setText(s['euler-legend'], i18n.t('eulerLegendIn', { seq, kind, unit: i18n.t(u === 'rad' ? 'unitNameRad' : 'unitNameDeg') }));
      eulerLabels.forEach((l, i) => setText(l, i18n.t('eulerAngleIn', { i: i + 1, axis: seq[i], unit: uText })));
      euler.forEach((input, i) => input.setAttribute('aria-label', `${name}, ${i18n.t('eulerAngleIn', { i: i + 1, axis: seq[i], unit: uText })}`));
      if (rewriteAngles || (!focusIn('euler') && !holds('euler', q))) showGroup.euler(q);
      show(s.gimbal, qk.toEuler(q, seq).gimbalLock);
      setText(s.gimbal, i18n.t(sameQuat(entry.euler, q) ? 'gimbalLockTyped' : 'gimbalLock'));
      // text
      s.text.setAttribute('aria-label', i18n.t('textAria', { name }));
      s.notation.setAttribute('aria-label', i18n.t('notationAria'));
      s.order.setAttribute('aria-label', i18n.t('orderAria'));
      setText(s['order-label'], i18n.t('orderLabel'));
      const labels = { sheet: 'notationSheet', hamilton: 'notationHamilton', array_wxyz: state.order === 'xyzw' ? 'notationArrayXyzw' : 'notationArray' };
      for (const o of s.notation.options) setText(o, i18n.t(labels[o.value]));
      if (s.notation.value !== state.notation) s.notation.value = state.notation;
      if (s.order.value !== state.order) s.order.value = state.order;
      if (force || (!focusIn('text') && pending.text === null)) showGroup.text(q);
      const readKeys = { wxyz: 'readWxyz', xyzw: 'readXyzw', names: 'readNames', sheet: 'readSheet', hamilton: 'readHamilton' };
      show(s['text-read'], readAs !== null && pending.text === null);
      if (readAs !== null) setText(s['text-read'], i18n.t(readKeys[readAs], { w: fieldText(q.w, 6) }));
      setText(s['text-hint'], i18n.t('textHintOrders'));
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
