// The algebra panel (sheet, sections 2–4), every value from quatkit:
// q₁q₂ beside q₂q₁ (not commutative: that is the lesson, shown as
// information), inverse, conjugate and canonical form of each, their dot
// product, the sheet's θ of section 7 (cos θ = q₁·q₂) beside the rotation
// angle between them, and the −q flip (the same rotation).
import { h, setText } from './dom.js';
import { fixed, displayMinus } from './numbers.js';
import { degrees } from './angles.js';

/** Component tolerance for "same rotation" (q ≈ p or q ≈ −p): a few hundred ε for unit quaternions. */
const sameTolerance = 1e-12;

export function createAlgebra(container, app) {
  const { qk } = app;
  const code = (role) => h('code', { 'data-role': role });
  const el = {
    title: h('h2'),
    products: h('h3'),
    q1q2: code('q1q2'),
    q2q1: code('q2q1'),
    commute: h('span', { class: 'badge', 'data-role': 'commute' }),
    inverseLabel: h('dt'),
    conjugateLabel: h('dt'),
    canonicalLabel: h('dt'),
    inv: [code('inv1'), code('inv2')],
    conj: [code('conj1'), code('conj2')],
    canon: [code('canon1'), code('canon2')],
    dotLabel: h('dt'),
    dot: h('dd', { 'data-role': 'dot' }),
    angleLabel: h('dt'),
    angle: h('dd', { 'data-role': 'angle' }),
    thetaLabel: h('dt'),
    theta: h('dd', { 'data-role': 'theta' }),
    twoThetaLabel: h('dt'),
    twoTheta: h('dd', { 'data-role': 'two-theta' }),
    thetaWhy: h('p', { class: 'hint', 'data-role': 'theta-why' }),
    flipTitle: h('h3'),
    flipText: h('p', { 'data-role': 'flip-text' }),
    flip: h('button', { type: 'button', id: 'flip-q2', onclick: () => flip() }),
  };
  container.append(
    el.title,
    el.products,
    h('p', { class: 'product' }, 'q₁q₂ = ', el.q1q2),
    h('p', { class: 'product' }, 'q₂q₁ = ', el.q2q1),
    h('p', {}, el.commute),
    h(
      'dl',
      { class: 'ops' },
      [
        [el.inverseLabel, el.inv],
        [el.conjugateLabel, el.conj],
        [el.canonicalLabel, el.canon],
      ].map(([label, [a, b]]) => h('div', {}, label, h('dd', {}, h('span', { class: 'which' }, 'q₁'), a), h('dd', {}, h('span', { class: 'which' }, 'q₂'), b))),
    ),
    h(
      'dl',
      { class: 'stats' },
      h('div', {}, el.dotLabel, el.dot),
      h('div', {}, el.thetaLabel, el.theta),
      h('div', {}, el.twoThetaLabel, el.twoTheta),
      h('div', {}, el.angleLabel, el.angle),
    ),
    el.thetaWhy,
    h('div', { class: 'flip' }, el.flipTitle, el.flipText, el.flip),
  );

  function flip() {
    app.setQuat('q2', qk.negate(app.state.q2));
    app.commit();
  }

  const text = (f) => {
    try {
      return displayMinus(qk.format(f(), 'sheet', 5));
    } catch (error) {
      if (error?.name !== 'QuatkitError') throw error;
      return `— (${error.code})`;
    }
  };

  return {
    render() {
      const { state, i18n } = app;
      const { q1, q2 } = state;
      setText(el.title, i18n.t('algebraTitle'));
      setText(el.products, i18n.t('products'));
      const p12 = qk.multiply(q1, q2);
      const p21 = qk.multiply(q2, q1);
      setText(el.q1q2, displayMinus(qk.format(p12, 'sheet', 6)));
      setText(el.q2q1, displayMinus(qk.format(p21, 'sheet', 6)));
      const same = qk.sameRotation(p12, p21, sameTolerance);
      setText(el.commute, i18n.t(same ? 'sameRotationYes' : 'sameRotationNo'));
      el.commute.classList.toggle('info', !same); // q₁q₂ ≠ q₂q₁ is the rule, not a fault
      setText(el.inverseLabel, i18n.t('inverse'));
      setText(el.conjugateLabel, i18n.t('conjugate'));
      setText(el.canonicalLabel, i18n.t('canonical'));
      [q1, q2].forEach((q, i) => {
        setText(el.inv[i], text(() => qk.inverse(q)));
        setText(el.conj[i], text(() => qk.conjugate(q)));
        setText(el.canon[i], text(() => qk.canonical(q)));
      });
      setText(el.dotLabel, i18n.t('dot'));
      const d = qk.dot(q1, q2);
      setText(el.dot, fixed(d, 6));
      el.dot.dataset.value = String(d);
      setText(el.angleLabel, i18n.t('angleBetween'));
      const a = qk.angularDistance(q1, q2);
      el.angle.dataset.value = String(a);
      setText(el.angle, `${fixed(degrees(qk, a), 3)}°`);
      // The sheet's θ (section 7): the angle between q₁ and q₂ as 4-vectors,
      // cos θ = q₁·q₂ (of q/‖q‖).  quatkit's angularDistance is the rotation
      // angle 2·acos|q₁·q₂|, so θ = a/2 when q₁·q₂ ≥ 0 and π − a/2 otherwise;
      // slerp as given turns the object by 2θ.
      const theta = d >= 0 ? a / 2 : Math.PI - a / 2;
      setText(el.thetaLabel, i18n.t('thetaLabel'));
      setText(el.twoThetaLabel, i18n.t('twoThetaLabel'));
      el.theta.dataset.value = String(theta);
      el.twoTheta.dataset.value = String(2 * theta);
      setText(el.theta, `${fixed(degrees(qk, theta), 3)}°`);
      setText(el.twoTheta, `${fixed(degrees(qk, 2 * theta), 3)}°`);
      setText(el.thetaWhy, i18n.t(d >= 0 ? 'thetaWhyShort' : 'thetaWhyLong', { theta: fixed(degrees(qk, theta), 1), two: fixed(degrees(qk, 2 * theta), 1), angle: fixed(degrees(qk, a), 1) }));
      setText(el.flipTitle, i18n.t('flipTitle'));
      const sameFlip = qk.sameRotation(q2, qk.negate(q2), sameTolerance);
      setText(el.flipText, i18n.t('flipText', { neg: displayMinus(qk.format(qk.negate(q2), 'sheet', 6)), same: i18n.t(sameFlip ? 'sameRotationYes' : 'sameRotationNo') }));
      setText(el.flip, i18n.t('flipButton'));
    },
  };
}
