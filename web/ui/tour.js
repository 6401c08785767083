// A guided tour (optional, seven steps) through the sheet with the page's own
// controls.  Each step names what to do, offers to take the focus to the
// control that does it, and says "done" only when the page's state is what
// the step asks for — read from the state and computed by quatkit, never
// assumed.  Non-modal: the page stays usable.  Keyboard: Next / Back are
// buttons; Esc leaves the tour (focus returns to its opener); Alt+Shift+T
// brings the focus back to the tour from anywhere.
import { h, setText, show } from './dom.js';

const quarter = Math.PI / 2;
const close = (a, b, tol) => Math.abs(a - b) <= tol;

/** The steps: what to focus when asked, and the check of the state (with the values it saw). */
function tourSteps(app, sheet) {
  const { qk } = app;
  const byId = (id) => document.getElementById(id);
  const recorded = {}; // what a step remembers of the state it started from
  return [
    {
      id: 'build',
      target: () => byId('q1-axis-x'),
      check: ({ q1 }) => qk.sameRotation(q1, qk.fromAxisAngle([0, 0, 1], quarter), 1e-9),
    },
    {
      id: 'rotate',
      enter: () => sheet.use('q1'),
      target: () => (sheet.open('rotation'), byId('sheet-v-x')),
      check: ({ q1 }) => {
        const v = sheet.vector();
        if (qk.norm(qk.fromScalarVector(0, v)) === 0) return false;
        const r = qk.rotateSandwich(q1, v);
        const len = qk.norm(qk.fromScalarVector(0, [r.x, r.y, r.z]));
        return r.y > 0 && Math.abs(r.x) <= 1e-9 * len && Math.abs(r.z) <= 1e-9 * len;
      },
    },
    {
      id: 'compose',
      target: () => byId('preset'),
      check: ({ q1, q2 }) =>
        close(qk.angle(q1), quarter, 1e-9) && close(qk.angle(q2), quarter, 1e-9) && !qk.sameRotation(qk.multiply(q1, q2), qk.multiply(q2, q1), 1e-9),
    },
    {
      id: 'flip',
      enter: ({ q2 }) => (recorded.flip = { ...q2 }),
      target: () => document.querySelector('#editor-q2 [data-slot="negate"]'),
      check: ({ q2 }) => qk.approxEqual(q2, qk.negate(recorded.flip), 1e-12) && qk.sameRotation(q2, recorded.flip, 1e-12),
    },
    {
      id: 'slerp',
      target: () => byId('subject'),
      check: ({ subject, paths, t }) => subject === 'lerp' && paths.slerp && paths.lerp && close(t, 0.5, 0.05),
    },
    {
      id: 'break',
      enter: () => sheet.use('q1'),
      target: () => (sheet.open('note8'), byId('sheet-try-note8')),
      check: ({ q1 }) => Math.abs(q1.w) <= 1 && !qk.isUnit(q1, 1e-6),
    },
    {
      id: 'fix',
      // Done when q₁ is unit again and the same rotation as the stretched q₁ this step saw (on entering, or since).
      enter: ({ q1 }) => (recorded.fix = qk.isUnit(q1, 1e-6) ? null : { ...q1 }),
      target: () => document.querySelector('#editor-q1 [data-slot="normalize"]'),
      check: ({ q1 }) => {
        if (!qk.isUnit(q1, 1e-6)) recorded.fix = { ...q1 };
        return recorded.fix !== null && qk.isUnit(q1, 1e-6) && qk.sameRotation(q1, qk.normalize(recorded.fix), 1e-9);
      },
    },
  ];
}

export function createTour(app, sheet, { opener: openerHost }) {
  const { i18n } = app;
  const steps = tourSteps(app, sheet);
  let index = -1; // -1: closed
  const opener = h('button', { type: 'button', id: 'tour-start', onclick: () => start() });
  openerHost.append(opener);

  const counter = h('p', { class: 'tour-counter', id: 'tour-counter' });
  const title = h('h2', { id: 'tour-title', tabindex: '-1' });
  const text = h('p', { id: 'tour-text' });
  const status = h('p', { id: 'tour-status', class: 'tour-status', role: 'status', 'aria-live': 'polite' });
  const go = h('button', { type: 'button', id: 'tour-go', onclick: () => focusTarget() });
  const back = h('button', { type: 'button', id: 'tour-back', onclick: () => move(-1) });
  const next = h('button', { type: 'button', id: 'tour-next', class: 'primary', onclick: () => move(1) });
  const leave = h('button', { type: 'button', id: 'tour-close', onclick: () => stop() });
  const keys = h('p', { class: 'hint', id: 'tour-keys' });
  const dialog = h(
    'div',
    { id: 'tour', class: 'tour card', role: 'dialog', 'aria-modal': 'false', 'aria-labelledby': 'tour-title', 'aria-describedby': 'tour-text', hidden: true },
    h('div', { class: 'card-head' }, counter, leave),
    title,
    text,
    status,
    h('div', { class: 'button-row' }, go, back, next),
    keys,
  );
  document.body.append(dialog);

  function show_(i) {
    index = i;
    steps[i].enter?.(app.state);
    dialog.dataset.step = steps[i].id;
    render();
    title.focus();
  }
  function start() {
    show(dialog, true);
    show_(0);
  }
  function stop() {
    index = -1;
    show(dialog, false);
    delete dialog.dataset.step;
    opener.focus();
  }
  function move(d) {
    const i = index + d;
    if (i < 0) return;
    if (i >= steps.length) return stop();
    show_(i);
  }
  function focusTarget() {
    const el = steps[index].target();
    app.repaint();
    // The panel opened by the step draws on the next frame; the control exists already.
    el?.focus();
    el?.scrollIntoView({ block: 'nearest' });
  }

  document.addEventListener('keydown', (e) => {
    if (index < 0) return;
    if (e.key === 'Escape') {
      e.preventDefault();
      stop();
    } else if (e.altKey && e.shiftKey && e.key.toLowerCase() === 't') {
      e.preventDefault();
      title.focus();
    }
  });

  function render() {
    setText(opener, i18n.t('tourStart'));
    // (the buttons are named while the tour is closed too: every control has a name)
    setText(go, i18n.t('tourGo'));
    setText(back, i18n.t('tourBack'));
    setText(leave, i18n.t('tourClose'));
    leave.setAttribute('aria-label', i18n.t('tourCloseAria'));
    setText(next, i18n.t(index === steps.length - 1 ? 'tourFinish' : 'tourNext'));
    if (index < 0) return;
    const step = steps[index];
    const done = step.check(app.state);
    setText(counter, i18n.t('tourCounter', { i: index + 1, n: steps.length }));
    setText(title, i18n.t(`tour_${step.id}_title`));
    setText(text, i18n.t(`tour_${step.id}_text`));
    setText(status, i18n.t(done ? 'tourDone' : 'tourNotYet'));
    status.classList.toggle('done', done);
    dialog.dataset.done = String(done);
    back.disabled = index === 0;
    setText(keys, i18n.t('tourKeys'));
  }
  return { render };
}
