// Where the bytes of the .wasm go: code-section bytes per function, grouped by
// origin (our hot batch kernels, our cold exports, the C library, …).
//   node scripts/wasm-size-report.mjs [file.wasm] [--top N] [--group NAME]
// Without a file it builds build/wasm-size (the package's build with
// --profiling-funcs, so the name section says which function is which; the
// code is the same as dist/'s) and reports its SIMD module.  A module without
// names (dist/'s) gets the section table only.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync, constants } from 'node:zlib';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at < 0 ? fallback : args.splice(at, 2)[1];
};
const top = Number(option('--top', '25'));
const onlyGroup = option('--group', null);
const matching = option('--match', null);

function buildWithNames() {
  const dir = path.join(root, 'build', 'wasm-size');
  const env = { ...process.env, NODE_PATH: [process.env.NODE_PATH, '/usr/share/nodejs'].filter(Boolean).join(path.delimiter) };
  if (!existsSync(path.join(dir, 'CMakeCache.txt'))) {
    execFileSync('emcmake', ['cmake', '-S', root, '-B', dir, '-DCMAKE_BUILD_TYPE=Release', `-DQUATKIT_WASM_DIST=${path.join(dir, 'dist')}`,
      '-DCMAKE_EXE_LINKER_FLAGS=--profiling-funcs'], { env, stdio: ['ignore', 'ignore', 'inherit'] });
  }
  execFileSync('cmake', ['--build', dir, '-j2', '--target', 'quatkit_simd'], { env, stdio: ['ignore', 'ignore', 'inherit'] });
  return path.join(dir, 'dist', 'quatkit_simd.wasm');
}

const file = args[0] ?? buildWithNames();
const bytes = readFileSync(file);
const gz = (buffer) => gzipSync(buffer, { level: constants.Z_BEST_COMPRESSION }).length;

let at = 8;
const u32 = () => {
  let result = 0;
  let shift = 0;
  for (;;) {
    const byte = bytes[at++];
    result += (byte & 0x7f) * 2 ** shift;
    shift += 7;
    if ((byte & 0x80) === 0) return result;
  }
};
const name = () => {
  const length = u32();
  const text = bytes.toString('utf8', at, at + length);
  at += length;
  return text;
};

const sectionNames = ['custom', 'type', 'import', 'function', 'table', 'memory', 'global', 'export', 'start', 'element', 'code', 'data', 'datacount'];
const sections = [];
let importedFunctions = 0;
const bodies = []; // [start, end) of each defined function's body
const functionNames = new Map();
const exportNames = new Map();
while (at < bytes.length) {
  const id = bytes[at++];
  const size = u32();
  const start = at;
  const end = start + size;
  let label = sectionNames[id] ?? `#${id}`;
  if (id === 0) {
    label = `custom "${name()}"`;
    if (label === 'custom "name"') {
      while (at < end) {
        const kind = bytes[at++];
        const length = u32();
        const next = at + length;
        if (kind === 1) {
          for (let count = u32(); count > 0; count--) functionNames.set(u32(), name());
        }
        at = next;
      }
    }
  } else if (id === 2) {
    for (let count = u32(); count > 0; count--) {
      name();
      name();
      const kind = bytes[at++];
      if (kind === 0) {
        u32();
        importedFunctions++;
      } else if (kind === 1) {
        at++;
        const flags = u32();
        u32();
        if (flags & 1) u32();
      } else if (kind === 2) {
        const flags = u32();
        u32();
        if (flags & 1) u32();
      } else {
        at += 2;
      }
    }
  } else if (id === 7) {
    for (let count = u32(); count > 0; count--) {
      const exported = name();
      const kind = bytes[at++];
      const index = u32();
      if (kind === 0) exportNames.set(index, exported);
    }
  } else if (id === 10) {
    for (let count = u32(); count > 0; count--) {
      const length = u32();
      bodies.push([at, at + length]);
      at += length;
    }
  }
  sections.push({ label, size, gz: gz(bytes.subarray(start, end)) });
  at = end;
}

const kb = (n) => `${(n / 1000).toFixed(1)} KB`;
console.log(`${path.relative(process.cwd(), file)}: ${kb(bytes.length)} raw, ${kb(gz(bytes))} gzip -9`);
for (const { label, size, gz: packed } of sections) console.log(`  section ${label.padEnd(24)} ${String(size).padStart(7)} B  (${packed} B gz alone)`);

if (functionNames.size === 0) {
  console.log('no name section: build with --profiling-funcs (run this script without a file) for the per-function list');
  process.exit(0);
}

// Names in the name section are the linker's symbols: demangle C++ ones.
const mangled = bodies.map((_, i) => functionNames.get(i + importedFunctions) ?? exportNames.get(i + importedFunctions) ?? `#${i}`);
let demangled = mangled;
try {
  demangled = execFileSync('llvm-cxxfilt', [], { input: mangled.join('\n'), maxBuffer: 1 << 26 }).toString().split('\n');
} catch {
  /* names stay mangled */
}

// Which origin a function has: its export name (our raw exports start with qk_)
// and the names of the C library and the core.
const libc = /^(fma|claim_more_memory|attempt_allocate|v?f?s?n?printf|.*printf_core|pop_arg|fmt_[a-z]+|pad|out|getint|__?strtod|strto[a-z]*|__floatscan|decfloat|hexfloat|scanexp|__shgetc|__shlim|__intscan|__uflow|__toread|__lockfile|__unlockfile|__towrite|__fwritex|memchr|strnlen|strlen|memcpy|memset|memmove|memcmp|wcrtomb|wctomb|frexp|copysignl?|scalbnl?|fmodl?|__(ashl|ashr|lshr|mul|div|add|sub|fix|float|trunc|extend|eq|ne|lt|le|gt|ge|unord|cmp)[a-z0-9]+|sn_write|__stdio_[a-z]+|__errno_location|__lctrans.*|__signbitl|__fpclassifyl|fmt_fp|__emscripten_stdout_.*|dummy|isdigit|emscripten_.*|sbrk|.*malloc.*|free|.*emmalloc.*|__wasm_.*|stack.*|_emscripten_.*|__lock|__unlock|__ofl.*|fflush|__stdio_exit|__original_main|main|std::__2::.*|operator new.*|operator delete.*|abort|__cxa.*|__cxx.*)$/;
const libm = /^(sin|cos|tan|asin|acos|atan|atan2|sqrt|exp|expm1|log|log1p|log2|log10|pow|hypot|cbrt|sinh|cosh|tanh|asinh|acosh|atanh|__sin|__cos|__tan|__rem_pio2.*|__expo2|__math_.*|nextafter|ldexp|fabs|floor|ceil|round|trunc|fmin|fmax|modf|remainder|rint|lrint)f?$/;
const group = (i) => {
  const symbol = demangled[i];
  const exported = mangled[i];  // the name section: the export names are minified
  if (/^qk_\w+_(f32|f64)$/.test(exported) || /with_layout|slerp_block|first_non_finite|any_above|scanned/.test(symbol)) return 'batch kernels (-O3)';
  if (exported.startsWith('qk_')) return 'our other exports';
  if (/quatkit::.*(format|parse|text|to_chars|from_chars|shortest|decimal|big_natural|write_|read_|candidate|reads_back)/i.test(symbol)) return 'core: text';
  if (/quatkit::/.test(symbol)) return 'core: other';
  if (libm.test(symbol)) return 'libm';
  if (/^std::__2::/.test(symbol)) return 'libc++ (std::string)';
  if (libc.test(symbol)) return 'libc, malloc, runtime';
  return 'other';
};

const functions = bodies.map(([start, end], i) => ({ i, name: demangled[i], size: end - start, group: group(i), body: bytes.subarray(start, end) }));
const groups = new Map();
for (const f of functions) {
  const g = groups.get(f.group) ?? { size: 0, count: 0, parts: [] };
  g.size += f.size;
  g.count++;
  g.parts.push(f.body);
  groups.set(f.group, g);
}
const codeTotal = functions.reduce((sum, f) => sum + f.size, 0);
// What removing some functions would save, gzipped: the code section's bodies
// gzipped together with and without them (the marginal cost, which counts
// what they share with the rest).
const allBodies = gz(Buffer.concat(functions.map((f) => f.body)));
const without = (drop) => allBodies - gz(Buffer.concat(functions.filter((f) => !drop(f)).map((f) => f.body)));
console.log(`\ncode section by origin (${functions.length} functions, ${kb(codeTotal)}; "gz": what the code section's gzip would lose without them):`);
for (const [label, g] of [...groups].sort((a, b) => b[1].size - a[1].size)) {
  console.log(`  ${label.padEnd(24)} ${String(g.size).padStart(7)} B  ${String(g.count).padStart(4)} functions  ${String(without((f) => f.group === label)).padStart(6)} B gz`);
}
if (matching !== null) {
  const re = new RegExp(matching);
  const hits = functions.filter((f) => re.test(f.name));
  console.log(`\n/${matching}/: ${hits.length} functions, ${hits.reduce((sum, f) => sum + f.size, 0)} B, ${without((f) => re.test(f.name))} B of the code's gzip`);
}
const shown = functions.filter((f) => onlyGroup === null || f.group === onlyGroup).sort((a, b) => b.size - a.size).slice(0, top);
console.log(`\nlargest ${shown.length} functions${onlyGroup ? ` of "${onlyGroup}"` : ''}:`);
for (const f of shown) console.log(`  ${String(f.size).padStart(6)} B  ${f.group.padEnd(22)} ${f.name.length > 140 ? `${f.name.slice(0, 140)}…` : f.name}`);
