// The stage runner of `npm test` (scripts/stages.mjs): a failed build stops
// the stages that need it — their suites never run on what an older build
// left — while the other stages still run; and a real CMake build that fails
// after an earlier success (its old executable still on disk) is such a
// failure.  Needs cmake, make and g++ (the native stage's packages).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { BuildFailure, run, runBuildStep } from '../../scripts/native.mjs';
import { runStages } from '../../scripts/stages.mjs';

test('a failed build skips the suites of every stage that needs it, the others run, each build is tried once', async () => {
  const attempts = [];
  const ran = [];
  const builds = {
    good: () => attempts.push('good'),
    broken: () => {
      attempts.push('broken');
      throw new BuildFailure('build step failed (exit 2): make');
    },
  };
  const stage = (name, needs, status = 0) => ({ builds: needs, test: () => (ran.push(name), status) });
  const stages = {
    first: stage('first', ['good']),
    second: stage('second', ['good', 'broken']),
    third: stage('third', ['broken']),
    fourth: stage('fourth', ['good'], 1),
    fifth: stage('fifth', []),
  };
  const reports = [];
  const failures = await runStages(Object.keys(stages), stages, builds, (m) => reports.push(m));
  assert.deepEqual(ran, ['first', 'fourth', 'fifth'], 'no suite runs after its build failed');
  assert.deepEqual(failures, ['second (build broken)', 'third (build broken)', 'fourth']);
  assert.deepEqual(attempts, ['good', 'broken'], 'each build once per run, shared by the stages that need it');
  assert.equal(reports.length, 2);
  assert.match(reports[0], /second: not run, the broken build failed \(build step failed \(exit 2\): make\)/);
});

test('an error that is not a failed build is not taken for one', async () => {
  const stages = { only: { builds: ['buggy'], test: () => 0 } };
  const builds = { buggy: () => { throw new TypeError('a bug in the build script'); } };
  await assert.rejects(runStages(['only'], stages, builds, () => {}), TypeError);
});

test('a CMake build that fails after a success stops its stage: the old executable is left, and not run', async (t) => {
  const work = await mkdtemp(path.join(os.tmpdir(), 'quatkit-stage-'));
  t.after(() => rm(work, { recursive: true, force: true }));
  const source = path.join(work, 'src');
  const binary = path.join(work, 'build');
  await mkdir(source);
  await writeFile(path.join(source, 'CMakeLists.txt'), 'cmake_minimum_required(VERSION 3.16)\nproject(stale CXX)\nadd_executable(probe probe.cpp)\n');
  await writeFile(path.join(source, 'probe.cpp'), 'int main() { return 0; }\n');
  const quiet = { stdio: 'ignore' };
  const build = () => {
    if (!existsSync(path.join(binary, 'CMakeCache.txt'))) runBuildStep('cmake', ['-S', source, '-B', binary], quiet);
    runBuildStep('cmake', ['--build', binary], quiet);
  };
  build();
  const probe = path.join(binary, 'probe');
  assert.ok(existsSync(probe), 'the first build made the executable');

  await writeFile(path.join(source, 'probe.cpp'), 'int main() { return this_does_not_compile; }\n');
  assert.throws(build, BuildFailure);
  assert.ok(existsSync(probe), 'the old executable is still there: running it would test the old source');

  let ran = false;
  const failures = await runStages(['probe'], { probe: { builds: ['probe'], test: () => ((ran = true), run(probe, [], quiet)) } }, { probe: build }, () => {});
  assert.equal(ran, false, 'the stale executable was not run');
  assert.deepEqual(failures, ['probe (build probe)']);
});
