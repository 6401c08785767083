// An entry of the package the page can do without (quatkit/motion,
// quatkit/rigid: the modes' functions, each its own WebAssembly module): its
// exports, or null when it cannot be loaded — the mode is then offered
// disabled and the rest of the page works as before.
export async function optionalEntry(name, load) {
  try {
    return await load();
  } catch (error) {
    console.info(`${name} could not be loaded: ${error.message}`);
    return null;
  }
}
