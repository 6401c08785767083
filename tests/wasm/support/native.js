// Drives tests/wasm/native_reference (the core compiled natively by g++):
// encodes requests in its line protocol, runs it once on a whole list of
// requests, and decodes the answers.  See native_reference.cpp for the protocol.
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { bitsOf, bitsOf32, fromBits } from './close.js';

/** Where `npm test`'s native build puts the program (QUATKIT_NATIVE_REFERENCE overrides it). */
export const nativeReferencePath =
  process.env.QUATKIT_NATIVE_REFERENCE ??
  fileURLToPath(new URL('../../../build/native/tests/wasm/native_reference', import.meta.url));
export const nativeReferenceExists = existsSync(nativeReferencePath);

// ---- tokens ----
/** A double, exactly (its bits). */
export const D = (x) => `d${bitsOf(x)}`;
/** A float: the double rounded to float, exactly. */
export const F = (x) => `f${bitsOf32(x)}`;
export const I = (n) => `i${n}`;
export const S = (text) => `s${Buffer.from(text, 'utf8').toString('hex')}`;
export const Q = (q) => [q.w, q.x, q.y, q.z].map(D).join(' ');
export const V = (v) => (Array.isArray(v) ? v : [v.x, v.y, v.z]).map(D).join(' ');
export const list = (xs, token = D) => Array.from(xs, token).join(' ');

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
function decodeToken(t) {
  switch (t[0]) {
    case 'd':
      return fromBits(t.slice(1));
    case 'f':
      u32[0] = Number.parseInt(t.slice(1), 16);
      return f32[0];
    case 'i':
      return Number(t.slice(1));
    case 's':
      return Buffer.from(t.slice(1), 'hex').toString('utf8');
    default:
      throw new Error(`native_reference: unexpected token ${t}`);
  }
}

/**
 * Runs the native program on `requests` (lines) and returns one answer per
 * request: an array of values, or { error: code } for an `err` answer.
 */
export function runNative(requests) {
  const r = spawnSync(nativeReferencePath, [], {
    input: requests.join('\n') + '\n',
    encoding: 'utf8',
    maxBuffer: 1 << 30,
  });
  if (r.error) throw r.error;
  const lines = r.stdout.split('\n');
  if (lines.at(-1) === '') lines.pop();
  if (lines.length !== requests.length) {
    throw new Error(`native_reference answered ${lines.length} lines for ${requests.length} requests (exit ${r.status}): ${r.stderr}`);
  }
  return lines.map((line, k) => {
    const tokens = line.split(' ');
    if (tokens[0] === 'ok') return tokens.slice(1).map(decodeToken);
    if (tokens[0] === 'err') return { error: tokens[1] };
    throw new Error(`native_reference could not evaluate request ${k} (${requests[k].slice(0, 80)}): ${line}`);
  });
}
