// `quatkit/create`: the loader alone (nothing is loaded on import); the types
// are the main entry's (quatkit.d.ts).
export { createQuatkit, QuatkitError, simdSupported, default } from './quatkit.js';
export type * from './quatkit.js';
