// Runs the stages of `npm test` (scripts/test.mjs) in order: each builds what
// it needs, then runs its suite.  A build that fails stops its stage — the
// suite does not run on what an older build left behind — and every later
// stage that needs the same build; the other stages still run, and the run
// ends with the list of what failed.
import { BuildFailure } from './native.mjs';

/**
 * A stage: `builds` names the builds it needs, in order (each built once per
 * run and shared by the stages that name it); `test()` runs its suite and
 * returns an exit status (or a promise of one).
 * @typedef {{ builds: string[], test: () => number | Promise<number> }} Stage
 */

/**
 * @param {string[]} names the stages to run, in order
 * @param {Record<string, Stage>} stages
 * @param {Record<string, () => unknown>} builds each build by name; throws a BuildFailure when it fails
 * @param {(message: string) => void} [report]
 * @returns {Promise<string[]>} the failed stages, each as "name" (suite) or "name (build X)"
 */
export async function runStages(names, stages, builds, report = (message) => console.error(message)) {
  const outcome = new Map(); // build name → null (built) or the error
  const failures = [];
  for (const name of names) {
    const stage = stages[name];
    let broken = null;
    for (const build of stage.builds) {
      if (!outcome.has(build)) {
        try {
          await builds[build]();
          outcome.set(build, null);
        } catch (error) {
          if (!(error instanceof BuildFailure)) throw error;
          outcome.set(build, error);
        }
      }
      if (outcome.get(build) !== null) {
        broken = build;
        break;
      }
    }
    if (broken !== null) {
      report(`[quatkit] ${name}: not run, the ${broken} build failed (${outcome.get(broken).message})`);
      failures.push(`${name} (build ${broken})`);
      continue;
    }
    if ((await stage.test()) !== 0) failures.push(name);
  }
  return failures;
}
