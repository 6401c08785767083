// The page's three modes — one rotation (the page as it always was, the
// default), keyframes, rigid motion — and the switch between them in the
// header.  The mode is state.view (in the URL as view=…, model/mode-url.js).
// A mode owns the 3-D view and the plot canvas while it is on: its paint()
// draws them (main.js then skips its own), and its panels are shown; the
// page's single-rotation panels it does not use are hidden by style.css
// (body[data-view]).  A mode's functions (quatkit/motion, quatkit/rigid, each
// its own WebAssembly module) are loaded when it is first needed — by the
// link, or by the switch — so the single-rotation page downloads no module
// but its own; a mode whose entry cannot load is offered disabled.
import { h, setText } from '../ui/dom.js';
import { loadMotionApi } from '../model/motion-api.js';
import { loadRigidApi } from '../model/rigid-api.js';
import { createKeyframesMode } from './keyframes.js';
import { createRigidMode } from './rigid.js';
import { forget as forgetPlot } from '../render/plot.js';

const labels = { single: 'viewSingle', keys: 'viewKeys', rigid: 'viewRigid' };
const loaders = { keys: loadMotionApi, rigid: loadRigidApi };
const factories = { keys: createKeyframesMode, rigid: createRigidMode };

/** The functions of the mode `view` (only that one), as { [view]: api or null }; {} for the single-rotation page. */
export async function loadModeApis(view) {
  return view in loaders ? { [view]: await loaders[view]() } : {};
}
/** The modes a link may open: all but those whose entry failed to load (null in `apis`). */
export const availableViews = (apis) => ['single', ...Object.keys(loaders).filter((v) => apis[v] !== null)];

export function createModes(app, canvases, apis) {
  const { i18n } = app;
  const modes = {};
  const make = (view) => {
    modes[view] = factories[view](app, canvases, apis[view]);
    modes[view].translate();
    return modes[view];
  };
  if (apis[app.state.view]) make(app.state.view);
  else app.state.view = 'single';

  const caption = h('span');
  const select = h('select', { id: 'view-mode' }, ...Object.keys(labels).map((v) => h('option', { value: v, disabled: apis[v] === null })));
  document.querySelector('.top-controls').prepend(h('label', { class: 'field-inline view-mode' }, caption, select));
  /** The mode `view`, loading its functions the first time; null if they cannot load (its option is then disabled). */
  async function ensure(view) {
    if (view === 'single' || modes[view]) return modes[view] ?? null;
    if (!(view in apis)) apis[view] = await loaders[view]();
    if (apis[view] === null) {
      select.querySelector(`option[value="${view}"]`).disabled = true;
      lang = null; // relabel the options
      app.repaint();
      return null;
    }
    return modes[view] ?? make(view);
  }

  // The q₁ of the single-rotation mode, kept while the keyframe mode uses the editor for its keys.
  let singleQ1 = null;
  let choosing = null; // the option chosen whose module is loading (the paint leaves the switch alone meanwhile)
  select.addEventListener('change', async () => {
    const to = select.value;
    choosing = to;
    const mode = await ensure(to);
    if (choosing !== to) return; // passed over while its module loaded (arrowing through the options): the later choice wins
    choosing = null;
    const from = app.state.view;
    if (to !== 'single' && mode === null) {
      select.value = from;
      return;
    }
    const patch = { view: to, ...(mode?.enter() ?? {}) };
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
      if (choosing === null && select.value !== view) select.value = view;
      if (view === 'single') return false;
      if (!modes[view]) {
        // (undo or redo back into a mode not loaded yet: the single-rotation page until it is)
        ensure(view).then((mode) => (mode ? app.repaint() : app.update({ view: 'single' })));
        return false;
      }
      return modes[view].paint(frame);
    },
  };
}
