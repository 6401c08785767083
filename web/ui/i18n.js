// Translation: t(key, params) fills {placeholders}; apply() rewrites the
// static labels marked in the HTML (data-i18n → text, data-i18n-html →
// trusted markup from our own dictionaries, data-i18n-aria → aria-label,
// data-i18n-title → title).
import en from '../i18n/en.js';
import fr from '../i18n/fr.js';

export const dictionaries = { en, fr };
export const languages = Object.keys(dictionaries);

/** 'fr' for a French-speaking browser, else 'en'. */
export function preferredLanguage(navigatorLanguages = []) {
  return navigatorLanguages.some((l) => /^fr\b/i.test(l)) ? 'fr' : 'en';
}

export function createI18n(lang = 'en') {
  let dict = dictionaries[lang] ?? en;
  const i18n = {
    lang,
    set(next) {
      i18n.lang = next;
      dict = dictionaries[next] ?? en;
      document.documentElement.lang = next;
    },
    t(key, params) {
      let text = dict[key] ?? en[key] ?? key;
      if (params) text = text.replace(/\{(\w+)\}/g, (m, name) => (name in params ? String(params[name]) : m));
      return text;
    },
    apply(root = document) {
      for (const el of root.querySelectorAll('[data-i18n]')) el.textContent = i18n.t(el.dataset.i18n);
      for (const el of root.querySelectorAll('[data-i18n-html]')) el.innerHTML = i18n.t(el.dataset.i18nHtml);
      for (const el of root.querySelectorAll('[data-i18n-aria]')) el.setAttribute('aria-label', i18n.t(el.dataset.i18nAria));
      for (const el of root.querySelectorAll('[data-i18n-title]')) el.title = i18n.t(el.dataset.i18nTitle);
    },
  };
  document.documentElement.lang = lang;
  return i18n;
}
