// The rigid-motion mode: two poses — rotations q₁, q₂ from the page's two
// editors, translations t₁, t₂ typed here — and the motion between them by
// ScLERP and by slerp + lerp done separately, side by side in the 3-D view with
// the screw axis; the plot canvas holds the skinning demo (a two-bone cylinder,
// linear blending against dual quaternions, its twist and bend set here).
// Every value comes from quatkit (model/rigid-motion.js, model/skinning-demo.js).
import { h, setText } from '../ui/dom.js';
import { fieldText, fixed, parseNumber, displayMinus } from '../ui/numbers.js';
import { showError } from '../ui/errors.js';
import { degrees, radians } from '../ui/angles.js';
import { posesOf, posesAt, screwOf, placed, samplePoses, lerp3, distance3 } from '../model/rigid-motion.js';
import { restMesh, skin, ringRadius, rings, around, radius as restRadius } from '../model/skinning-demo.js';
import { draw as drawRigid, boxCorners, bodyAxes, tip } from '../render/rigid-scene.js';
import { draw as drawSkinning } from '../render/skinning.js';

const axes = ['x', 'y', 'z'];
const asArray = (v) => (Array.isArray(v) ? v : [v.x, v.y, v.z]);

export function createRigidMode(app, canvases, api) {
  const { qk, i18n } = app;
  const rigidOf = () => app.state.rigid;

  // ---- the panel: translations, and the skinning demo's twist and bend ----
  const title = h('h2', { id: 'rigid-title' });
  const fields = {};
  const errors = {};
  const legends = {};
  const poseGroups = ['p1', 'p2'].map((p) => {
    legends[p] = h('legend');
    errors[p] = h('p', { class: 'error', id: `rigid-${p}-error`, role: 'alert', hidden: true });
    fields[p] = axes.map((c) => h('input', { type: 'text', inputmode: 'decimal', id: `rigid-${p}-${c}`, class: 'num', autocomplete: 'off', spellcheck: 'false' }));
    const row = h('div', { class: 'row3' }, ...axes.map((c, i) => h('label', { class: 'stack' }, h('span', {}, c), fields[p][i])));
    return h('fieldset', { class: 'translation' }, legends[p], row, errors[p]);
  });
  const sliders = {};
  const skinRows = ['twist', 'bend'].map((name) => {
    const label = h('label', { for: `rigid-${name}` });
    const range = h('input', { type: 'range', id: `rigid-${name}-range`, min: '-180', max: '180', step: '1' });
    const num = h('input', { type: 'text', inputmode: 'decimal', id: `rigid-${name}`, class: 'num', autocomplete: 'off', spellcheck: 'false' });
    sliders[name] = { label, range, num };
    return h('div', { class: 'angle-row' }, label, range, num);
  });
  const skinLegend = h('legend');
  const skinError = h('p', { class: 'error', id: 'rigid-skin-error', role: 'alert', hidden: true });
  const panel = h(
    'div',
    { class: 'card rigid-card', id: 'rigid-panel', role: 'group', 'aria-labelledby': 'rigid-title', hidden: true },
    title,
    ...poseGroups,
    h('fieldset', { class: 'skinning' }, skinLegend, ...skinRows, skinError),
  );
  document.getElementById('editor-q1').before(panel);

  // ---- the values at t (side column) ----
  const atTitle = h('h2', { id: 'rigid-at-title' });
  const list = h('dl', { class: 'rigid-values', id: 'rigid-values' });
  const valuesCard = h('div', { class: 'card rigid-values-card', id: 'rigid-values-card', hidden: true }, atTitle, list);
  document.querySelector('section.side').prepend(valuesCard);
  const entry = (id) => {
    const dt = h('dt');
    const dd = h('dd', { id });
    list.append(dt, dd);
    return { dt, dd };
  };
  const out = {
    sclerp: entry('rigid-sclerp'),
    separate: entry('rigid-separate'),
    gap: entry('rigid-gap'),
    screw: entry('rigid-screw'),
    radii: entry('rigid-radii'),
  };

  const plotTitle = h('h2', { class: 'mode-plot-title' });
  const plotHint = h('p', { class: 'hint mode-plot-hint' });
  const viewHint = h('p', { class: 'hint mode-view-hint' });
  canvases.viewCanvas.closest('.card').append(viewHint);
  const plotCard = canvases.plotCanvas.closest('.card');
  plotCard.prepend(plotTitle);
  plotCard.append(plotHint);

  // ---- editing ----
  const invalid = { p1: false, p2: false, skin: false };
  for (const p of ['p1', 'p2']) {
    for (const [i, input] of fields[p].entries()) {
      input.addEventListener('input', () => {
        const v = parseNumber(input.value);
        invalid[p] = !(Number.isFinite(v) && Math.abs(v) <= 10);
        showErrors();
        if (invalid[p]) return;
        const next = [...rigidOf()[p]];
        next[i] = v;
        app.update({ rigid: { ...rigidOf(), [p]: next } });
      });
      input.addEventListener('change', () => app.commit());
      input.addEventListener('blur', () => {
        invalid[p] = false;
        showErrors();
        writeFields(true);
      });
    }
  }
  for (const [name, s] of Object.entries(sliders)) {
    const set = (v) => app.update({ rigid: { ...rigidOf(), [name]: v } });
    s.range.addEventListener('input', () => set(s.range.valueAsNumber));
    s.range.addEventListener('change', () => app.commit());
    s.num.addEventListener('input', () => {
      const v = parseNumber(s.num.value);
      invalid.skin = !(Number.isFinite(v) && Math.abs(v) <= 180);
      showErrors();
      if (!invalid.skin) set(v);
    });
    s.num.addEventListener('change', () => app.commit());
    s.num.addEventListener('blur', () => {
      invalid.skin = false;
      showErrors();
      writeFields(true);
    });
  }
  function showErrors() {
    for (const p of ['p1', 'p2']) showError(errors[p], invalid[p] ? i18n.t('translationRange') : null, fields[p]);
    showError(skinError, invalid.skin ? i18n.t('skinAngleRange') : null, [sliders.twist.num, sliders.bend.num]);
  }
  function writeFields(force) {
    const r = rigidOf();
    const put = (input, text) => {
      if ((force || document.activeElement !== input) && input.value !== text) input.value = text;
    };
    for (const p of ['p1', 'p2']) fields[p].forEach((input, i) => put(input, fieldText(r[p][i], 4)));
    for (const [name, s] of Object.entries(sliders)) {
      put(s.num, fieldText(r[name], 3));
      if (document.activeElement !== s.range && s.range.value !== String(r[name])) s.range.value = String(r[name]);
    }
  }

  // ---- the package's values, computed again only when what they depend on changes ----
  let poseCache = { key: '', value: null };
  function motion() {
    const { state } = app;
    const key = JSON.stringify([state.q1, state.q2, state.rigid.p1, state.rigid.p2]);
    if (poseCache.key !== key) {
      const { a, b } = posesOf(api, state);
      const screw = screwOf(qk, api, a, b);
      const paths = samplePoses(qk, api, a, b, tip);
      // The view frames both poses: centred between them, wide enough for the boxes around them.
      const center = lerp3(qk, state.rigid.p1, state.rigid.p2, 0.5);
      const extent = Math.max(0.6, distance3(qk, state.rigid.p1, state.rigid.p2) / 2) + 0.7;
      const ghosts = [
        { corners: placed(api, a, boxCorners), label: '1' },
        { corners: placed(api, b, boxCorners), label: '2' },
      ];
      // The screw axis drawn across the scene: its nearest point to the origin ± 2.5 extents along l.
      const along = (s) => screw.point.map((x, i) => x + s * 4 * extent * screw.direction[i]);
      poseCache = { key, value: { a, b, screw, paths, ghosts, center, zoom: 1 / extent, axis: screw.angle > 0 ? [along(-1), along(1)] : null } };
    }
    return poseCache.value;
  }
  const mesh = restMesh();
  let skinCache = { key: '', value: null };
  function skinned() {
    const r = rigidOf();
    const key = `${r.twist} ${r.bend}`;
    if (skinCache.key !== key) {
      const s = skin(qk, api, mesh, radians(qk, r.twist), radians(qk, r.bend));
      skinCache = { key, value: { ...s, radii: { linear: ringRadius(qk, s.linear), dualQuat: ringRadius(qk, s.dualQuat) } } };
    }
    return skinCache.value;
  }

  let plotKey = null;
  let textKey = '';
  let panelKey = '';
  /** The panel's texts and fields (also while the mode is off: every control keeps its name). */
  function renderPanel(force) {
    const pk = `${JSON.stringify(rigidOf())} ${i18n.lang}`;
    if (pk !== panelKey || force) {
      panelKey = pk;
      setText(title, i18n.t('rigidTitle'));
      setText(legends.p1, i18n.t('translationLegend', { sub: '₁', n: 1 }));
      setText(legends.p2, i18n.t('translationLegend', { sub: '₂', n: 2 }));
      for (const p of ['p1', 'p2']) fields[p].forEach((input, i) => input.setAttribute('aria-label', i18n.t('translationAria', { n: p === 'p1' ? '1' : '2', c: axes[i] })));
      setText(skinLegend, i18n.t('skinLegend'));
      for (const [name, s] of Object.entries(sliders)) {
        setText(s.label, i18n.t(name === 'twist' ? 'skinTwist' : 'skinBend'));
        s.num.setAttribute('aria-label', i18n.t(name === 'twist' ? 'skinTwist' : 'skinBend'));
        s.range.setAttribute('aria-label', i18n.t(name === 'twist' ? 'skinTwist' : 'skinBend'));
      }
      writeFields(force);
      showErrors();
    }
  }

  const poseText = (p) => `${displayMinus(qk.format(p.rotation, 'sheet', 4))}, t = (${asArray(p.translation).map((v) => fixed(v, 3)).join(', ')})`;

  return {
    panels: [panel, valuesCard, plotTitle, plotHint, viewHint],
    enter: () => ({}),
    /** The texts in the page's language (called while the mode is off too). */
    translate: () => renderPanel(true),
    forgetPlot() {
      plotKey = null;
    },
    paint({ force, textDue }) {
      const { state } = app;
      const lang = i18n.lang;
      renderPanel(force);
      setText(document.getElementById('q1-title'), i18n.t('poseRotationTitle', { n: '1' }));
      setText(document.getElementById('q2-title'), i18n.t('poseRotationTitle', { n: '2' }));
      const m = motion();
      const at = posesAt(qk, api, m.a, m.b, state.t);
      const screwLine = m.axis ? { from: m.axis[0], to: m.axis[1], label: i18n.t('screwAxis') } : null;
      const panelOf = (method, pose) => ({
        title: i18n.t(method === 'sclerp' ? 'methodSclerp' : 'methodSeparate'),
        color: method === 'sclerp' ? '#a3e635' : '#f59e0b',
        ghosts: m.ghosts,
        path: m.paths[method],
        box: placed(api, pose, boxCorners),
        axes: placed(api, pose, bodyAxes),
      });
      drawRigid(canvases.viewCtx, {
        ...canvases.viewSize,
        camera: state.camera,
        t: state.t,
        zoom: m.zoom,
        center: m.center,
        screw: screwLine,
        panels: [panelOf('sclerp', at.sclerp), panelOf('separate', at.separate)],
      });

      const s = skinned();
      const size = canvases.plotSize;
      const key = [s, size.width, size.height, size.dpr, lang];
      if (!plotKey || key.some((x, i) => x !== plotKey[i])) {
        plotKey = key;
        const caption = (r) => i18n.t('skinCaption', { r: fixed(r, 3), percent: Math.round((100 * r) / restRadius) });
        drawSkinning(canvases.plotCtx, {
          ...size,
          rings,
          around,
          bones: s.bones,
          panels: [
            { title: i18n.t('skinLinear'), method: 'linear', vertices: s.linear, caption: caption(s.radii.linear) },
            { title: i18n.t('skinDualQuat'), method: 'dualQuat', vertices: s.dualQuat, caption: caption(s.radii.dualQuat) },
          ],
        });
        canvases.plotCanvas.setAttribute('aria-label', i18n.t('skinAria', { linear: fixed(s.radii.linear, 3), dualQuat: fixed(s.radii.dualQuat, 3) }));
      }
      canvases.plotCursor.style.height = '0px'; // no t cursor on the skinning demo

      if (textDue || force) {
        const tk = `${state.t} ${poseCache.key} ${skinCache.key} ${lang}`;
        if (tk !== textKey) {
          textKey = tk;
          setText(atTitle, i18n.t('rigidAtTitle', { t: fixed(state.t, 3) }));
          setText(plotTitle, i18n.t('skinTitle'));
          setText(viewHint, i18n.t('rigidViewHint'));
          setText(plotHint, i18n.t('skinHint'));
          setText(out.sclerp.dt, i18n.t('methodSclerp'));
          setText(out.separate.dt, i18n.t('methodSeparate'));
          setText(out.gap.dt, i18n.t('rigidGap'));
          setText(out.screw.dt, i18n.t('screwTitle'));
          setText(out.radii.dt, i18n.t('skinRadii', { rest: fixed(restRadius, 3) }));
          for (const method of ['sclerp', 'separate']) {
            setText(out[method].dd, poseText(at[method]));
            out[method].dd.dataset.pose = JSON.stringify([...qk.toArray(at[method].rotation), ...asArray(at[method].translation)]);
          }
          const gap = distance3(qk, asArray(at.sclerp.translation), asArray(at.separate.translation));
          setText(out.gap.dd, fixed(gap, 4));
          out.gap.dd.dataset.value = String(gap);
          const sc = m.screw;
          setText(
            out.screw.dd,
            sc.angle > 0
              ? i18n.t('screwText', {
                  angle: fixed(degrees(qk, sc.angle), 2),
                  l: sc.direction.map((v) => fixed(v, 3)).join(', '),
                  p: sc.point.map((v) => fixed(v, 3)).join(', '),
                  d: fixed(sc.displacement, 3),
                  pitch: sc.pitch === null ? '∞' : fixed(sc.pitch, 3),
                })
              : i18n.t('screwTranslation', { d: fixed(sc.displacement, 3) }),
          );
          out.screw.dd.dataset.screw = JSON.stringify({ angle: sc.angle, direction: sc.direction, point: sc.point, displacement: sc.displacement });
          setText(out.radii.dd, i18n.t('skinRadiiText', { linear: fixed(s.radii.linear, 3), dualQuat: fixed(s.radii.dualQuat, 3), rest: fixed(restRadius, 3) }));
          out.radii.dd.dataset.radii = JSON.stringify(s.radii);
        }
      }
      return true;
    },
  };
}
