// Where the page gets quatkit's rigid-motion functions (poses, ScLERP,
// screws, skinning): the package's `quatkit/rigid` entry, its own
// WebAssembly module, loaded only by this import (the single-rotation
// page's `quatkit` holds none of it).

/** Resolves to the rigid-motion functions, or to null when they cannot be loaded (the rigid mode is then offered disabled). */
export async function loadRigidApi() {
  try {
    return await import('quatkit/rigid');
  } catch (error) {
    console.info(`quatkit/rigid could not be loaded: ${error.message}`);
    return null;
  }
}
