// The interpolation controls: play/pause, the t scrubber (slider + number),
// speed, loop or ping-pong, the shortest-path toggle, which paths are drawn
// and which quaternion the object shows.
import { setText, setValue, setChecked, setAttr } from './dom.js';
import { showError } from './errors.js';
import { fixed, parseNumber } from './numbers.js';

export function createAnimationControls(app) {
  const $ = (id) => document.getElementById(id);
  const play = $('play');
  const tRange = $('t-range');
  const tNumber = $('t-number');
  const speed = $('speed');
  const speedOut = $('speed-out');
  const mode = $('mode');
  const shortest = $('shortest');
  const subject = $('subject');
  const arcHint = $('arc-hint');
  const paths = { slerp: $('path-slerp'), nlerp: $('path-nlerp'), lerp: $('path-lerp') };

  play.addEventListener('click', () => app.update({ playing: !app.state.playing }));
  const tError = $('t-error');
  let tInvalid = false; // the message is re-rendered in the current language
  // The number field reads a decimal comma too (0,25) and, emptied, gets t back when left.
  const setT = (input) => () => {
    const t = input === tNumber ? parseNumber(input.value) : input.valueAsNumber;
    tInvalid = !Number.isFinite(t);
    showError(tError, tInvalid ? app.i18n.t('notANumber') : null, [tNumber]);
    if (!tInvalid) app.update({ t: Math.min(1, Math.max(0, t)) });
  };
  tRange.addEventListener('input', setT(tRange));
  tNumber.addEventListener('input', setT(tNumber));
  tNumber.addEventListener('change', () => app.commit());
  tNumber.addEventListener('blur', () => {
    if (tNumber.value.trim() !== '') return;
    tNumber.value = fixed(app.state.t, 3);
    tInvalid = false;
    showError(tError, null, [tNumber]);
  });
  tRange.addEventListener('change', () => app.commit());
  speed.addEventListener('input', () => app.update({ speed: speed.valueAsNumber }));
  mode.addEventListener('change', () => app.update({ mode: mode.value }));
  shortest.addEventListener('change', () => app.update({ shortest: shortest.checked }));
  subject.addEventListener('change', () => app.update({ subject: subject.value }));
  for (const [k, box] of Object.entries(paths)) {
    box.addEventListener('change', () => app.update({ paths: { ...app.state.paths, [k]: box.checked } }));
  }

  return {
    render(force) {
      const { state, i18n, qk } = app;
      setText(play, i18n.t(state.playing ? 'pause' : 'play'));
      if (tInvalid) showError(tError, i18n.t('notANumber'), [tNumber]);
      setAttr(play, 'aria-pressed', String(state.playing));
      setValue(tRange, String(state.t), true);
      setValue(tNumber, fixed(state.t, 3), force);
      setValue(speed, String(state.speed), force);
      setText(speedOut, i18n.t('speedOut', { speed: state.speed.toFixed(1) }));
      setValue(mode, state.mode, true);
      setChecked(shortest, state.shortest);
      setValue(subject, state.subject, true);
      for (const [k, box] of Object.entries(paths)) setChecked(box, state.paths[k]);
      const d = qk.dot(state.q1, state.q2);
      const key = state.shortest ? 'arcShortest' : d < 0 ? 'arcAsGiven' : 'arcAsGivenOk';
      setText(arcHint, i18n.t(key, { dot: fixed(d, 4) }));
    },
  };
}
