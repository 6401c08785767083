// The core's error messages in the page's languages.  quatkit reports an
// error as a code ('parse_error', 'non_finite', …) and an English message
// naming the function ("parse: expected ',' after the y component"); the
// English page shows that message as it is, other languages say the same
// thing from this table — the parse messages one by one (the core's list,
// core/include/quatkit/text.hpp), any other error by its code — so no
// English is left in a French sentence.  A message not in the table gets the
// code's generic text rather than the English.

/** [pattern over the core's text after "fn: ", replacement] pairs, per language. */
export const parseMessages = {
  fr: [
    [/^expected a quaternion \('\[' or a Hamilton term\), found end of text$/, 'un quaternion était attendu (« [ » ou un terme de Hamilton), mais le texte est vide'],
    [/^expected end of text after the quaternion$/, 'la fin du texte était attendue après le quaternion'],
    [/^expected a digit before or after '\.'$/, 'un chiffre était attendu avant ou après « . »'],
    [/^expected digits in the exponent$/, 'des chiffres étaient attendus dans l\'exposant'],
    [/^number out of range$/, 'nombre hors limites (trop grand pour un double)'],
    [/^expected a number for the scalar part$/, 'un nombre était attendu pour la partie scalaire'],
    [/^expected a number for the ([xyz]) component$/, 'un nombre était attendu pour la composante $1'],
    [/^expected a number or '\(' for the ([xyz]) component$/, 'un nombre ou « ( » était attendu pour la composante $1'],
    [/^expected '(.)' after the scalar part$/, '« $1 » était attendu après la partie scalaire'],
    [/^expected '(.)' after the ([xyz]) component$/, '« $1 » était attendu après la composante $2'],
    [/^expected '(.)' after the vector part$/, '« $1 » était attendu après la partie vectorielle'],
    [/^expected a number or 'i', 'j', 'k' after the sign$/, 'un nombre ou « i », « j », « k » était attendu après le signe'],
    [/^expected a number or 'i', 'j', 'k' after '([+-])'$/, 'un nombre ou « i », « j », « k » était attendu après « $1 »'],
    [/^expected a number or 'i', 'j', 'k'$/, 'un nombre ou « i », « j », « k » était attendu'],
    [/^expected 'i', 'j', 'k', '\+', '-' or end of text after a number$/, '« i », « j », « k », « + », « - » ou la fin du texte était attendu après un nombre'],
    [/^expected '\+', '-' or end of text after a term$/, '« + », « - » ou la fin du texte était attendu après un terme'],
    [/^the real term appears twice$/, 'le terme réel apparaît deux fois'],
    [/^the ([ijk]) term appears twice$/, 'le terme en $1 apparaît deux fois'],
    [/^the scalar part \(w\) is not a finite number \(inf and nan are refused\)$/, 'la partie scalaire (w) n\'est pas un nombre fini (« inf » et « nan » sont refusés)'],
    [/^the ([xyz]) component is not a finite number \(inf and nan are refused\)$/, 'la composante $1 n\'est pas un nombre fini (« inf » et « nan » sont refusés)'],
  ],
};

/** The generic text of each core error code (the message of an unlisted parse error too). */
export const codeMessages = {
  fr: {
    parse_error: 'ce texte n\'est pas un quaternion dans une notation reconnue',
    zero_norm: 'le quaternion (ou le vecteur) est nul',
    non_finite: 'une composante n\'est pas un nombre fini (NaN ou infini)',
    parallel_vectors: 'les deux vecteurs sont parallèles',
    not_a_rotation: 'la matrice n\'est pas une rotation',
    empty_input: 'l\'ensemble donné est vide',
    invalid_argument: 'un argument sort du domaine de la fonction',
    unknown: 'opération impossible',
  },
};

/** The core's message without its "fn: " prefix. */
const bare = (message) => {
  const colon = message.indexOf(': ');
  return colon > 0 && colon < 40 ? message.slice(colon + 2) : message;
};

/** The core error `error` ({ code, message }) said in `lang`; null for English (show the core's own text). */
export function localizedCoreMessage(lang, error) {
  const codes = codeMessages[lang];
  if (!codes) return null;
  const text = bare(String(error?.message ?? ''));
  if (error?.code === 'parse_error') {
    for (const [pattern, replacement] of parseMessages[lang] ?? []) if (pattern.test(text)) return text.replace(pattern, replacement);
  }
  return codes[error?.code] ?? codes.unknown;
}
