// `quatkit/create`: the loader alone (nothing is loaded on import).  The
// declarations are the main entry's (quatkit.d.ts): the API's types come from
// there too (`import type { Quat } from 'quatkit'` loads nothing).
export { createQuatkit, QuatkitError, simdSupported, default } from './quatkit.js';
export type { Quatkit } from './quatkit.js';
