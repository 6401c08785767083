// Turns an error thrown by quatkit into the inline message shown beside the
// field that caused it, wholly in the page's language: in English the
// core's own message (it names the function and the argument), in another
// language the same message from web/i18n/core-messages.js; the character
// where a parse stopped is quoted in the language's quotation marks.
import { localizedCoreMessage } from '../i18n/core-messages.js';

export function errorMessage(i18n, error, context = 'quaternion', source = '') {
  const message = localizedCoreMessage(i18n.lang, error) ?? error?.message ?? String(error);
  if (error?.code === 'parse_error') {
    const at = source.slice(error.position, error.position + 1);
    return i18n.t('parseError', { at: at === '' ? i18n.t('endOfText') : i18n.t('quoted', { text: at }), position: error.position, message });
  }
  if (error?.code === 'zero_norm') return i18n.t(context === 'axis' ? 'zeroAxis' : 'zeroNorm');
  return i18n.t('otherError', { message });
}

/** Shows (or hides, for null) an inline error paragraph and marks the fields invalid. */
export function showError(p, message, fields = []) {
  p.hidden = message === null;
  p.textContent = message ?? '';
  for (const f of fields) {
    if (message === null) f.removeAttribute('aria-invalid');
    else f.setAttribute('aria-invalid', 'true');
  }
}
