// Argument checks shared by every wrapper.  Each check names the function
// and the argument, so a message reads "multiply: `b.w` must be a finite number, got NaN".

function describe(value) {
  if (value === null) return 'null';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 20 ? value.slice(0, 20) + '…' : value)}`;
  return typeof value === 'object' ? (value.constructor?.name ?? 'an object') : typeof value;
}

/** Throws unless `value` is a finite number. */
export function number(fn, name, value) {
  if (typeof value !== 'number') throw new TypeError(`${fn}: \`${name}\` must be a number, got ${describe(value)}`);
  if (!Number.isFinite(value)) throw new RangeError(`${fn}: \`${name}\` must be finite, got ${value}`);
  return value;
}

/** Throws unless `q` is a {w, x, y, z} object of finite numbers. */
export function quaternion(fn, name, q) {
  if (typeof q !== 'object' || q === null || Array.isArray(q) || ArrayBuffer.isView(q)) {
    throw new TypeError(
      `${fn}: \`${name}\` must be a quaternion {w, x, y, z}` +
        (Array.isArray(q) || ArrayBuffer.isView(q) ? ' (for arrays, say the order: fromWXYZ or fromXYZW)' : '') +
        `, got ${describe(q)}`,
    );
  }
  number(fn, `${name}.w`, q.w);
  number(fn, `${name}.x`, q.x);
  number(fn, `${name}.y`, q.y);
  number(fn, `${name}.z`, q.z);
  return q;
}

/** Throws unless `v` is {x, y, z} or [x, y, z] of finite numbers. */
export function vector(fn, name, v) {
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    if (v.length !== 3) throw new RangeError(`${fn}: \`${name}\` must have 3 components, got ${v.length}`);
    for (let i = 0; i < 3; ++i) number(fn, `${name}[${i}]`, v[i]);
    return v;
  }
  if (typeof v !== 'object' || v === null) throw new TypeError(`${fn}: \`${name}\` must be a vector {x, y, z} or [x, y, z], got ${describe(v)}`);
  number(fn, `${name}.x`, v.x);
  number(fn, `${name}.y`, v.y);
  number(fn, `${name}.z`, v.z);
  return v;
}

export { describe };
