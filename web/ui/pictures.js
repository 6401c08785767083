// The pictures that teach the sheet (issue 14): the controls of the
// "Pictures" card, the overlay of the 3-D view (render/pictures.js), the
// quaternion-space view (render/quaternion-space.js), the arcball drag
// (model/arcball.js), the vector handle, wheel and pinch zoom, and the
// gimbal rings while an Euler field is being edited (model/gimbal.js).
// Every rotation, product and interpolated value comes from quatkit; this
// file moves them into the drawings and the text.
import { makeCamera, transform } from '../render/camera.js';
import { drawOverlay } from '../render/pictures.js';
import { draw as drawSpace, spaceCamera } from '../render/quaternion-space.js';
import { pointOnSphere } from '../render/unproject.js';
import { ballPoint, dragged } from '../model/arcball.js';
import { gimbalRings, nearLock } from '../model/gimbal.js';
import { methods } from '../model/interpolate.js';
import { fitCanvas } from './canvas.js';
import { setText, show } from './dom.js';
import { fixed, parseNumber } from './numbers.js';

const vec = (v) => [v.x, v.y, v.z];
const clampZoom = (z) => Math.max(0.35, Math.min(3, z));
const samples = 24; // points of an arc, a cone, a ring
const boxCorners = [];
for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) boxCorners.push([sx * 0.5, sy * 0.3, sz * 0.13]);
const reachOf = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.64, 0.48, 0.6], ...boxCorners]; // what the object draws: body axes, p, the box

export function createPictures(app, { view, space, currentOf, paths }) {
  const { qk, state, i18n } = app;
  state.pictures ??= { axis: true, vector: true, compose: false };
  state.vector ??= [0.9, 0.1, 0.45];
  state.zoom ??= 1;
  state.dragMode ??= 'orbit';

  const el = (id) => document.getElementById(id);
  const toggles = { axis: el('show-axis'), vector: el('show-vector'), compose: el('show-compose') };
  for (const [k, input] of Object.entries(toggles)) input.addEventListener('change', () => app.update({ pictures: { ...state.pictures, [k]: input.checked } }));
  const vectorFields = ['x', 'y', 'z'].map((c) => el(`vector-${c}`));
  vectorFields.forEach((input, i) =>
    input.addEventListener('input', () => {
      const v = parseNumber(input.value);
      if (!Number.isFinite(v) || Math.abs(v) > 10) return;
      const next = [...state.vector];
      next[i] = v;
      app.update({ vector: next });
    }),
  );
  const dragMode = el('drag-mode');
  // Turning q₁ or q₂ by hand shows that quaternion as the object, so the object follows the drag.
  const chooseDrag = (mode) => app.update(mode === 'orbit' ? { dragMode: 'orbit' } : { dragMode: mode, subject: mode });
  dragMode.addEventListener('change', () => chooseDrag(dragMode.value));
  // The same choice on the view itself, where a drag starts (buttons: Tab and Enter reach them).
  const switches = [...document.querySelectorAll('.drag-switch button')];
  for (const b of switches) b.addEventListener('click', () => chooseDrag(b.dataset.drag));
  const switchBox = { key: '', box: null }; // the switch's box in the canvas, a place no label goes
  const imageText = el('vector-image');
  // The gimbal's note sits under the Euler fields being typed in (q₁'s or q₂'s), where the eye is.
  const gimbalNotes = Object.fromEntries(
    ['q1', 'q2'].map((k) => {
      const note = Object.assign(document.createElement('p'), { className: 'note gimbal-note', id: `${k}-gimbal-rings`, hidden: true });
      note.setAttribute('role', 'status');
      document.querySelector(`#editor-${k} fieldset.euler`).append(note);
      return [k, note];
    }),
  );
  const stretchNote = el('stretch-note');
  const tooltip = el('qspace-tip');

  // ---- the gimbal: shown from the first keystroke in an Euler field of q₁ or q₂ until the focus leaves
  // those fields (merely tabbing through them changes nothing drawn) ----
  let gimbalOf = null; // 'q1' | 'q2' | null
  const eulerOwner = (target) => (target instanceof Element && target.closest('fieldset.euler') ? target.closest('[id^="editor-q"]')?.id.slice(7) ?? null : null);
  document.addEventListener('input', (e) => {
    const k = eulerOwner(e.target);
    if (k !== gimbalOf) {
      gimbalOf = k;
      app.repaint();
    }
  });
  document.addEventListener('focusout', (e) => {
    if (gimbalOf !== null && eulerOwner(e.relatedTarget) === null) {
      gimbalOf = null;
      app.repaint();
    }
  });

  // ---- the camera the view draws with: the user's zoom times the auto-fit of a stretched object ----
  let frame = { cam: null, ball: null, fit: 1 };
  const fitOf = (q) => {
    if (!q || qk.isUnit(q)) return 1;
    const m = qk.toMat3(q);
    const extent = Math.max(...reachOf.map((c) => Math.hypot(...transform(m, c))));
    return Math.min(1, 1.3 / extent);
  };

  // ---- pointers on the view: the vector's handle, the arcball, a pinch; the rest orbits (ui/orbit.js) ----
  const pointers = new Map();
  let drag = null;
  const local = (e) => {
    const r = view.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  view.addEventListener('pointerdown', (e) => {
    pointers.set(e.pointerId, local(e));
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      drag = { kind: 'pinch', span: Math.hypot(a[0] - b[0], a[1] - b[1]), zoom: state.zoom };
      e.stopImmediatePropagation();
      return;
    }
    const [x, y] = local(e);
    const { cam, ball } = frame;
    if (!cam) return;
    if (state.pictures.vector) {
      const tip = cam.project(state.vector);
      if (Math.hypot(tip.x - x, tip.y - y) <= 12) {
        drag = { kind: 'vector', radius: Math.hypot(...state.vector) };
        view.setPointerCapture(e.pointerId);
        e.stopImmediatePropagation();
        return;
      }
    }
    if (state.dragMode !== 'orbit' && !e.shiftKey) {
      drag = { kind: 'arcball', key: state.dragMode, start: state[state.dragMode], from: ballPoint(x, y, ball, cam.basis), ball, basis: cam.basis };
      view.setPointerCapture(e.pointerId);
      view.classList.add('dragging');
      e.stopImmediatePropagation();
    }
  });
  view.addEventListener('pointermove', (e) => {
    if (pointers.has(e.pointerId)) pointers.set(e.pointerId, local(e));
    if (!drag) return;
    e.stopImmediatePropagation();
    const [x, y] = local(e);
    if (drag.kind === 'pinch') {
      if (pointers.size < 2) return;
      const [a, b] = [...pointers.values()];
      app.update({ zoom: clampZoom((drag.zoom * Math.hypot(a[0] - b[0], a[1] - b[1])) / Math.max(1, drag.span)) });
    } else if (drag.kind === 'vector') {
      const p = pointOnSphere(frame.cam, x, y, drag.radius);
      app.update({ vector: p.map((v) => Number(v.toFixed(4))) });
    } else {
      let q = dragged(qk, drag.start, drag.from, ballPoint(x, y, drag.ball, drag.basis));
      if (state.keepNormalized && !qk.isUnit(q)) q = qk.normalize(q);
      app.setQuat(drag.key, q, 'arcball');
    }
  });
  const end = (e) => {
    pointers.delete(e.pointerId);
    if (!drag) return;
    if (drag.kind === 'arcball') app.commit(); // one drag, one undo step
    if (drag.kind !== 'pinch' || pointers.size < 2) drag = null;
    view.classList.remove('dragging');
  };
  view.addEventListener('pointerup', end);
  view.addEventListener('pointercancel', end);
  view.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      app.update({ zoom: clampZoom(state.zoom * Math.exp(-e.deltaY * 0.0015)) });
    },
    { passive: false },
  );
  view.addEventListener('keydown', (e) => {
    const zooms = { '+': 1.15, '=': 1.15, '-': 1 / 1.15 };
    if (e.ctrlKey || e.metaKey || !(e.key in zooms)) return;
    e.preventDefault();
    app.update({ zoom: clampZoom(state.zoom * zooms[e.key]) });
  });

  // ---- what the overlay shows, recomputed by quatkit when its inputs change ----
  let cache = { key: '', overlay: null };
  function overlayOf(q) {
    const key = q ? [q.w, q.x, q.y, q.z, ...state.vector, JSON.stringify(state.pictures), gimbalOf, gimbalOf && JSON.stringify(state[gimbalOf]), state.eulerSeq, state.q1.w, state.q1.x, state.q1.y, state.q1.z, state.q2.w, state.q2.x, state.q2.y, state.q2.z, state.lang].join() : 'none';
    if (key === cache.key) return cache.overlay;
    const o = { axis: null, vector: null, compose: null, normalized: null, gimbal: null, image: null };
    if (q && state.pictures.axis) {
      const aa = qk.toAxisAngle(q);
      const n = vec(aa.axis);
      // a unit vector ⟂ n: the vector part of n times the world axis least along n (quatkit's product), normalized
      const e = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].reduce((best, a) => (Math.abs(a[0] * n[0] + a[1] * n[1] + a[2] * n[2]) < Math.abs(best[0] * n[0] + best[1] * n[1] + best[2] * n[2]) ? a : best));
      const c = qk.multiply(qk.fromWXYZ([0, ...n]), qk.fromWXYZ([0, ...e]));
      const u = vec(qk.normalize({ w: 0, x: c.x, y: c.y, z: c.z }));
      const start = u.map((v) => v * 0.42);
      const arc = [];
      for (let i = 0; i <= samples; ++i) arc.push(vec(qk.rotate(qk.fromAxisAngle(n, (aa.angle * i) / samples), start)));
      o.axis = { n, arc, text: i18n.t('axisText', { angle: fixed(qk.angle(q, { degrees: true }), 1) }) };
    }
    if (q && state.pictures.vector) {
      const image = vec(qk.rotate(q, state.vector));
      const cone = [];
      // v turned by q's rotation a fraction s at a time: the cone its image travels (quatkit's pow of q/‖q‖)
      const unitQ = qk.normalize(q);
      const stretch = qk.squaredNorm(q);
      for (let i = 0; i <= samples; ++i) cone.push(vec(qk.rotate(qk.pow(unitQ, i / samples), state.vector)).map((v) => v * (1 + (stretch - 1) * (i / samples))));
      o.vector = { v: state.vector, image, cone };
      o.image = image;
    }
    if (state.pictures.compose) {
      const side = 1.6;
      o.compose = [
        { m: qk.toMat3(qk.multiply(state.q1, state.q2)), label: 'q₁q₂', side: -side },
        { m: qk.toMat3(qk.multiply(state.q2, state.q1)), label: 'q₂q₁', side },
      ];
    }
    if (q && !qk.isUnit(q)) o.normalized = { m: qk.toMat3(qk.normalize(q)), text: i18n.t('normalizedLabel'), norm: qk.norm(q) };
    if (gimbalOf) {
      const g = gimbalRings(qk, state[gimbalOf], state.eulerSeq);
      const radii = [1.5, 1.32, 1.14];
      const rings = g.rings.map((ring, i) => {
        const k = 'XYZ'.indexOf(ring.letter);
        const local = (a) => {
          const p = [0, 0, 0];
          p[(k + 1) % 3] = Math.cos(a) * radii[i];
          p[(k + 2) % 3] = Math.sin(a) * radii[i];
          return p;
        };
        const points = [];
        for (let j = 0; j <= 64; ++j) points.push(transform(ring.m, local((2 * Math.PI * j) / 64)));
        return { letter: ring.letter, axis: ring.axis, points, tick: transform(ring.m, local(0)) };
      });
      o.gimbal = { ...g, rings, near: g.aligned < nearLock, owner: gimbalOf };
    }
    cache = { key, overlay: o };
    return o;
  }

  // ---- the quaternion-space canvas, and hover (pointer, or ← → on the focused canvas) ----
  const spaceState = { ctx: null, key: '', sampled: null, version: 0, marks: [], hover: null };
  const spaceSize = fitCanvas(space, () => (spaceState.key = '', app.repaint()));
  spaceState.ctx = space.getContext('2d', { alpha: false });
  space.addEventListener('pointermove', (e) => {
    const r = space.getBoundingClientRect();
    const x = e.clientX - r.left;
    const y = e.clientY - r.top;
    let best = null;
    for (const m of spaceState.marks) {
      const d = Math.hypot(m.x - x, m.y - y);
      if (d <= 12 && (!best || d < best.d)) best = { d, m };
    }
    showTip(best ? best.m : null);
  });
  space.addEventListener('pointerleave', () => showTip(null));
  space.addEventListener('keydown', (e) => {
    const marks = spaceState.marks;
    if (e.key === 'Escape') return showTip(null);
    const step = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 }[e.key];
    if (!step || marks.length === 0) return;
    e.preventDefault();
    const at = marks.findIndex((m) => m.key === spaceState.hover);
    showTip(marks[(at + step + marks.length + (at < 0 && step < 0 ? 1 : 0)) % marks.length]);
  });

  /** The drag switch's box in the view's pixels, measured again only when the language or the canvas size changes. */
  function switchArea(size) {
    const key = `${state.lang} ${size.width} ${size.height}`;
    if (key !== switchBox.key) {
      const group = switches[0].parentElement;
      switchBox.key = key;
      switchBox.box = {
        x: group.offsetLeft - view.offsetLeft + group.offsetWidth / 2,
        y: group.offsetTop - view.offsetTop + group.offsetHeight / 2,
        w: group.offsetWidth + 4,
        h: group.offsetHeight + 4,
      };
    }
    return switchBox.box;
  }

  let labels = [];
  let current = null;
  let shownImage = '';
  let shownBall = '';
  let shownLabels = '';
  let cardAt = -Infinity;
  return {
    /** Before the scene is drawn: its camera (zoom and auto-fit) and the list its labels go to. */
    prepare(q, size) {
      current = q;
      const fit = fitOf(q);
      const camera = { ...state.camera, zoom: state.zoom * fit };
      const cam = makeCamera(camera, size.width, size.height);
      frame = { cam, fit, ball: { cx: cam.center[0], cy: cam.center[1], r: cam.sphereRadius } };
      labels = [];
      return { camera, labels };
    },
    /** After the scene: the overlay, the texts of the card, the quaternion-space view. */
    paint(ctx, size) {
      const q = current;
      const o = overlayOf(q);
      const offset = (side) => frame.cam.basis.right.map((r) => r * side);
      const boxes = drawOverlay(ctx, {
        width: size.width,
        height: size.height,
        cam: frame.cam,
        labels,
        axis: o.axis,
        vector: o.vector,
        compose: o.compose && o.compose.map((g) => ({ ...g, offset: offset(g.side) })),
        normalized: o.normalized,
        caption: o.normalized && i18n.t('fitCaption', { fit: fixed(frame.fit, 2) }),
        gimbal: o.gimbal,
        keepOff: switchArea(size),
        legend: { world: i18n.t('legendWorld'), body: q ? i18n.t('legendBody') : null, paths: methods.filter((m) => state.paths[m]).length },
      });
      // For the tests and anyone inspecting: the ball, the labels drawn, the exact image of v.
      const ball = `${frame.ball.cx} ${frame.ball.cy} ${frame.ball.r}`;
      if (ball !== shownBall) view.dataset.ball = shownBall = ball;
      const labelData = JSON.stringify(boxes.map((b) => [b.text, Math.round(b.x), Math.round(b.y), Math.round(b.w), Math.round(b.h)]));
      if (labelData !== shownLabels) view.dataset.labels = shownLabels = labelData;
      const image = o.image ? JSON.stringify(o.image) : '';
      if (image !== shownImage) {
        shownImage = image;
        imageText.dataset.v = JSON.stringify(state.vector);
        imageText.dataset.image = image;
      }
      // The card's text follows the picture at most four times a second while playing (as main.js does for the readouts).
      const now = performance.now();
      if (!state.playing || now - cardAt >= 250) {
        cardAt = now;
        this.renderCard(o);
      }
      paintSpace();
    },
    renderCard(o) {
      for (const [k, input] of Object.entries(toggles)) if (input.checked !== state.pictures[k]) input.checked = state.pictures[k];
      vectorFields.forEach((input, i) => {
        const text = fixed(state.vector[i], 3).replace('-', '−');
        if (document.activeElement !== input && input.value !== text) input.value = text;
      });
      if (dragMode.value !== state.dragMode) dragMode.value = state.dragMode;
      for (const b of switches) {
        const pressed = String(b.dataset.drag === state.dragMode);
        if (b.getAttribute('aria-pressed') !== pressed) b.setAttribute('aria-pressed', pressed);
      }
      const img = o.image;
      setText(imageText, img ? i18n.t('imageIs', { x: fixed(img[0], 4), y: fixed(img[1], 4), z: fixed(img[2], 4) }) : '');
      const g = o.gimbal;
      for (const [k, note] of Object.entries(gimbalNotes)) show(note, g !== null && g.owner === k);
      if (g) {
        const gimbalNote = gimbalNotes[g.owner];
        const [a, b, c] = g.rings.map((r) => r.letter);
        const n = g.lost.map((v) => fixed(v, 3)).join(', ');
        setText(gimbalNote, g.near ? i18n.t('gimbalNear', { a, b, c, angle: fixed(g.aligned, 1), n }) : i18n.t('gimbalRings', { seq: state.eulerSeq, a, b, c }));
        gimbalNote.classList.toggle('near', g.near);
      }
      show(stretchNote, o.normalized !== null);
      if (o.normalized) setText(stretchNote, i18n.t('stretchNote', { norm: fixed(o.normalized.norm, 4), fit: fixed(frame.fit, 2) }));
    },
  };

  // ---- quaternion space ----
  function paintSpace() {
    if (!spaceState.ctx) return;
    const sampled = paths();
    const shown = methods.filter((m) => state.paths[m]);
    if (sampled !== spaceState.sampled) spaceState.version += 1; // new q₁, q₂ or arc
    spaceState.sampled = sampled;
    const key = [spaceSize.width, spaceSize.height, spaceSize.dpr, state.camera.yaw, state.camera.pitch, state.t, shown.join(), state.lang, spaceState.version].join();
    if (key === spaceState.key) return; // unchanged: the pixels stay
    spaceState.key = key;
    const current = Object.fromEntries(shown.map((m) => [m, currentOf(m)]));
    const drawn = drawSpace(spaceState.ctx, {
      ...spaceSize,
      camera: state.camera,
      t: state.t,
      q1: state.q1,
      q2: state.q2,
      minus: { q1: qk.negate(state.q1), q2: qk.negate(state.q2) },
      samples: Object.fromEntries(shown.map((m) => [m, sampled[m].qs])),
      current,
      labels: { pole: i18n.t('spacePole') },
    });
    spaceState.marks = drawn.marks;
    if (spaceState.hover !== null) showTip(spaceState.marks.find((m) => m.key === spaceState.hover) ?? null);
  }
  function showTip(mark) {
    spaceState.hover = mark ? mark.key : null;
    show(tooltip, mark !== null);
    if (!mark) return;
    const name = { identity: '1', q1: 'q₁', q2: 'q₂', '-q1': '−q₁', '-q2': '−q₂' }[mark.key] ?? `${mark.key}(t)`;
    const text = qk.format(mark.q, 'sheet', 4);
    setText(tooltip, mark.key === 'lerp' ? i18n.t('spaceTipNorm', { name, q: text, norm: fixed(qk.norm(mark.q), 4) }) : i18n.t('spaceTip', { name, q: text }));
    tooltip.dataset.key = mark.key;
    // beside the point, on whichever side leaves it inside the card
    const left = mark.x > space.clientWidth / 2 ? mark.x - 12 - tooltip.offsetWidth : mark.x + 12;
    tooltip.style.transform = `translate(${Math.round(space.offsetLeft + Math.max(0, left))}px, ${Math.round(space.offsetTop + mark.y + 12)}px)`;
  }
}
