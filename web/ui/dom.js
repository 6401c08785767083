// Small DOM helpers shared by the ui/ modules.

/** h('div', { class: 'x', id: 'y' }, child, 'text') */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = v;
    else if (k === 'dataset') Object.assign(el.dataset, v);
    else if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else el.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) el.append(c);
  return el;
}

/**
 * Sets text only when it changed, in place: an element holding one text node
 * keeps it and only its data changes (textContent = … would remove the node
 * and insert a new one, which costs a style recalc of it as well as the
 * layout).  The way to write any text that follows t.
 */
export function setText(el, text) {
  const node = el.firstChild;
  if (node !== null && node === el.lastChild && node.nodeType === Node.TEXT_NODE) {
    if (node.data !== text) node.data = text;
  } else if (el.textContent !== text) el.textContent = text;
}

/** Sets an input's (or a select's) value unless the user is editing it (or `force`); only when it differs. */
export function setValue(input, value, force = false) {
  if (!force && document.activeElement === input) return;
  if (input.value !== value) input.value = value;
}

// Write a form control, an attribute or a data-* value only when it
// differs.  Assigning a control its own value is not free: Chromium treats
// it as a form-control change (its autofill agent then re-scans the form,
// forcing style and layout: 0.5–0.8 ms of the main thread a frame, measured
// with bench/web/trace.mjs), and an attribute write is a DOM mutation.

/** Sets a checkbox's state only when it differs. */
export function setChecked(box, checked) {
  if (box.checked !== checked) box.checked = checked;
}

/** Sets an attribute only when it differs. */
export function setAttr(el, name, value) {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Sets el.dataset[key] only when it differs. */
export function setData(el, key, value) {
  if (el.dataset[key] !== value) el.dataset[key] = value;
}

export function show(el, visible) {
  if (el.hidden === visible) el.hidden = !visible;
}

/** The slots of a cloned template: { name: element } from data-slot="name". */
export function slots(root) {
  const out = {};
  for (const el of root.querySelectorAll('[data-slot]')) out[el.dataset.slot] = el;
  return out;
}
