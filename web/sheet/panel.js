// "The sheet, live": the reference sheet (docs/quaternions-reference-sheet.fr.txt)
// section by section, each formula typeset in MathML with the page's current
// numbers substituted, every result computed by quatkit.  Where the sheet is
// naive or wrong, it says so in place, with the live numbers that show it:
// §4's −q (it describes q), §7's division by sin θ and its long way, note 8's
// criterion |s| > 1 (not sufficient).  The formulas are built once; a render
// writes only the numbers and texts that changed, and nothing at all while
// the panel is closed or its inputs are the same (see main.js for when).
import { h, setText, show } from '../ui/dom.js';
import { fixed, small, fieldText, parseNumber } from '../ui/numbers.js';
import { toUnit } from '../ui/angles.js';
import { axisAngleOf } from '../model/axis-angle-of.js';
import { attempt } from '../model/interpolate.js';
import { m, mi, mo, fence, mn, row, frac, sqrt, sub, sup, block, table, f, slot, put, quatSlots, vecSlots } from './mathml.js';
import { hamiltonTerms, hamiltonRows, comps } from './hamilton-terms.js';
import { sheetSlerp } from './sheet-slerp.js';
import { stretchOf } from './note8-stretch.js';
import { matrixEntries } from './matrix-entries.js';

const sameTolerance = 1e-12;

/**
 * The panel: a closed <details> with its title, whose body (most of the
 * panel's cost: 20–70 ms of building on a loaded 2-core machine) is made
 * the first time it is opened, so it adds nothing to the page's start.
 */
export function createSheetPanel(container, app) {
  const title = h('h2', { id: 'sheet-title' });
  const details = h('details', { class: 'sheet-panel', id: 'sheet-panel' }, h('summary', {}, title));
  container.append(details);
  container.hidden = false; // (hidden until the page is ready, like the rest of the app)
  let built = null;
  const body = () => (built ??= buildSheetBody(details, app));
  details.addEventListener('toggle', () => {
    if (details.open) body();
    app.repaint();
  });
  return {
    /** After q₁, q₂ or a setting changed: the title always, the body while open. */
    render() {
      setText(title, app.i18n.t('sheetTitle'));
      if (built !== null || details.open) body().render(); // (its buttons keep their names, in the language shown, while closed)
    },
    /** After t changed (while playing, at the page's text rate). Returns whether it rendered. */
    renderT: () => (details.open ? body().renderT() : false),
    /** Which quaternion the one-quaternion formulas use ('q1' or 'q2'). */
    use: (key) => body().use(key),
    /** The panel's vector v (the tour reads it). */
    vector: () => body().vector(),
    /** Opens the panel; returns the section `id`. */
    open(id) {
      details.open = true;
      return body().section(id);
    },
  };
}

/** The body: every section's formulas, built once, and their rendering. */
function buildSheetBody(details, app) {
  const { qk } = app;
  const texts = []; // [element, () => text]: rewritten on each render (language, numbers in prose)
  const say = (tag, key, params = () => ({}), attrs = {}) => {
    const el = h(tag, attrs);
    texts.push([el, () => app.i18n.t(key, params())]);
    return el;
  };
  const note = (key, params, role) => say('p', key, params, { class: 'note', 'data-role': role, hidden: true });
  const section = (id, titleKey, ...children) => h('section', { class: 'sheet-section', 'data-section': id }, say('h3', titleKey), ...children);
  const labels = []; // [element, key]: named even while the panel is closed (a control always has a name)
  const button = (id, key, onclick) => {
    const b = h('button', { type: 'button', id, onclick });
    labels.push([b, key]);
    return b;
  };

  // ---- which q the one-quaternion formulas use, and the vector v of §5 ----
  let which = 'q1';
  const whichSelect = h('select', { id: 'sheet-q' }, h('option', { value: 'q1' }, 'q₁'), h('option', { value: 'q2' }, 'q₂'));
  whichSelect.addEventListener('change', () => {
    which = whichSelect.value;
    app.repaint();
  });
  const v = [1, 2, 3]; // a generic vector: the tour asks for one that q₁ turns onto +y
  const vInputs = ['x', 'y', 'z'].map((c, i) => {
    const input = h('input', { type: 'text', inputmode: 'decimal', id: `sheet-v-${c}`, class: 'num', autocomplete: 'off', spellcheck: 'false', value: String(v[i]) });
    input.addEventListener('input', () => {
      const x = parseNumber(input.value);
      if (Number.isFinite(x)) {
        v[i] = x;
        app.repaint();
      }
    });
    input.addEventListener('focusout', () => {
      if (!Number.isFinite(parseNumber(input.value))) input.value = fieldText(v[i], 6);
    });
    return input;
  });
  const vLabels = ['x', 'y', 'z'].map((c) => h('span', {}, `v ${c}`));

  /** Sets q₁ or q₂ as an edit of the page (undoable), optionally with keep-normalized off in the same step. */
  const setQuat = (key, q, patch = {}) => {
    app.update({ ...patch, [key]: q });
    app.commit();
  };

  // ---- §1 notation ----
  const notationQ = quatSlots('notation-q');
  const qName = () => (which === 'q1' ? 'q₁' : 'q₂');
  const sNotation = section(
    'notation',
    'sheetNotationTitle',
    h('div', { class: 'sheet-math' }, block(...f('q = [ s , ( x , y , z ) ] = [ s , v ]'), mo('='), notationQ.node)),
    say('p', 'sheetNotationHint', () => ({ name: qName() }), { class: 'hint' }),
  );

  // ---- §3 operations ----
  const addQ = quatSlots('add');
  const dotS = slot('dot');
  const normS = slot('norm');
  const normArgs = comps.map((c) => slot(`norm-${c}`));
  const invQ = quatSlots('inverse');
  const invCheckQ = quatSlots('inverse-check');
  const unitQ = quatSlots('normalized');
  const identityQ = quatSlots('times-identity');
  const productInverseQ = quatSlots('product-inverse');
  const inversesProductQ = quatSlots('inverses-product');
  const productQ = quatSlots('product');
  const termSlots = {};
  const sumSlots = {};
  const termOps = {};
  const hamiltonTable = table(
    comps.flatMap((c) => {
      const symbolic = [];
      const numeric = [];
      termSlots[c] = [];
      termOps[c] = [];
      hamiltonRows[c].forEach(([i, j, sign], k) => {
        if (k > 0 || sign < 0) symbolic.push(mo(sign < 0 ? '−' : '+'));
        symbolic.push(row(sub(mi(i === 'w' ? 's' : i), mn('1')), sub(mi(j === 'w' ? 's' : j), mn('2'))));
        const op = mo(sign < 0 ? '−' : '+');
        if (k > 0 || sign < 0) numeric.push(op);
        const s = slot(`term-${c}-${k}`);
        termSlots[c].push(s);
        numeric.push(s);
      });
      sumSlots[c] = slot(`sum-${c}`);
      const name = c === 'w' ? 's' : c;
      return [
        [sub(row(mo('('), sub(mi('q'), mn('1')), sub(mi('q'), mn('2')), mo(')')), mi(name)), mo('='), row(...symbolic)],
        [row(), mo('='), row(...numeric, mo('='), sumSlots[c])],
      ];
    }),
  );
  const sOperations = section(
    'operations',
    'sheetOperationsTitle',
    h(
      'div',
      { class: 'sheet-math' },
      block(...f('q_1 + q_2 = [ s_1 + s_2 , v_1 + v_2 ] ='), addQ.node),
      block(...f('q_1 · q_2 = s_1 s_2 + v_1 · v_2 ='), dotS),
      block(
        ...f('‖ q ‖ ='),
        sqrt(...f('s^2 + x^2 + y^2 + z^2')),
        mo('='),
        sqrt(...normArgs.flatMap((s, i) => [i > 0 ? mo('+') : null, sup(row(mo('('), s, mo(')')), mn('2'))])),
        mo('='),
        normS,
      ),
      block(...f('q^−1 ='), sup(row(fence('('), frac(mn('1'), row(...f('‖ q ‖'))), fence(')')), mn('2')), ...f('[ s , − v ] ='), invQ.node),
      block(...f('q [ 1 , ( 0 , 0 , 0 ) ] ='), identityQ.node),
      block(...f('q^−1 q ='), invCheckQ.node),
      block(...f('( q_1 q_2 )^−1 ='), productInverseQ.node),
      block(...f('q_2^−1 q_1^−1 ='), inversesProductQ.node),
      block(...f('q / ‖ q ‖ ='), unitQ.node),
    ),
    say('p', 'sheetOperationsHint', () => ({ name: qName() }), { class: 'hint' }),
    say('h4', 'sheetHamiltonTitle'),
    h('div', { class: 'sheet-math' }, block(...f('[ s_1 , v_1 ] [ s_2 , v_2 ] = [ s_1 s_2 − v_1 · v_2 , s_1 v_2 + s_2 v_1 + v_1 × v_2 ]')), block(hamiltonTable), block(...f('q_1 q_2 ='), productQ.node)),
    say('p', 'sheetHamiltonHint', () => ({}), { class: 'hint' }),
  );

  // ---- §4 q and −q ----
  const angleOf = (rad) => toUnit(qk, rad, app.state.angleUnit);
  const rotOf = (angleSlot, axisSlots) => row(mi('Rot'), mo('['), angleSlot, mo(','), axisSlots.node, mo(']'));
  const flip = {
    theta: slot('flip-theta'),
    axis: vecSlots('flip-axis'),
    q: quatSlots('flip-q'),
    sheetTheta: slot('flip-sheet-theta'),
    sheetAxis: vecSlots('flip-sheet-axis'),
    sheetQ: quatSlots('flip-sheet-q'),
    negQ: quatSlots('flip-neg'),
    rightTheta: slot('flip-right-theta'),
    rightAxis: vecSlots('flip-right-axis'),
    rightQ: quatSlots('flip-right-q'),
  };
  const flipVerdict = h('span', { class: 'badge bad', 'data-role': 'flip-verdict' });
  const flipSame = h('span', { class: 'badge', 'data-role': 'flip-same' });
  const sFlip = section(
    'flip',
    'sheetFlipTitle',
    h(
      'div',
      { class: 'sheet-math' },
      block(mi('q'), mo('='), rotOf(flip.theta, flip.axis), mo('='), flip.q.node),
      say('p', 'sheetFlipSheetSays', () => ({}), { class: 'hint' }),
      block(mo('−'), mi('q'), mo('≠'), rotOf(flip.sheetTheta, flip.sheetAxis), mo('='), flip.sheetQ.node),
      h('p', {}, flipVerdict),
      say('p', 'sheetFlipRight', () => ({}), { class: 'hint' }),
      block(mo('−'), mi('q'), mo('='), flip.negQ.node),
      block(mo('='), rotOf(flip.rightTheta, flip.rightAxis), mo('='), flip.rightQ.node),
      h('p', {}, flipSame),
    ),
    say('p', 'sheetFlipWhy', () => ({}), { class: 'note wrong' }),
  );

  // ---- §5 rotation, v′ = q v q⁻¹, composition ----
  const rot = { theta: slot('rot-theta'), axis: vecSlots('rot-axis'), q: quatSlots('rot-q') };
  const vprime = quatSlots('vprime');
  const vfast = vecSlots('vfast');
  const comp = { twice: vecSlots('compose-twice'), once: vecSlots('compose-once'), other: vecSlots('compose-other') };
  const composeVerdict = h('span', { class: 'badge info', 'data-role': 'compose-verdict' });
  const vField = h('div', { class: 'sheet-v row3' }, ...vInputs.map((input, i) => h('label', { class: 'stack' }, vLabels[i], input)));
  const rotFastNote = note('sheetRotateNonUnit', () => ({}), 'rotate-non-unit');
  const sRotation = section(
    'rotation',
    'sheetRotationTitle',
    h(
      'div',
      { class: 'sheet-math' },
      block(
        rotOf(rot.theta, rot.axis),
        mo('='),
        row(fence('['), mi('cos'), row(fence('('), frac(mi('θ'), mn('2')), fence(')')), mo(','), mi('sin'), row(fence('('), frac(mi('θ'), mn('2')), fence(')')), rot.axis.node.cloneNode(true), fence(']')),
      ),
      block(mo('='), rot.q.node),
    ),
    say('p', 'sheetRotationHint', () => ({}), { class: 'hint' }),
    vField,
    h('div', { class: 'sheet-math' }, block(...f("v' = q v q^−1 ="), vprime.node), block(...f('M_q v ='), vfast.node)),
    say('p', 'sheetSandwichHint', () => ({ name: qName() }), { class: 'hint' }),
    rotFastNote,
    say('h4', 'sheetComposeTitle'),
    h(
      'div',
      { class: 'sheet-math' },
      block(...f('Rot_q_2 ( Rot_q_1 ( v ) ) ='), comp.twice.node),
      block(sub(mi('Rot'), row(...f('q_2 q_1'))), ...f('( v ) ='), comp.once.node),
      block(sub(mi('Rot'), row(...f('q_1 q_2'))), ...f('( v ) ='), comp.other.node),
      h('p', {}, composeVerdict),
    ),
    say('p', 'sheetComposeHint', () => ({}), { class: 'hint' }),
  );

  // ---- §6 M_q, entry by entry ----
  const entries = matrixEntries();
  const matrixSlots = [];
  const mq = m(
    'mtable',
    {},
    [0, 1, 2].map((r) => m('mtr', {}, [0, 1, 2].map((c) => m('mtd', {}, (matrixSlots[c * 3 + r] = slot(`mq-${r}${c}`)))))),
  );
  const symbolic = m('mtable', {}, [0, 1, 2].map((r) => m('mtr', {}, [0, 1, 2].map((c) => m('mtd', {}, row(...entries[c * 3 + r].symbolic()))))));
  const entrySlots = entries.map((e, i) => ({ factors: e.factorSlots(`entry-${i}`), value: slot(`entry-${i}-value`) }));
  const entryTable = table(
    entries.map((e, i) => [row(sub(mi('m'), mn(`${e.r + 1}${e.c + 1}`))), mo('='), row(...e.symbolic(), mo('='), ...entrySlots[i].factors.nodes, mo('='), entrySlots[i].value)]),
  );
  const entryDetails = h('details', { class: 'sheet-entries' }, say('summary', 'sheetMatrixEntries'), h('div', { class: 'sheet-math' }, block(entryTable)));
  const sMatrix = section(
    'matrix',
    'sheetMatrixTitle',
    h('div', { class: 'sheet-math' }, block(sub(mi('M'), mi('q')), mo('='), row(fence('['), symbolic, fence(']'))), block(mo('='), row(fence('['), mq, fence(']')))),
    say('p', 'sheetMatrixHint', () => ({ name: qName() }), { class: 'hint' }),
    entryDetails,
  );

  // ---- §7 slerp ----
  const sl = {
    dot: slot('slerp-dot'),
    theta: slot('slerp-theta'),
    t: [slot('slerp-t1'), slot('slerp-t2'), slot('slerp-t3'), slot('slerp-t4')],
    th: [slot('slerp-th1'), slot('slerp-th2'), slot('slerp-th3'), slot('slerp-th4')],
    a: slot('slerp-a'),
    b: slot('slerp-b'),
    combined: quatSlots('slerp-combined'),
    slerp: quatSlots('slerp-package'),
    error: slot('slerp-error'),
  };
  const sinOf = (...c) => row(mi('sin'), row(mo('('), ...c, mo(')')));
  let slerpNow = null;
  const sinNote = note('sheetSlerpSinZero', () => ({ sin: small(slerpNow.sinTheta), theta: fixed(slerpNow.theta, 10), slerp: qk.format(slerpNow.slerp, 'sheet', 4).replaceAll('-', '−') }), 'slerp-sin-zero');
  const smallNote = note(
    'sheetSlerpSinSmall',
    () => ({ sin: small(slerpNow.sinTheta), theta: small(slerpNow.theta), accurate: small(slerpNow.accurateTheta), error: small(slerpNow.error) }),
    'slerp-sin-small',
  );
  const nanNote = note('sheetSlerpNaN', () => ({ dot: String(slerpNow.dot), slerp: qk.format(slerpNow.slerp, 'sheet', 4).replaceAll('-', '−') }), 'slerp-nan');
  const longNote = note(
    'sheetSlerpLong',
    () => ({
      dot: fixed(slerpNow.dot, 4),
      two: fixed(angleOf(2 * slerpNow.theta), 2),
      short: fixed(angleOf(2 * Math.PI - 2 * slerpNow.theta), 2),
      unit: app.state.angleUnit === 'rad' ? ' rad' : '°',
      shortest: qk.format(slerpNow.shortest, 'sheet', 4).replaceAll('-', '−'),
    }),
    'slerp-long',
  );
  const sSlerp = section(
    'slerp',
    'sheetSlerpTitle',
    h(
      'div',
      { class: 'sheet-math' },
      block(...f('cos ( θ ) = q_1 · q_2 = s_1 s_2 + v_1 · v_2 ='), sl.dot, mo(','), mi('θ'), mo('='), sl.theta),
      block(...f('slerp ( q_1 , q_2 , t ) ='), frac(sinOf(...f('( 1 − t ) θ')), sinOf(mi('θ'))), ...f('q_1 +'), frac(sinOf(...f('t θ')), sinOf(mi('θ'))), ...f('q_2')),
      block(frac(sinOf(row(mo('('), mn('1'), mo('−'), sl.t[0], mo(')')), sl.th[0]), sinOf(sl.th[1])), mo('='), sl.a, mo(','), frac(sinOf(sl.t[1], mo('·'), sl.th[2]), sinOf(sl.th[3])), mo('='), sl.b),
      block(sl.a.cloneNode(), ...f('q_1 +'), sl.b.cloneNode(), ...f('q_2 ='), sl.combined.node),
      block(mi('slerp'), mo('('), ...f('q_1 , q_2 ,'), sl.t[2], mo(')'), mo('='), sl.slerp.node),
      block(...f('‖ a q_1 + b q_2 − slerp ‖ ='), sl.error),
    ),
    say('p', 'sheetSlerpHint', () => ({}), { class: 'hint' }),
    sinNote,
    smallNote,
    nanNote,
    longNote,
    h(
      'div',
      { class: 'button-row' },
      button('sheet-try-equal', 'sheetTryEqual', () => setQuat('q2', { ...app.state.q1 })),
      button('sheet-try-opposite', 'sheetTryOpposite', () => setQuat('q2', qk.negate(app.state.q1))),
      button('sheet-try-long', 'sheetTryLong', () => setQuat('q2', qk.negate(app.state.q2))),
    ),
  );
  // (the clones above show a and b again; they are filled with them)
  const aClone = sSlerp.querySelectorAll('[data-role="slerp-a"]')[1];
  const bClone = sSlerp.querySelectorAll('[data-role="slerp-b"]')[1];
  aClone.dataset.role = 'slerp-a-again';
  bClone.dataset.role = 'slerp-b-again';

  // ---- note 8 ----
  const n8 = { s: slot('note8-s'), norm: slot('note8-norm'), across: slot('note8-across'), along: slot('note8-along') };
  const n8Criterion = h('span', { class: 'badge', 'data-role': 'note8-criterion' });
  const n8Truth = h('span', { class: 'badge', 'data-role': 'note8-truth' });
  let note8Now = null;
  const n8Fooled = note('sheetNote8Fooled', () => ({ s: fixed(note8Now.s, 4), norm: fixed(note8Now.norm, 4), across: fixed(note8Now.across, 4) }), 'note8-fooled');
  const sNote8 = section(
    'note8',
    'sheetNote8Title',
    say('p', 'sheetNote8Says', () => ({}), { class: 'hint' }),
    h(
      'div',
      { class: 'sheet-math' },
      block(...f('s ='), n8.s, mo(','), ...f('‖ q ‖ ='), n8.norm),
      block(row(...f('‖ M_q u ‖ / ‖ u ‖ ='), n8.across), mi('\u2003'), row(...f('‖ M_q n ‖ / ‖ n ‖ ='), n8.along)),
    ),
    say('p', 'sheetNote8Measure', () => ({}), { class: 'hint' }),
    h('p', {}, n8Criterion, ' ', n8Truth),
    n8Fooled,
    say('p', 'sheetNote8Right', () => ({}), { class: 'note wrong' }),
    h(
      'div',
      { class: 'button-row' },
      button('sheet-try-note8', 'sheetTryNote8', () => setQuat(which, qk.fromWXYZ([0.9, 0.5, 0.5, 0.5]), app.state.keepNormalized ? { keepNormalized: false } : {})),
      button('sheet-fix-note8', 'sheetFixNote8', () => setQuat(which, qk.normalize(app.state[which]))),
    ),
  );

  // ---- the panel ----
  const whichLabel = h('span');
  labels.push([whichLabel, 'sheetWhich']);
  const body = h(
    'div',
    { class: 'sheet-body' },
    say('p', 'sheetIntro', () => ({}), { class: 'hint' }),
    h('label', { class: 'field-inline', for: 'sheet-q' }, whichLabel, whichSelect),
    sNotation,
    sOperations,
    sFlip,
    sRotation,
    sMatrix,
    sSlerp,
    sNote8,
  );
  details.append(body);

  // ---- rendering: the numbers, only when what they depend on changed ----
  let renderedFor = '';
  let renderedT = '';
  function renderQuats() {
    const { state } = app;
    const { q1, q2 } = state;
    const q = state[which];
    notationQ.set(q);
    // §3
    addQ.set(qk.add(q1, q2));
    put(dotS, qk.dot(q1, q2), { digits: 6 });
    comps.forEach((c, i) => put(normArgs[i], q[c]));
    put(normS, qk.norm(q), { digits: 6 });
    invQ.set(attempt(() => qk.inverse(q))); // (attempt: null, shown as NaN, where quatkit says undefined — ‖q‖² underflowing to 0)
    invCheckQ.set(attempt(() => qk.multiply(qk.inverse(q), q)), 6);
    unitQ.set(qk.normalize(q));
    identityQ.set(qk.multiply(q, qk.identity()));
    productInverseQ.set(attempt(() => qk.inverse(qk.multiply(q1, q2))));
    inversesProductQ.set(attempt(() => qk.multiply(qk.inverse(q2), qk.inverse(q1))));
    const ham = hamiltonTerms(qk, q1, q2);
    for (const c of comps) {
      ham.rows[c].terms.forEach((term, k) => put(termSlots[c][k], term.product, { paren: true }));
      put(sumSlots[c], ham.rows[c].sum);
    }
    productQ.set(ham.product);
    // §4: θ and n give back q sign included (the editor's description)
    const { axis: n, angle } = axisAngleOf(qk, q);
    const minusN = n.map((x) => -x);
    put(flip.theta, angleOf(angle), { digits: 2 });
    flip.axis.set(n);
    flip.q.set(qk.fromAxisAngle(n, angle));
    put(flip.sheetTheta, angleOf(-angle), { digits: 2, paren: false });
    flip.sheetAxis.set(minusN);
    const sheets = qk.fromAxisAngle(minusN, -angle);
    flip.sheetQ.set(sheets);
    const isQ = qk.approxEqual(sheets, qk.normalize(q), sameTolerance);
    setText(flipVerdict, app.i18n.t(isQ ? 'sheetFlipIsQ' : 'sheetFlipIsNotQ'));
    flipVerdict.dataset.isQ = String(isQ);
    const neg = qk.negate(q);
    flip.negQ.set(neg);
    put(flip.rightTheta, angleOf(2 * Math.PI - angle), { digits: 2 });
    flip.rightAxis.set(minusN);
    flip.rightQ.set(qk.fromAxisAngle(minusN, 2 * Math.PI - angle));
    const same = qk.sameRotation(q, neg, sameTolerance);
    setText(flipSame, app.i18n.t(same ? 'sheetFlipSameRotation' : 'sameRotationNo'));
    // §5
    put(rot.theta, angleOf(angle), { digits: 2 });
    rot.axis.set(n);
    rotAxisCloneSlots.forEach((el, i) => put(el, n[i]));
    rot.q.set(qk.fromAxisAngle(n, angle));
    const pure = qk.fromScalarVector(0, v);
    vprime.set(attempt(() => qk.multiply(qk.multiply(q, pure), qk.inverse(q))));
    const fast = qk.rotate(q, v);
    vfast.set([fast.x, fast.y, fast.z]);
    show(rotFastNote, !qk.isUnit(q, 1e-6));
    const asVec = (p) => [p.x, p.y, p.z];
    comp.twice.set(asVec(qk.rotateSandwich(q2, qk.rotateSandwich(q1, v))));
    comp.once.set(asVec(qk.rotateSandwich(qk.multiply(q2, q1), v)));
    comp.other.set(asVec(qk.rotateSandwich(qk.multiply(q1, q2), v)));
    const commute = qk.sameRotation(qk.multiply(q1, q2), qk.multiply(q2, q1), sameTolerance);
    setText(composeVerdict, app.i18n.t(commute ? 'sheetComposeSame' : 'sheetComposeDiffer'));
    composeVerdict.dataset.commute = String(commute);
    // §6
    const m3 = qk.toMat3(q);
    m3.forEach((x, i) => put(matrixSlots[i], x));
    entries.forEach((e, i) => {
      entrySlots[i].factors.set(q);
      put(entrySlots[i].value, m3[i]);
    });
    // note 8
    const st = stretchOf(qk, q);
    note8Now = { s: q.w, norm: qk.norm(q), across: st.across };
    put(n8.s, q.w);
    put(n8.norm, note8Now.norm);
    put(n8.across, st.across);
    put(n8.along, st.along);
    const criterionSaysFine = Math.abs(q.w) <= 1;
    const isometry = qk.isUnit(q, 1e-6);
    setText(n8Criterion, app.i18n.t(criterionSaysFine ? 'sheetNote8CriterionFine' : 'sheetNote8CriterionStretch'));
    n8Criterion.classList.toggle('bad', !criterionSaysFine);
    setText(n8Truth, app.i18n.t(isometry ? 'sheetNote8TruthFine' : 'sheetNote8TruthStretch', { across: fixed(st.across, 4) }));
    n8Truth.classList.toggle('bad', !isometry);
    show(n8Fooled, criterionSaysFine && !isometry);
  }
  // The bracket of §5's formula repeats the axis: its slots are a clone, filled here with the same numbers.
  const rotAxisClone = [...sRotation.querySelectorAll('[data-role="rot-axis"]')][1];
  rotAxisClone.dataset.role = 'rot-axis-again';
  const rotAxisCloneSlots = [...rotAxisClone.querySelectorAll('mn')];
  rotAxisCloneSlots.forEach((el, i) => (el.dataset.role = `rot-axis-again-${'xyz'[i]}`));

  function renderT() {
    const { q1, q2, t } = app.state;
    const r = sheetSlerp(qk, q1, q2, t);
    slerpNow = r;
    put(sl.dot, r.dot, { digits: 6 });
    put(sl.theta, r.theta, { digits: 6 });
    sl.t.forEach((el) => put(el, t, { digits: 3 }));
    sl.th.forEach((el) => put(el, r.theta, { digits: 4 }));
    put(sl.a, r.a);
    put(sl.b, r.b);
    put(aClone, r.a, { paren: true });
    put(bClone, r.b, { paren: true });
    sl.combined.set(r.combined);
    sl.slerp.set(r.slerp);
    put(sl.error, r.error, { text: Number.isNaN(r.error) ? 'NaN' : small(r.error) });
    show(nanNote, Number.isNaN(r.a) || Number.isNaN(r.b));
    const tiny = !(Number.isNaN(r.a) || Number.isNaN(r.b)) && Math.abs(r.sinTheta) < 1e-6;
    show(sinNote, tiny && r.theta > Math.PI / 2); // q₂ ≈ −q₁
    show(smallNote, tiny && r.theta <= Math.PI / 2); // q₂ ≈ q₁
    show(longNote, r.dot < 0);
  }

  function renderTexts() {
    for (const [el, text] of texts) if (!el.hidden) setText(el, text());
  }

  return {
    /** After q₁, q₂ or a setting changed (only while the panel is open). */
    render() {
      for (const [el, key] of labels) setText(el, app.i18n.t(key));
      if (!details.open) return;
      const { state } = app;
      const key = JSON.stringify([state.q1, state.q2, which, v, state.lang, state.angleUnit, state.keepNormalized]);
      if (key !== renderedFor) {
        renderedFor = key;
        renderQuats();
        const rt = this.renderT();
        if (!rt) renderTexts();
      }
    },
    /** After t changed (while playing, at the page's text rate). Returns whether it rendered. */
    renderT() {
      if (!details.open) return false;
      const { state } = app;
      const key = JSON.stringify([state.q1, state.q2, state.t, state.lang, state.angleUnit]);
      if (key === renderedT) return false;
      renderedT = key;
      renderT();
      renderTexts();
      return true;
    },
    use(key) {
      which = key;
      whichSelect.value = key;
      app.repaint();
    },
    vector: () => [...v],
    section: (id) => body.querySelector(`[data-section="${id}"]`),
  };
}
