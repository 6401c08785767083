// The site's search: a client-side index (assets/search-index.js, written by
// scripts/docs/build.mjs) filtered as you type.  Words match the start of a
// word of the title (or anywhere in it for one word), then the description.
(() => {
  const script = document.currentScript;
  const root = script?.dataset.root ?? '';
  const box = document.getElementById('search-box');
  const list = document.getElementById('search-results');
  if (!box || !list) return;
  const index = window.QUATKIT_SEARCH ?? [];
  const norm = (s) => s.toLowerCase().replace(/[_\s]+/g, ' ');
  const score = (entry, words) => {
    const title = norm(entry.t);
    const description = norm(`${entry.d} ${entry.k}`);
    let s = 0;
    for (const w of words) {
      if (title === w) s += 10;
      else if (title.startsWith(w)) s += 6;
      else if (title.includes(w)) s += 4;
      else if (description.includes(w)) s += 1;
      else return 0;
    }
    return s;
  };
  const show = () => {
    const words = norm(box.value).trim().split(' ').filter(Boolean);
    list.replaceChildren();
    if (words.length === 0) {
      list.hidden = true;
      return;
    }
    const hits = index
      .map((entry) => ({ entry, s: score(entry, words) }))
      .filter((h) => h.s > 0)
      .sort((a, b) => b.s - a.s || a.entry.t.length - b.entry.t.length)
      .slice(0, 30);
    for (const { entry } of hits) {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = root + entry.u;
      a.textContent = entry.t;
      const kind = document.createElement('small');
      kind.textContent = entry.k;
      a.append(kind);
      li.append(a);
      list.append(li);
    }
    if (hits.length === 0) {
      const li = document.createElement('li');
      li.textContent = 'No match.';
      li.style.padding = '0.3rem 0.75rem';
      list.append(li);
    }
    list.hidden = false;
  };
  box.addEventListener('input', show);
  box.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') list.querySelector('a')?.click();
    if (e.key === 'Escape') { box.value = ''; show(); }
  });
  document.addEventListener('click', (e) => { if (!e.target.closest('.search')) list.hidden = true; });
})();
