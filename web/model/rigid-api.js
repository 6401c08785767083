// Where the page gets quatkit's rigid-motion functions (poses, ScLERP,
// screws, skinning): the package's `quatkit/rigid` entry, its own
// WebAssembly module (the single-rotation page's `quatkit` holds none of it).
import { optionalEntry } from './optional-entry.js';

/** Resolves to the rigid-motion functions, or to null when they cannot be loaded (the rigid mode is then offered disabled). */
export const loadRigidApi = () => optionalEntry('quatkit/rigid', () => import('quatkit/rigid'));
