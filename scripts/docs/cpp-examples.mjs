// Compiles and runs the `@code` examples of the C++ headers
// (scripts/docs/cpp-api.mjs) and compares what each prints on std::cout with
// its `// → ` lines.  All examples go into one program,
// build/docs-examples/cpp/examples.cpp, each in its own function, the body of
// which is the example as written after `using namespace quatkit;` (with
// <quatkit/quatkit.hpp>, <array>, <cmath>, <iostream>, <random> and <vector> included) — `#line` points
// a compiler error at the header line of the example.  Compiled with the
// native build's compiler (g++, C++17, -Wall -Wextra -Werror) and run; the
// examples of the interop headers (quatkit/interop/eigen.hpp, glm.hpp) are
// compiled with them and Debian's Eigen and GLM (the native stage's packages).
//
//   node scripts/docs/cpp-examples.mjs          run them, report, exit 1 on a difference
//   node scripts/docs/cpp-examples.mjs --print  also print what each printed
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { cppExamples, includeDir } from './cpp-api.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const separator = '\u001e'; // a line of its own between two examples' output

/** The program: one function per example, main() runs them in order with a separator line before each. */
export function examplesProgram(examples) {
  // The interop adapters' examples need their header (and its library: Eigen, GLM, Debian's packages).
  const interop = [...new Set(examples.map((ex) => ex.header).filter((h) => h.includes('/interop/')))].sort();
  const parts = ['#include <quatkit/quatkit.hpp>', ...interop.map((h) => `#include <${h}>`), '#include <array>', '#include <cmath>', '#include <iostream>', '#include <random>', '#include <vector>', ''];
  examples.forEach((ex, k) => {
    parts.push(`static void example_${k}() {`, '  using namespace quatkit;', `#line ${ex.line} "${path.join('core/include', ex.header)}"`, ex.code, '}', '');
  });
  // Each example starts with std::cout as a program starts (flags and precision reset).
  parts.push('int main() {', '  const auto flags = std::cout.flags();');
  examples.forEach((ex, k) => parts.push(`  std::cout.flags(flags); std::cout.precision(6); std::cout << "${separator}\\n"; example_${k}(); std::cout.flush();`));
  parts.push('  return 0;', '}', '');
  return parts.join('\n');
}

/** Compiles and runs every example: resolves to [{ ...example, printed, ok }]; throws with the compiler's message if it does not compile. */
export function runCppExamples({ examples = cppExamples(root), dir = path.join(root, 'build', 'docs-examples', 'cpp'), compiler = process.env.CXX || 'g++' } = {}) {
  mkdirSync(dir, { recursive: true });
  const source = path.join(dir, 'examples.cpp');
  const binary = path.join(dir, 'examples');
  writeFileSync(source, examplesProgram(examples));
  // Eigen's headers are in /usr/include/eigen3 (pkg-config eigen3), as system headers (their warnings are not ours).
  const eigen = spawnSync('pkg-config', ['--cflags-only-I', 'eigen3'], { encoding: 'utf8' }).stdout?.trim().replace(/^-I/, '') || '/usr/include/eigen3';
  const flags = ['-std=c++17', '-O1', '-Wall', '-Wextra', '-Werror', `-I${includeDir(root)}`, '-isystem', eigen];
  const compiled = spawnSync(compiler, [...flags, source, '-o', binary], { cwd: root, encoding: 'utf8' });
  if (compiled.status !== 0) throw new Error(`the C++ examples do not compile (${compiler}):\n${compiled.stderr}`);
  const stdout = execFileSync(binary, { encoding: 'utf8', maxBuffer: 64 << 20 });
  const printed = stdout.split(`${separator}\n`).slice(1);
  return examples.map((ex, k) => {
    const text = (printed[k] ?? '').split('\n').map((l) => l.trimEnd()).join('\n').trimEnd();
    return { ...ex, printed: text, ok: text === ex.expected.trimEnd() };
  });
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const print = process.argv.includes('--print');
  const results = runCppExamples();
  for (const r of results) {
    if (!r.ok || print) {
      console.log(`${r.ok ? 'ok  ' : 'FAIL'} ${r.name} (core/include/${r.header}:${r.line})`);
      console.log(r.printed.replace(/^/gm, '    // → '));
    }
  }
  const failed = results.filter((r) => !r.ok).length;
  console.log(`[quatkit] C++ examples: ${results.length - failed} of ${results.length} print what their doc comment says`);
  process.exit(failed ? 1 : 0);
}
