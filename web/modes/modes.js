// The page's three modes — one rotation (the page as it always was, the
// default), keyframes, rigid motion — and the switch between them in the
// header.  The mode is state.view (in the URL as view=…, model/mode-url.js).
// A mode owns the 3-D view and the plot canvas while it is on: its paint()
// draws them (main.js then skips its own), and its panels are shown; the
// page's single-rotation panels it does not use are hidden by style.css
// (body[data-view]).  A mode whose functions this build of the package lacks
// is offered disabled.
import { h, setText } from '../ui/dom.js';
import { loadMotionApi } from '../model/motion-api.js';
import { loadRigidApi } from '../model/rigid-api.js';
import { createKeyframesMode } from './keyframes.js';
import { createRigidMode } from './rigid.js';
import { forget as forgetPlot } from '../render/plot.js';

const labels = { single: 'viewSingle', keys: 'viewKeys', rigid: 'viewRigid' };

/** The modes' functions from the package: { keys, rigid }, null for those this build lacks. */
export async function loadModeApis() {
  const [keys, rigid] = await Promise.all([loadMotionApi(), loadRigidApi()]);
  return { keys, rigid };
}
/** The modes the package's functions allow (the single-rotation page always). */
export const availableViews = (apis) => ['single', ...Object.keys(apis).filter((v) => apis[v] !== null)];

export function createModes(app, canvases, apis) {
  const { i18n } = app;
  const modes = {
    keys: apis.keys && createKeyframesMode(app, canvases, apis.keys),
    rigid: apis.rigid && createRigidMode(app, canvases, apis.rigid),
  };
  if (!modes[app.state.view] && app.state.view !== 'single') app.state.view = 'single';

  const caption = h('span');
  const select = h('select', { id: 'view-mode' }, ...Object.keys(labels).map((v) => h('option', { value: v, disabled: v !== 'single' && !modes[v] })));
  document.querySelector('.top-controls').prepend(h('label', { class: 'field-inline view-mode' }, caption, select));

  // The q₁ of the single-rotation mode, kept while the keyframe mode uses the editor for its keys.
  let singleQ1 = null;
  select.addEventListener('change', () => {
    const from = app.state.view;
    const to = select.value;
    const patch = { view: to, ...(modes[to]?.enter() ?? {}) };
    if (to === 'keys') singleQ1 = from === 'keys' ? singleQ1 : app.state.q1;
    else if (from === 'keys' && singleQ1) patch.q1 = singleQ1;
    app.update(patch);
    app.commit();
  });

  let shown = null;
  let lang = null;
  return {
    /** Draws the active mode; false in the single-rotation mode (main.js draws then). */
    paint(frame) {
      const { view } = app.state;
      if (view !== shown) {
        document.body.dataset.view = view;
        for (const [name, mode] of Object.entries(modes)) for (const el of mode?.panels ?? []) el.hidden = name !== view;
        // Whoever drew the plot canvas last, the next mode repaints it whole.
        forgetPlot();
        for (const mode of Object.values(modes)) mode?.forgetPlot();
        if (shown === 'rigid' || view === 'rigid' || shown === 'keys' || view === 'keys') app.repaint();
        shown = view;
        frame.force = true;
      }
      if (lang !== i18n.lang) {
        lang = i18n.lang;
        setText(caption, i18n.t('viewMode'));
        for (const o of select.options) setText(o, i18n.t(labels[o.value]) + (o.disabled ? ` ${i18n.t('viewUnavailable')}` : ''));
        for (const mode of Object.values(modes)) mode?.translate();
      }
      if (select.value !== view) select.value = view;
      return view === 'single' ? false : modes[view].paint(frame);
    },
  };
}
