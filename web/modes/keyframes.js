// The keyframe mode: 3–6 timed keys on a timeline, the q₁ editor editing the
// selected one, and piecewise slerp, squad and the C² spline compared — their
// paths in the 3-D view, |ω| and |α| over time on the plot canvas, their values
// at the current time in a table.  The page's t ∈ [0, 1] (its slider, field
// and playback) runs over the track's time [t₀, t_N].  Every value comes from
// quatkit (model/keyframe-motion.js); this file moves values and draws.
import { h, setText } from '../ui/dom.js';
import { fieldText, fixed, parseNumber, displayMinus } from '../ui/numbers.js';
import { showError } from '../ui/errors.js';
import { degrees } from '../ui/angles.js';
import { sameQuat } from '../ui/editor.js';
import { trackTime, pageT, segmentOf, withTime, withKeyAdded, withKeyRemoved, maxKeys, minKeys } from '../model/keyframes.js';
import { motionMethods, sampleMotion, motionAt } from '../model/keyframe-motion.js';
import { draw as drawScene } from '../render/scene.js';
import { draw as drawMotionPlot } from '../render/motion-plot.js';

const subscripts = '₀₁₂₃₄₅₆₇₈₉';
export const keyName = (i) => `k${String(i + 1).replace(/\d/g, (d) => subscripts[d])}`;
const methodLabel = { slerp: 'methodSlerp', squad: 'methodSquad', spline: 'methodSpline' };

export function createKeyframesMode(app, canvases, api) {
  const { qk, i18n } = app;
  const keysOf = () => app.state.keys;

  // ---- the keys panel (above the editor) ----
  const title = h('h2', { id: 'keys-title' });
  const track = h('div', { class: 'timeline-track' });
  const cursor = h('div', { class: 'timeline-cursor', 'aria-hidden': 'true' });
  const timeline = h('div', { class: 'timeline', id: 'timeline' }, track, cursor);
  const add = h('button', { type: 'button', id: 'key-add' });
  const remove = h('button', { type: 'button', id: 'key-remove' });
  const timeLabel = h('span');
  const timeField = h('input', { type: 'text', inputmode: 'decimal', id: 'key-time', class: 'num', autocomplete: 'off', spellcheck: 'false' });
  const timeError = h('p', { class: 'error', id: 'key-time-error', role: 'alert', hidden: true });
  const hint = h('p', { class: 'hint' });
  const panel = h(
    'div',
    { class: 'card keys-card', id: 'keys-panel', role: 'group', 'aria-labelledby': 'keys-title', hidden: true },
    title,
    timeline,
    h('div', { class: 'keys-row' }, h('label', { class: 'field-inline', for: 'key-time' }, timeLabel), timeField, h('div', { class: 'button-row' }, add, remove)),
    timeError,
    hint,
  );
  document.getElementById('editor-q1').before(panel);

  // ---- the values at the current time (side column) ----
  const atTitle = h('h2', { id: 'keys-at-title' });
  const atHint = h('p', { class: 'hint' });
  const head = h('tr', {}, ...[0, 1, 2, 3].map(() => h('th', { scope: 'col' })));
  const rows = Object.fromEntries(
    motionMethods.map((m) => {
      const cells = { name: h('th', { scope: 'row', class: `method ${m}` }), q: h('td', { class: 'q' }), speed: h('td', { class: 'num' }), accel: h('td', { class: 'num' }) };
      return [m, { tr: h('tr', { dataset: { method: m } }, cells.name, cells.q, cells.speed, cells.accel), ...cells }];
    }),
  );
  const table = h('table', { class: 'motion-table', id: 'keys-values' }, h('thead', {}, head), h('tbody', {}, ...motionMethods.map((m) => rows[m].tr)));
  const valuesCard = h('div', { class: 'card keys-values-card', id: 'keys-values-card', hidden: true }, atTitle, table, atHint);
  document.querySelector('section.side').prepend(valuesCard);

  // ---- the plot card's own heading ----
  const plotTitle = h('h2', { class: 'mode-plot-title' });
  const plotHint = h('p', { class: 'hint mode-plot-hint' });
  const viewHint = h('p', { class: 'hint mode-view-hint' });
  canvases.viewCanvas.closest('.card').append(viewHint);
  const plotCard = canvases.plotCanvas.closest('.card');
  plotCard.prepend(plotTitle);
  plotCard.append(plotHint);

  // ---- selecting, adding, removing keys; their times ----
  const select = (i) => {
    const keys = keysOf();
    app.update({ keys: { ...keys, sel: i }, q1: keys.rots[i] });
    app.commit();
  };
  let keyButtons = [];
  function buildButtons() {
    const n = keysOf().times.length;
    if (keyButtons.length === n) return;
    keyButtons = Array.from({ length: n }, (_, i) => {
      const b = h('button', { type: 'button', class: 'timeline-key', dataset: { key: String(i) } }, keyName(i));
      b.addEventListener('click', (e) => {
        e.stopPropagation();
        select(i);
      });
      return b;
    });
    track.replaceChildren(...keyButtons);
  }
  const valueAt = (time) => {
    const { times, rots } = sampled().track;
    return api.sampleTrack(times, rots, time);
  };
  add.addEventListener('click', () => {
    const next = withKeyAdded(keysOf(), valueAt);
    if (next) app.update({ keys: next, q1: next.rots[next.sel] });
    app.commit();
  });
  remove.addEventListener('click', () => {
    const next = withKeyRemoved(keysOf());
    if (next) app.update({ keys: next, q1: next.rots[next.sel] });
    app.commit();
  });
  let timeInvalid = null; // 'nan' | 'order' | null
  timeField.addEventListener('input', () => {
    const v = parseNumber(timeField.value);
    const next = Number.isFinite(v) ? withTime(keysOf(), v) : null;
    timeInvalid = next ? null : Number.isFinite(v) ? 'order' : 'nan';
    showTimeError();
    if (next) app.update({ keys: next });
  });
  timeField.addEventListener('change', () => app.commit());
  timeField.addEventListener('blur', () => {
    timeInvalid = null;
    showTimeError();
    writeTime(true);
  });
  function showTimeError() {
    const keys = keysOf();
    const i = keys.sel;
    const message =
      timeInvalid === 'nan'
        ? i18n.t('notANumber')
        : timeInvalid === 'order'
          ? i18n.t('keyTimeOrder', { before: i > 0 ? fieldText(keys.times[i - 1]) : '−∞', after: i + 1 < keys.times.length ? fieldText(keys.times[i + 1]) : '∞' })
          : null;
    showError(timeError, message, [timeField]);
  }
  function writeTime(force) {
    if (!force && document.activeElement === timeField) return;
    const text = fieldText(keysOf().times[keysOf().sel], 4);
    if (timeField.value !== text) timeField.value = text;
  }
  // Scrubbing: a press (and drag) on the timeline, off the keys, moves t there.
  const scrub = (e) => {
    const r = track.getBoundingClientRect();
    app.update({ t: Math.min(1, Math.max(0, (e.clientX - r.left) / r.width)) });
  };
  timeline.addEventListener('pointerdown', (e) => {
    if (e.target.closest('.timeline-key')) return;
    timeline.setPointerCapture(e.pointerId);
    scrub(e);
  });
  timeline.addEventListener('pointermove', (e) => {
    if (timeline.hasPointerCapture(e.pointerId)) scrub(e);
  });
  timeline.addEventListener('pointerup', () => app.commit());

  // ---- the package's values, sampled again only when the keys change ----
  let cache = { keys: null, value: null };
  function sampled() {
    const keys = keysOf();
    if (cache.keys !== keys) {
      const value = sampleMotion(qk, api, keys);
      // The selected key as a wireframe (all of them would hide the paths; the paths meet at every key).
      value.ghosts = [{ m: qk.toMat3(keys.rots[keys.sel]), label: keyName(keys.sel) }];
      // The plot in degrees: °/s and °/s².
      value.plotRates = Object.fromEntries(
        motionMethods.map((m) => {
          const r = value.rates[m];
          return [m, { t: r.t, speeds: r.speeds.map((v) => degrees(qk, v)), accels: r.accels.map((v) => degrees(qk, v)) }];
        }),
      );
      cache = { keys, value };
    }
    return cache.value;
  }

  /** The panel's keys and texts (also while the mode is off: every control keeps its name). Returns what they were made from. */
  function renderPanel(force) {
    const k = keysOf();
    const keysKey = `${JSON.stringify(k)} ${i18n.lang}`;
    if (keysKey !== shownKeysKey || force) {
      shownKeysKey = keysKey;
      buildButtons();
      const span = k.times.at(-1) - k.times[0];
      keyButtons.forEach((b, i) => {
        b.style.left = `${(100 * (k.times[i] - k.times[0])) / span}%`;
        b.setAttribute('aria-pressed', String(i === k.sel));
        b.setAttribute('aria-label', i18n.t('keyAria', { k: i + 1, time: fieldText(k.times[i]) }));
      });
      setText(title, i18n.t('keysTitle'));
      setText(timeLabel, i18n.t('keyTimeLabel', { k: keyName(k.sel) }));
      setText(add, i18n.t('keyAdd'));
      setText(remove, i18n.t('keyRemove'));
      add.disabled = k.times.length >= maxKeys;
      remove.disabled = k.times.length <= minKeys;
      setText(hint, i18n.t('keysHint', { min: minKeys, max: maxKeys }));
      writeTime(force);
      showTimeError();
    }
    return keysKey;
  }

  const editorTitle = document.getElementById('q1-title');
  let plotKey = null;
  let lastTextKey = '';
  let shownKeysKey = '';

  return {
    panels: [panel, valuesCard, plotTitle, plotHint, viewHint],
    /** Called when the mode is entered: the editor shows the selected key. */
    enter() {
      const keys = keysOf();
      return { q1: keys.rots[keys.sel] };
    },
    /** The texts in the page's language (called while the mode is off too). */
    translate: () => renderPanel(true),
    /** The plot canvas was drawn by another mode: repaint it next time. */
    forgetPlot() {
      plotKey = null;
    },
    paint({ force, textDue }) {
      const { state } = app;
      const keys = keysOf();
      // The editor edits the selected key: an edit of q₁ is written back into the track.
      if (!sameQuat(state.q1, keys.rots[keys.sel])) {
        const rots = [...keys.rots];
        rots[keys.sel] = state.q1;
        state.keys = { ...keys, rots };
      }
      const k = state.keys;
      const lang = i18n.lang;
      const keysKey = renderPanel(force);
      // (the editor's own render writes its title back: this one follows it every frame, a no-op when unchanged)
      setText(editorTitle, i18n.t('keyEditorTitle', { k: keyName(k.sel), time: fieldText(k.times[k.sel]) }));
      const s = sampled();
      const time = trackTime(k, state.t);
      const segment = segmentOf(k, time);
      const now = motionAt(qk, api, s.track, time, segment);
      cursor.style.left = `${100 * pageT(k, time)}%`;

      drawScene(canvases.viewCtx, {
        ...canvases.viewSize,
        camera: state.camera,
        t: state.t,
        subject: { m: qk.toMat3(now.spline.q) },
        ghosts: s.ghosts,
        paths: motionMethods.map((m) => ({ method: m, label: i18n.t(methodLabel[m]), mats: s.paths[m], current: qk.toMat3(now[m].q) })),
      });

      const size = canvases.plotSize;
      const labels = { speed: i18n.t('plotAngularSpeed'), accel: i18n.t('plotAngularAccel'), impulse: i18n.t('plotImpulse') };
      const key = [s, size.width, size.height, size.dpr, lang];
      if (!plotKey || key.some((x, i) => x !== plotKey[i])) {
        plotKey = key;
        const scale = drawMotionPlot(canvases.plotCtx, { ...size, keyTimes: s.keyTimes, rates: s.plotRates, labels });
        const { speed: sb, accel: ab } = scale.box;
        canvases.plotCanvas.dataset.motionScale = `${scale.speed.top} ${scale.accel.top} ${sb.left} ${sb.top} ${sb.right} ${sb.bottom} ${ab.top} ${ab.bottom}`;
        canvases.plotCanvas.setAttribute('aria-label', i18n.t('plotMotionAria', { speed: scale.speed.top, accel: scale.accel.top }));
        canvases.motionBox = scale.box;
      }
      // The plot's cursor at the current time, over both panels.
      const b = canvases.motionBox;
      const x = canvases.plotOffset.left + b.speed.left + (b.speed.right - b.speed.left) * state.t;
      const transform = `translate(${x.toFixed(1)}px, ${canvases.plotOffset.top + b.speed.top}px)`;
      if (canvases.plotCursor.style.transform !== transform) canvases.plotCursor.style.transform = transform;
      const hgt = `${b.accel.bottom - b.speed.top}px`;
      if (canvases.plotCursor.style.height !== hgt) canvases.plotCursor.style.height = hgt;

      if (textDue || force) {
        const textKey = `${time} ${keysKey}`;
        if (textKey !== lastTextKey) {
          lastTextKey = textKey;
          setText(atTitle, i18n.t('keysAtTitle', { time: fixed(time, 3), segment: `${keyName(segment)}–${keyName(segment + 1)}` }));
          setText(plotTitle, i18n.t('plotMotionTitle'));
          setText(viewHint, i18n.t('keysViewHint'));
          setText(plotHint, i18n.t('plotMotionHint'));
          setText(atHint, i18n.t('keysAtHint'));
          [i18n.t('method'), 'q(t)', '|ω| (°/s)', '|α| (°/s²)'].forEach((t, i) => setText(head.children[i], t));
          for (const m of motionMethods) {
            const r = rows[m];
            const v = now[m];
            setText(r.name, i18n.t(methodLabel[m]));
            setText(r.q, displayMinus(qk.format(v.q, 'sheet', 6)));
            r.q.dataset.q = JSON.stringify(qk.toArray(v.q));
            const speed = degrees(qk, v.speed);
            const accel = degrees(qk, v.accel);
            setText(r.speed, fixed(speed, 3));
            setText(r.accel, fixed(accel, 3));
            r.speed.dataset.value = String(speed);
            r.accel.dataset.value = String(accel);
          }
        }
      }
      return true;
    },
  };
}
