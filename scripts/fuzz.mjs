// The libFuzzer targets of tests/fuzz (clang++, -fsanitize=fuzzer,address,undefined),
// built in build/fuzz and run one after the other from the committed seed corpus.
//
//   node scripts/fuzz.mjs                      every target 8 s (the smoke run of `npm test`)
//   node scripts/fuzz.mjs --seconds 600        every target 10 minutes
//   node scripts/fuzz.mjs --seconds 600 text_parse exp_log    only those targets
//   node scripts/fuzz.mjs --write-corpus       regenerate tests/fuzz/corpus with make_corpus
//
// Before fuzzing, the committed corpus is checked against make_corpus's
// output (the seeds are the project's own output, not hand-made files).
// New inputs libFuzzer finds go to build/fuzz/corpus/<target> (never into the
// sources); a crash or broken invariant leaves its reproducer in
// build/fuzz/artifacts/<target>/ and fails the run (exit 1).
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { pathToFileURL } from 'node:url';
import { exitOnBuildFailure, root, runBuildStep, runOrExit } from './native.mjs';

export const fuzzTargets = ['text_parse', 'text_format', 'from_matrix', 'euler', 'exp_log', 'batch', 'mean_align', 'magnitudes', 'motion'];
const buildDir = path.join('build', 'fuzz');
const seedDir = path.join('tests', 'fuzz', 'corpus');

/** Configures (first time only) and builds build/fuzz; throws a BuildFailure when either fails. */
export function buildFuzz() {
  if (!existsSync(path.join(root, buildDir, 'CMakeCache.txt'))) {
    runBuildStep('cmake', ['-S', '.', '-B', buildDir, '-DCMAKE_BUILD_TYPE=RelWithDebInfo', '-DCMAKE_CXX_COMPILER=clang++',
      '-DQUATKIT_FUZZ=ON', '-DQUATKIT_BUILD_TESTS=OFF', '-DQUATKIT_INSTALL=OFF']);
  }
  runBuildStep('cmake', ['--build', buildDir, '--parallel', '2']);
}

const exe = (name) => path.join(root, buildDir, 'tests', 'fuzz', name);

/** Files of a corpus tree, as "target/seed" → contents. */
function corpusFiles(dir) {
  const files = new Map();
  if (!existsSync(dir)) return files;
  for (const target of readdirSync(dir)) {
    for (const seed of readdirSync(path.join(dir, target))) files.set(`${target}/${seed}`, readFileSync(path.join(dir, target, seed)));
  }
  return files;
}

/** Differences between the committed corpus and make_corpus's output (empty when they agree). */
export function corpusDrift() {
  const fresh = path.join(root, buildDir, 'corpus-check');
  rmSync(fresh, { recursive: true, force: true });
  runOrExit(exe('make_corpus'), [fresh]);
  const want = corpusFiles(fresh), have = corpusFiles(path.join(root, seedDir));
  const drift = [];
  for (const [name, bytes] of want) if (!have.has(name) || !have.get(name).equals(bytes)) drift.push(`${name} (missing or different)`);
  for (const name of have.keys()) if (!want.has(name)) drift.push(`${name} (not made by make_corpus)`);
  return drift;
}

/** Runs one target for `seconds`; returns { target, status, runs, seconds }. */
function fuzzOne(target, seconds) {
  const work = path.join(root, buildDir, 'corpus', target);
  const artifacts = path.join(root, buildDir, 'artifacts', target);
  mkdirSync(work, { recursive: true });
  mkdirSync(artifacts, { recursive: true });
  console.log(`\n[quatkit] fuzz_${target}: ${seconds} s`);
  const started = Date.now();
  // The first directory receives new inputs; the seeds are only read.
  const r = spawnSync(exe(`fuzz_${target}`), [
    `-max_total_time=${seconds}`, '-timeout=10', '-rss_limit_mb=2048', '-print_final_stats=1',
    `-artifact_prefix=${artifacts}${path.sep}`, work, path.join(root, seedDir, target),
  ], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.error) throw r.error;
  const log = r.stderr;
  const runs = Number(/stat::number_of_executed_units:\s*(\d+)/.exec(log)?.[1] ?? 0);
  if (r.status !== 0) process.stderr.write(log.split('\n').slice(-60).join('\n'));
  else console.log(log.split('\n').filter((l) => /^(#\d+\s+DONE|stat::)/.test(l)).join('\n'));
  return { target, status: r.status ?? 1, runs, seconds: (Date.now() - started) / 1000 };
}

/** Builds (unless `build` is false: the caller did), checks the corpus, fuzzes each target; returns 0 when all pass. */
export function fuzz({ seconds = 8, targets = fuzzTargets, build = true } = {}) {
  if (build) buildFuzz();
  const drift = corpusDrift();
  if (drift.length > 0) {
    console.error(`[quatkit] tests/fuzz/corpus is not make_corpus's output:\n  ${drift.join('\n  ')}\n` +
      'Regenerate it with `node scripts/fuzz.mjs --write-corpus` and commit it.');
    return 1;
  }
  const results = targets.map((t) => fuzzOne(t, seconds));
  console.log('\n[quatkit] fuzz summary');
  for (const r of results) {
    console.log(`  fuzz_${r.target.padEnd(12)} ${r.status === 0 ? 'ok    ' : 'FAILED'} ${String(r.runs).padStart(10)} inputs in ${r.seconds.toFixed(1)} s`);
  }
  return results.every((r) => r.status === 0) ? 0 : 1;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const args = process.argv.slice(2);
  let seconds = 8;
  const targets = [];
  let writeCorpus = false;
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === '--seconds') seconds = Number(args[++i]);
    else if (args[i] === '--write-corpus') writeCorpus = true;
    else if (fuzzTargets.includes(args[i])) targets.push(args[i]);
    else {
      console.error(`usage: node scripts/fuzz.mjs [--seconds N] [--write-corpus] [${fuzzTargets.join(' | ')} ...]`);
      process.exit(2);
    }
  }
  if (!(Number.isInteger(seconds) && seconds > 0)) {
    console.error('[quatkit] --seconds must be a positive integer');
    process.exit(2);
  }
  if (writeCorpus) {
    await exitOnBuildFailure(buildFuzz);
    rmSync(path.join(root, seedDir), { recursive: true, force: true });
    runOrExit(exe('make_corpus'), [path.join(root, seedDir)]);
    process.exit(0);
  }
  process.exit(await exitOnBuildFailure(() => fuzz({ seconds, targets: targets.length > 0 ? targets : fuzzTargets })));
}
