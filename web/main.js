// The playground's entry: owns the one state object, loads quatkit the way
// an npm user does, and ties the ui/ modules (inputs) to the render/
// modules (canvases).  Every number on the page comes from quatkit; this
// file only moves values between the state, the package and the views.
import { createQuatkit } from 'quatkit';
import { createI18n, languages, preferredLanguage } from './ui/i18n.js';
import { createEditor, sameQuat } from './ui/editor.js';
import { createReadout } from './ui/readout.js';
import { createAnimationControls } from './ui/animation.js';
import { createAlgebra } from './ui/algebra.js';
import { createCopy } from './ui/copy.js';
import { bindOrbit } from './ui/orbit.js';
import { fitCanvas } from './ui/canvas.js';
import { setText } from './ui/dom.js';
import { fixed } from './ui/numbers.js';
import { degrees, radians } from './ui/angles.js';
import { measure, usable } from './model/measure.js';
import { methods, arcOf, interpolate, samplePaths, attempt } from './model/interpolate.js';
import { advance } from './model/timeline.js';
import { toQuery, fromQuery } from './model/url-state.js';
import { createHistory } from './model/history.js';
import { libraryCalls } from './model/euler-names.js';
import { transpose } from './model/matrix-layout.js';
import { draw as drawScene } from './render/scene.js';
import { draw as drawPlot } from './render/plot.js';
import { defaultCamera } from './render/camera.js';
import { startLoop } from './render/loop.js';

const i18n = createI18n(preferredLanguage(navigator.languages));
i18n.apply();
const status = document.getElementById('status');

let qk;
try {
  qk = await createQuatkit();
} catch (error) {
  status.textContent = i18n.t('loadFailed', { message: error.message });
  status.classList.add('failed');
  throw error;
}

const eulerConventions = qk.eulerConventions; // the 24, in scipy's notation

/** The defaults: a 30° turn about x and a 150° turn about (−1, 2, 1), far enough apart for slerp and nlerp to differ visibly. */
const defaults = {
  q1: qk.fromAxisAngle([1, 0, 0], radians(qk, 30)),
  q2: qk.fromAxisAngle([-1, 2, 1], radians(qk, 150)),
  keepNormalized: true,
  show4x4: false,
  eulerSeq: 'ZYX',
  notation: 'sheet',
  t: 0.35,
  playing: false,
  direction: 1,
  speed: 1,
  mode: 'pingpong',
  shortest: true,
  paths: { slerp: true, nlerp: true, lerp: true },
  subject: 'slerp',
  camera: { ...defaultCamera },
  lang: i18n.lang,
  copySource: 'current',
  order: 'wxyz', // component order of text and arrays
  angleUnit: 'deg',
  matrixLayout: 'column', // or 'row': matrices shown (and copied) for row vectors, transposed
};

/** The one state object.  A quaternion the page cannot show (zero, or too large) is refused like any malformed value. */
const ignoredInUrl = [];
const state = fromQuery(qk, location.search, defaults, { eulerConventions, languages }, ignoredInUrl, (q) => usable(qk, q));
for (const k of ['q1', 'q2']) if (state.keepNormalized && !qk.isUnit(state[k])) state[k] = qk.normalize(state[k]);
// The state lives in the query; a fragment is not understood either.
if (location.hash !== '') ignoredInUrl.push('#');
i18n.set(state.lang);

let dirty = true; // repaint needed
let forceInputs = true; // rewrite every field, the focused one included (undo, redo, keep-normalized)
let urlTimer = null;

// Undo / redo over every state change but the animation's own (playing, its direction, t while playing).
const notRecorded = new Set(['playing', 'direction']);
const snapshot = () => structuredClone(Object.fromEntries(Object.entries(state).filter(([k]) => !notRecorded.has(k))));
const undoHistory = createHistory(snapshot);
const differs = (a, b) => JSON.stringify(a) !== JSON.stringify(b);

const editors = {};
const app = {
  qk,
  i18n,
  state,
  createReadout,
  /** What the readouts show of q, its matrices in the chosen layout (row vectors: transposed). */
  measure: (q) => {
    const m = measure(qk, q);
    return state.matrixLayout === 'row' ? { ...m, m3: transpose(m.m3, 3), m4: transpose(m.m4, 4) } : m;
  },
  usable: (q) => usable(qk, q),
  /** Merges `patch` into the state and schedules a repaint (and a URL update). */
  update(patch) {
    const changed = Object.keys(patch).filter((k) => differs(state[k], patch[k]));
    if (changed.length === 0) return; // nothing changes: no repaint, no URL, no undo step
    const recorded = changed.filter((k) => !notRecorded.has(k) && !(k === 't' && state.playing));
    if (recorded.length > 0) undoHistory.before(recorded.join());
    Object.assign(state, patch);
    if ('lang' in patch) {
      i18n.set(state.lang);
      i18n.apply();
    }
    if ('keepNormalized' in patch && state.keepNormalized) {
      for (const k of ['q1', 'q2']) {
        try {
          state[k] = qk.normalize(state[k]);
        } catch {
          /* the zero quaternion stays; its editor says why */
        }
      }
      forceInputs = true;
    }
    dirty = true;
    if (!state.playing || Object.keys(patch).some((k) => k !== 't')) scheduleUrl();
  },
  /** q₁ or q₂ edited (by `how`: an editor group, 'negate', …); the same bits change nothing. */
  setQuat(key, q, how = 'set') {
    if (sameQuat(state[key], q)) return;
    undoHistory.before(`${key}:${how}`);
    state[key] = q;
    editors[key]?.clearErrors();
    dirty = true;
    scheduleUrl();
  },
  /** Repaint without a change of state (an editor's own messages changed). */
  repaint() {
    dirty = true;
  },
  /** An edit was committed (Enter, a field left, a slider released): the next change is a new undo step. */
  commit() {
    undoHistory.settle();
    dirty = true;
  },
  /** 'q1', 'q2' or 'current' (the quaternion the view shows). */
  quatOf(name) {
    return name === 'current' ? subjectQuat() : state[name];
  },
};

/** Goes back to (or forward to) a recorded state; every field is rewritten from it. */
function restore(snap) {
  if (snap === null) return;
  const langChanged = snap.lang !== state.lang;
  Object.assign(state, snap);
  if (langChanged) {
    i18n.set(state.lang);
    i18n.apply();
  }
  forceInputs = true;
  dirty = true;
  scheduleUrl();
}
const undo = () => restore(undoHistory.undo());
const redo = () => restore(undoHistory.redo());
document.addEventListener(
  'keydown',
  (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
    const k = e.key.toLowerCase();
    if (k === 'z' && !e.shiftKey) undo();
    else if ((k === 'z' && e.shiftKey) || k === 'y') redo();
    else return;
    e.preventDefault(); // the page's history, not the field's own
  },
  true,
);

function scheduleUrl() {
  urlNote.hidden = true; // the URL is the page's own again
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => {
    const query = toQuery(qk, state);
    if (location.search.slice(1) !== query) history.replaceState(null, '', `?${query}`);
  }, 150);
}

// ---- the interpolation, cached while q₁, q₂ and the arc stay the same ----
let sampled = null;
let sampledKey = '';
function paths() {
  const key = JSON.stringify([state.q1, state.q2, state.shortest]);
  if (key !== sampledKey) {
    sampled = samplePaths(qk, state.q1, state.q2, arcOf(state.shortest));
    sampledKey = key;
  }
  return sampled;
}
/** q(t) by a method, or null where it is undefined (lerp/nlerp through 0). */
const currentOf = (method) => attempt(() => interpolate(qk, method, state.q1, state.q2, state.t, arcOf(state.shortest)));
const subjectQuat = () => (methods.includes(state.subject) ? currentOf(state.subject) : state[state.subject]);

// ---- the page ----
const euler = document.getElementById('euler-seq');
for (const seq of eulerConventions) euler.append(new Option(seq, seq));
euler.addEventListener('change', () => app.update({ eulerSeq: euler.value }));
const keep = document.getElementById('keep-normalized');
keep.addEventListener('change', () => app.update({ keepNormalized: keep.checked }));
const mat4 = document.getElementById('show-mat4');
mat4.addEventListener('change', () => app.update({ show4x4: mat4.checked }));
const lang = document.getElementById('lang');
lang.addEventListener('change', () => app.update({ lang: lang.value }));
const angleUnit = document.getElementById('angle-unit');
angleUnit.addEventListener('change', () => app.update({ angleUnit: angleUnit.value }));
const matrixLayout = document.getElementById('matrix-layout');
matrixLayout.addEventListener('change', () => app.update({ matrixLayout: matrixLayout.value }));
const undoButton = document.getElementById('undo');
const redoButton = document.getElementById('redo');
undoButton.addEventListener('click', undo);
redoButton.addEventListener('click', redo);
const eulerNames = document.getElementById('euler-names-list');
let eulerNamesKey = '';
/** Other libraries' names for the chosen sequence (model/euler-names.js), angles a₁ a₂ a₃ in the sequence's order. */
function renderEulerNames() {
  const key = `${state.eulerSeq} ${state.lang}`;
  if (key === eulerNamesKey) return;
  eulerNamesKey = key;
  const calls = libraryCalls(state.eulerSeq, ['a₁', 'a₂', 'a₃']);
  eulerNames.replaceChildren(
    ...(calls.length === 0
      ? [Object.assign(document.createElement('li'), { textContent: i18n.t('noLibraryName', { seq: state.eulerSeq }) })]
      : calls.map((c) => {
          const li = document.createElement('li');
          const code = document.createElement('code');
          code.textContent = c.code;
          const unit = i18n.t(c.unit === 'rad' ? 'unitNameRad' : 'unitNameDeg');
          li.append(`${c.library} (${unit}): `, code, c.leftHanded ? ` ${i18n.t('leftHanded')}` : '');
          return li;
        })),
  );
}

status.hidden = true;
document.getElementById('app').hidden = false;

// A link that was not fully understood: say so, and put the state actually
// shown in the URL (so it is never left holding values the page refused).
const urlNote = document.getElementById('url-error');
if (ignoredInUrl.length > 0) urlNote.hidden = false;
// The URL spells the whole state from the start, so an edit that changes
// nothing leaves it exactly as it was.
if (location.search.slice(1) !== toQuery(qk, state)) history.replaceState(null, '', `?${toQuery(qk, state)}`);

editors.q1 = createEditor(document.getElementById('editor-q1'), app, 'q1');
editors.q2 = createEditor(document.getElementById('editor-q2'), app, 'q2');
const animation = createAnimationControls(app);
const algebra = createAlgebra(document.getElementById('algebra'), app);
const copy = createCopy(document.getElementById('copy'), app);
i18n.apply(); // the editors' labels came from a template

const currentCard = document.getElementById('current');
const currentTitle = document.createElement('h2');
const currentAt = document.createElement('p');
currentAt.className = 'hint';
const currentUndefined = document.createElement('p');
currentUndefined.className = 'error';
currentUndefined.hidden = true;
currentCard.append(currentTitle, currentAt, currentUndefined);
const currentReadout = createReadout(currentCard, { id: 'current-readout' });

const viewCanvas = document.getElementById('view');
const plotCanvas = document.getElementById('plot');
const viewSize = fitCanvas(viewCanvas, () => (dirty = true));
const plotSize = fitCanvas(plotCanvas, () => (dirty = true));
const viewCtx = viewCanvas.getContext('2d');
const plotCtx = plotCanvas.getContext('2d');
bindOrbit(viewCanvas, app);
document.addEventListener('keydown', (e) => {
  // Space on the view toggles play, as on a video.
  if (e.key === ' ' && e.target === viewCanvas) {
    e.preventDefault();
    app.update({ playing: !state.playing });
  }
});

const subjectKeys = { slerp: 'subjectSlerp', nlerp: 'subjectNlerp', lerp: 'subjectLerp', q1: 'subjectQ1', q2: 'subjectQ2' };

function paint() {
  if (!dirty) return;
  const started = performance.now();
  dirty = false;
  const force = forceInputs;
  forceInputs = false;

  if (!urlNote.hidden) setText(urlNote, i18n.t('urlIgnored', { names: ignoredInUrl.join(', ') }));
  keep.checked = state.keepNormalized;
  mat4.checked = state.show4x4;
  lang.value = state.lang;
  euler.value = state.eulerSeq;
  if (angleUnit.value !== state.angleUnit) angleUnit.value = state.angleUnit;
  if (matrixLayout.value !== state.matrixLayout) matrixLayout.value = state.matrixLayout;
  if (undoButton.disabled === undoHistory.canUndo) undoButton.disabled = !undoHistory.canUndo;
  if (redoButton.disabled === undoHistory.canRedo) redoButton.disabled = !undoHistory.canRedo;
  renderEulerNames();
  editors.q1.render(force);
  editors.q2.render(force);
  animation.render(force);
  algebra.render();
  copy.render();

  const subjectQ = subjectQuat();
  setText(currentTitle, i18n.t('currentTitle', { subject: i18n.t(subjectKeys[state.subject]) }));
  setText(currentAt, methods.includes(state.subject) ? i18n.t('atT', { t: fixed(state.t, 3) }) : '');
  currentUndefined.hidden = subjectQ !== null;
  currentReadout.root.hidden = subjectQ === null;
  if (subjectQ === null) setText(currentUndefined, i18n.t('undefinedHere', { method: state.subject }));
  else {
    currentReadout.render(app.measure(subjectQ), {
      i18n,
      text: qk.format(subjectQ, 'sheet', 6),
      show4x4: state.show4x4,
      kind: state.subject === 'lerp' ? 'lerp' : 'quat',
    });
  }

  const sampledPaths = paths();
  const shown = methods.filter((m) => state.paths[m]);
  drawScene(viewCtx, {
    ...viewSize,
    camera: state.camera,
    t: state.t,
    subject: { m: subjectQ && qk.toMat3(subjectQ) },
    ghosts: [
      { m: qk.toMat3(state.q1), label: 'q₁' },
      { m: qk.toMat3(state.q2), label: 'q₂' },
    ],
    paths: shown.map((method) => {
      const q = currentOf(method);
      return { method, mats: sampledPaths[method].mats, current: q && qk.toMat3(q) };
    }),
  });
  drawPlot(plotCtx, {
    ...plotSize,
    t: state.t,
    n: sampledPaths.n,
    steps: Object.fromEntries(shown.map((m) => [m, sampledPaths[m].steps])),
    lerpNorms: state.paths.lerp ? sampledPaths.lerp.norms : null,
    total: sampledPaths.total,
    totalText: `${fixed(degrees(qk, sampledPaths.total), 1)}°`,
    labels: { speed: i18n.t('plotSpeed'), norm: i18n.t('plotNorm') },
  });
  // For anyone measuring (the browser tests do): frames painted, last paint's cost.
  document.body.dataset.frame = String(Number(document.body.dataset.frame ?? 0) + 1);
  document.body.dataset.paintMs = (performance.now() - started).toFixed(2);
}

startLoop({
  step(dt) {
    if (!state.playing || dt === 0) return;
    const next = advance({ t: state.t, direction: state.direction }, dt, state.speed, state.mode);
    state.t = next.t;
    state.direction = next.direction;
    dirty = true;
  },
  paint,
});

paint();
document.body.dataset.readyMs = performance.now().toFixed(0); // since navigation start
document.body.dataset.ready = 'true';
