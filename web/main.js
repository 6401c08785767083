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
import { createPictures } from './ui/pictures.js';
import { createSheetPanel } from './sheet/panel.js';
import { createPresetsMenu } from './ui/presets-menu.js';
import { createTour } from './ui/tour.js';
import { bindOrbit } from './ui/orbit.js';
import { fitCanvas } from './ui/canvas.js';
import { setText, setValue, setChecked, setAttr, setData, show } from './ui/dom.js';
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
import { createPlotCursor } from './render/plot-cursor.js';
import { defaultCamera } from './render/camera.js';
import { startLoop } from './render/loop.js';
import { createModes, loadModeApis, availableViews } from './modes/modes.js';
import { defaultKeys } from './model/keyframes.js';

const i18n = createI18n(preferredLanguage(navigator.languages));
i18n.apply();
const status = document.getElementById('status');

// The functions of the mode the link asks for (quatkit/motion or quatkit/rigid, web/modes/), loaded beside the main module.
const modeApisLoading = loadModeApis(new URLSearchParams(location.search).get('view'));
let qk;
try {
  qk = await createQuatkit();
} catch (error) {
  status.textContent = i18n.t('loadFailed', { message: error.message });
  status.classList.add('failed');
  throw error;
}

const eulerConventions = qk.eulerConventions; // the 24, in scipy's notation
const modeApis = await modeApisLoading;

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
  // The modes (web/modes/): 'single' (this page), 'keys' (keyframes), 'rigid' (rigid motion), and their own state.
  view: 'single',
  keys: defaultKeys(qk, (d) => radians(qk, d)),
  rigid: { p1: [0, 0, 0], p2: [-0.8, 1.8, 0.4], twist: 150, bend: 30 },
};

/** The one state object.  A quaternion the page cannot show (zero, or too large) is refused like any malformed value. */
const ignoredInUrl = [];
const state = fromQuery(qk, location.search, defaults, { eulerConventions, languages, views: availableViews(modeApis) }, ignoredInUrl, (q) => usable(qk, q));
for (const k of ['q1', 'q2']) if (state.keepNormalized && !qk.isUnit(state[k])) state[k] = qk.normalize(state[k]);
// The state lives in the query; a fragment is not understood either.
if (location.hash !== '') ignoredInUrl.push('#');
i18n.set(state.lang);

let dirty = true; // repaint needed
// The editors and the algebra panel show q₁, q₂ and the settings, not t or the camera:
// while only those move (playing, scrubbing, orbiting) they are not refilled.
const motionOnly = new Set(['t', 'direction', 'camera', 'playing', 'speed', 'zoom', 'vector']);
let panelsDirty = true;
// A control set by the user (play, speed, mode, …) shows its new state at the next frame, even while playing.
const followsMotion = new Set(['t', 'direction', 'camera']);
let controlsNow = false;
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
    if (Object.keys(patch).some((k) => !motionOnly.has(k))) panelsDirty = true;
    if (Object.keys(patch).some((k) => !followsMotion.has(k))) controlsNow = true;
    if (!state.playing || Object.keys(patch).some((k) => k !== 't')) scheduleUrl();
  },
  /** q₁ or q₂ edited (by `how`: an editor group, 'negate', …); the same bits change nothing. */
  setQuat(key, q, how = 'set') {
    if (sameQuat(state[key], q)) return;
    undoHistory.before(`${key}:${how}`);
    state[key] = q;
    editors[key]?.clearErrors();
    dirty = true;
    panelsDirty = true;
    scheduleUrl();
  },
  /** Repaint without a change of state (an editor's own messages changed). */
  repaint() {
    dirty = true;
    panelsDirty = true;
  },
  /** An edit was committed (Enter, a field left, a slider released): the next change is a new undo step. */
  commit() {
    undoHistory.settle();
    dirty = true;
    panelsDirty = true;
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
  panelsDirty = true;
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
// (the same arrays while nothing changed, so the view and the plot keep what
// they projected and drew from them)
let sampled = null;
const sampledFor = { q1: null, q2: null, shortest: null };
function paths() {
  if (!sameQuat(state.q1, sampledFor.q1) || !sameQuat(state.q2, sampledFor.q2) || sampledFor.shortest !== state.shortest) {
    sampled = samplePaths(qk, state.q1, state.q2, arcOf(state.shortest));
    // Angular speed in ° per unit t: the angle of step i (radians) times the steps per unit t.
    sampled.speeds = Object.fromEntries(methods.map((m) => [m, sampled[m].steps.map((v) => (v === null ? null : degrees(qk, v * sampled.n)))]));
    sampled.ghosts = [
      { m: qk.toMat3(state.q1), label: 'q₁' },
      { m: qk.toMat3(state.q2), label: 'q₂' },
    ];
    Object.assign(sampledFor, { q1: { ...state.q1 }, q2: { ...state.q2 }, shortest: state.shortest });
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
const benchLink = document.querySelector('a.bench-link');

status.hidden = true;
document.getElementById('app').hidden = false;

// A link that was not fully understood: say so, and put the state actually
// shown in the URL (so it is never left holding values the page refused).
const urlNote = document.getElementById('url-error');
urlNote.hidden = ignoredInUrl.length === 0;
// The URL spells the whole state shown from the first frame, so an edit that
// changes nothing leaves it exactly as it was.
if (location.search.slice(1) !== toQuery(qk, state)) history.replaceState(null, '', `?${toQuery(qk, state)}`);
/** The names the link held that were not used, as the note shows them: each cut to 24 characters, at most 6. */
const shortName = (name) => (name.length > 24 ? `${name.slice(0, 23)}…` : name);
const ignoredNames = [...new Set(ignoredInUrl)].slice(0, 6).map(shortName).join(', ') + (new Set(ignoredInUrl).size > 6 ? ', …' : '');

editors.q1 = createEditor(document.getElementById('editor-q1'), app, 'q1');
editors.q2 = createEditor(document.getElementById('editor-q2'), app, 'q2');
const animation = createAnimationControls(app);
const algebra = createAlgebra(document.getElementById('algebra'), app);
const copy = createCopy(document.getElementById('copy'), app);
const sheet = createSheetPanel(document.getElementById('sheet'), app);
const presetsMenu = createPresetsMenu(document.getElementById('presets'), app);
const tour = createTour(app, sheet, { opener: document.querySelector('.top-controls') });
i18n.apply(); // the editors' labels came from a template

const currentCard = document.getElementById('current');
const currentTitle = document.createElement('h2');
const currentAt = document.createElement('p');
currentAt.className = 'hint';
const currentUndefined = document.createElement('p');
currentUndefined.className = 'note';
currentUndefined.hidden = true;
currentCard.append(currentTitle, currentAt, currentUndefined);
const currentReadout = createReadout(currentCard, { id: 'current-readout' });

const viewCanvas = document.getElementById('view');
const plotCanvas = document.getElementById('plot');
const viewSize = fitCanvas(viewCanvas, () => (dirty = true));
// The plot's t cursor: an element over the canvas, placed from the canvas's offset in its card.
const plotCursor = createPlotCursor(Object.assign(document.createElement('div'), { className: 'plot-cursor' }));
plotCursor.element.setAttribute('aria-hidden', 'true');
plotCanvas.after(plotCursor.element);
const plotOffset = { left: 0, top: 0 };
const plotSize = fitCanvas(plotCanvas, () => {
  Object.assign(plotOffset, { left: plotCanvas.offsetLeft, top: plotCanvas.offsetTop });
  dirty = true;
});
Object.assign(plotOffset, { left: plotCanvas.offsetLeft, top: plotCanvas.offsetTop });
const viewCtx = viewCanvas.getContext('2d', { alpha: false }); // opaque: nothing to blend behind it
const plotCtx = plotCanvas.getContext('2d', { alpha: false });
// The pictures' pointers first: a drag on v's handle or in arcball mode is theirs, the rest orbits.
const pictures = createPictures(app, { view: viewCanvas, space: document.getElementById('qspace'), currentOf, paths });
bindOrbit(viewCanvas, app);
const modes = createModes(app, { viewCanvas, plotCanvas, viewCtx, plotCtx, viewSize, plotSize, plotCursor: plotCursor.element, plotOffset }, modeApis);
// The skip link focuses the view itself (and leaves the URL alone: it holds the state, not a fragment).
document.querySelector('.skip-link').addEventListener('click', (e) => {
  e.preventDefault();
  viewCanvas.focus();
  viewCanvas.scrollIntoView({ block: 'nearest' });
});
document.addEventListener('keydown', (e) => {
  // Space on the view toggles play, as on a video.
  if (e.key === ' ' && e.target === viewCanvas) {
    e.preventDefault();
    app.update({ playing: !state.playing });
  }
});

/** The speeds of the paths shown, the same object while they stay the same (the plot caches its drawing on it). */
let plotInput = { sampled: null, shown: '', speeds: null };
function plotSpeeds(sampledPaths, shown) {
  const key = shown.join();
  if (plotInput.sampled !== sampledPaths || plotInput.shown !== key) {
    plotInput = { sampled: sampledPaths, shown: key, speeds: Object.fromEntries(shown.map((m) => [m, sampledPaths.speeds[m]])) };
  }
  return plotInput.speeds;
}

const subjectKeys = { slerp: 'subjectSlerp', nlerp: 'subjectNlerp', lerp: 'subjectLerp', q1: 'subjectQ1', q2: 'subjectQ2' };

// When the t-dependent text and the t controls were last refreshed, and how often they are while playing (ms).
let lastText = -Infinity;
let lastControls = -Infinity;
let copyPending = false; // the copy panel follows the readout a frame later
const textInterval = 250;
const controlsInterval = 100;

/** The card of the quaternion in the view: its title, t, and its readout (or why it is undefined). */
function renderCurrent(subjectQ) {
  setText(currentTitle, i18n.t('currentTitle', { subject: i18n.t(subjectKeys[state.subject]) }));
  setText(currentAt, methods.includes(state.subject) ? i18n.t('atT', { t: fixed(state.t, 3) }) : '');
  show(currentUndefined, subjectQ === null);
  show(currentReadout.root, subjectQ !== null);
  if (subjectQ === null) setText(currentUndefined, i18n.t(state.subject === 'lerp' ? 'lerpUndefined' : 'undefinedHere', { method: state.subject }));
  else {
    currentReadout.render(app.measure(subjectQ), {
      i18n,
      text: qk.format(subjectQ, 'sheet', 6),
      show4x4: state.show4x4,
      kind: state.subject === 'lerp' ? 'lerp' : 'quat',
    });
  }
}

function paint() {
  if (!dirty) return;
  const started = performance.now();
  dirty = false;
  const force = forceInputs;
  forceInputs = false;

  if (!urlNote.hidden) setText(urlNote, i18n.t('urlIgnored', { names: ignoredNames }));
  setChecked(keep, state.keepNormalized);
  setChecked(mat4, state.show4x4);
  setValue(lang, state.lang, true);
  setAttr(benchLink, 'href', state.lang === 'en' ? './bench.html' : `./bench.html?lang=${state.lang}`);
  setValue(euler, state.eulerSeq, true);
  setValue(angleUnit, state.angleUnit, true);
  setValue(matrixLayout, state.matrixLayout, true);
  if (undoButton.disabled === undoHistory.canUndo) undoButton.disabled = !undoHistory.canUndo;
  if (redoButton.disabled === undoHistory.canRedo) redoButton.disabled = !undoHistory.canRedo;
  renderEulerNames();
  if (panelsDirty || force) {
    panelsDirty = false;
    editors.q1.render(force);
    editors.q2.render(force);
    algebra.render();
    sheet.render();
    presetsMenu.render();
    tour.render();
    // (text above the plot may have changed height: the t cursor follows the canvas)
    Object.assign(plotOffset, { left: plotCanvas.offsetLeft, top: plotCanvas.offsetTop });
  }
  const subjectQ = subjectQuat();
  const now = performance.now();
  const textDue = !state.playing || force || now - lastText >= textInterval;

  // The canvases first, then the text (below): the canvas resolves its
  // labels' font against the page's style, which the text's writes would
  // leave dirty (a forced style recalc in the middle of the frame, measured
  // at 10 Hz with bench/web/trace.mjs).
  if (state.view !== 'single') plotCursor.stop(); // a mode places the plot's cursor itself
  if (!modes.paint({ force, textDue })) paintCanvases(subjectQ); // (else the keyframe or rigid-motion mode drew them)

  // While playing, what follows t in the page's text is not refreshed every
  // frame: the t slider and field ten times a second, the readout of the
  // quaternion in the view (with the sheet's t-dependent numbers and the
  // tour's state) and the copy panel four times — numbers changing at 60 Hz
  // cannot be read, and each refresh costs a layout and a paint of the page
  // (measured: about 10 ms of the main thread for the readouts; the view, and
  // the plot's cursor, move every frame).  Paused, every frame is exact.
  // DOM writes only through ui/dom.js's setText / setValue / setChecked /
  // setAttr / setData, which write only what differs.
  // While playing, at most one of the three refreshes runs in a frame (each
  // costs a layout and a paint of its card): a control the user just set,
  // else the current readout when due, the copy panel the frame after it,
  // the t controls in the other frames.
  if (!state.playing || force) {
    lastControls = lastText = now;
    copyPending = false;
    animation.render(force);
    renderText(subjectQ);
    copy.render();
  } else if (controlsNow) {
    lastControls = now; // a control the user set: first
    animation.render(force);
  } else if (textDue) {
    lastText = now;
    renderText(subjectQ);
    copyPending = true;
  } else if (copyPending) {
    copyPending = false;
    copy.render();
  } else if (now - lastControls >= controlsInterval) {
    lastControls = now;
    animation.render(force);
  }
  controlsNow = false;
  countFrame(started);
}

/** The text that follows t: the current readout, the sheet's t-dependent numbers (slerp's coefficients), the tour's state. */
function renderText(subjectQ) {
  renderCurrent(subjectQ);
  sheet.renderT();
  tour.render();
}

/** The single-rotation page's canvases: the 3-D view with its pictures, and the speed plot. */
function paintCanvases(subjectQ) {
  const sampledPaths = paths();
  const shown = methods.filter((m) => state.paths[m]);
  const overlay = pictures.prepare(subjectQ, viewSize);
  drawScene(viewCtx, {
    ...viewSize,
    camera: overlay.camera,
    labels: overlay.labels,
    t: state.t,
    subject: { m: subjectQ && qk.toMat3(subjectQ) },
    ghosts: sampledPaths.ghosts,
    paths: shown.map((method) => {
      const q = currentOf(method);
      return { method, mats: sampledPaths[method].mats, current: q && qk.toMat3(q) };
    }),
  });
  pictures.paint(viewCtx, viewSize);
  const scale = drawPlot(plotCtx, {
    ...plotSize,
    t: state.t,
    n: sampledPaths.n,
    speeds: plotSpeeds(sampledPaths, shown),
    reference: sampledPaths.speeds.slerp.reduce((m, v) => Math.max(m, v ?? 0), 0),
    lerpNorms: state.paths.lerp ? sampledPaths.lerp.norms : null,
    labels: { speed: i18n.t('plotSpeed'), norm: i18n.t('plotNorm'), peak: i18n.t('plotPeak') },
    motion: state,
  }, plotCursor, plotOffset);
  // The scale drawn, for the tests and anyone inspecting the page (° per unit t; CSS pixels).
  const box = scale.box;
  const plotData = `${scale.top} ${scale.step} ${box.left} ${box.top} ${box.right} ${box.bottom}`;
  setData(plotCanvas, 'scale', plotData);
  setData(plotCanvas, 'peaks', scale.peaks.map((p) => `${p.method}:${p.v}`).join(' ')); // curves clipped at the top, and their peak
  setAttr(plotCanvas, 'aria-label', `${i18n.t('plotAria')} ${i18n.t('plotScale', { top: scale.top, step: scale.step })}`);
}

/** For anyone measuring (the browser tests do): frames painted, last paint's cost. */
function countFrame(started) {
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
