// Turns an error thrown by quatkit into the inline message shown beside the
// field that caused it (translated; the core's own text for parse errors).

export function errorMessage(i18n, error, context = 'quaternion', source = '') {
  if (error?.code === 'parse_error') {
    const at = source.slice(error.position, error.position + 1);
    return i18n.t('parseError', { at: at === '' ? i18n.t('endOfText') : `“${at}”`, position: error.position, message: error.message });
  }
  if (error?.code === 'zero_norm') return i18n.t(context === 'axis' ? 'zeroAxis' : 'zeroNorm');
  return i18n.t('otherError', { message: error?.message ?? String(error) });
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
