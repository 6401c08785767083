// Line breaks for a bundle minified onto one line (run by wasm/bundle.mjs).
//
// Whitespace costs the gzipped download 1.8 KB (indentation and the spaces
// around operators), but one line of 44 KB is what Node prints when an
// uncaught error is thrown from it.  So the bundle is minified without
// whitespace and then broken before every statement (of a program, block,
// function body, switch case or static block), class member, declarator and
// object property — the positions where a line break cannot change what the
// code means (no restricted production: it never follows `return`, `throw`,
// `break`, `continue`, `yield`, a postfix operator or precedes `=>`, and it
// never ends a line where a `;` would be inserted), and never inside
// a string, template or regular expression, since the breaks are taken from
// the parsed program, not from the text.  The source map is rewritten to the
// moved positions.
import { parseAst } from 'rolldown/parseAst';

/** Start offsets (UTF-16) before which a break goes (see above), not already at a line start. */
function breakPoints(code) {
  const points = [];
  const visit = (node) => {
    if (Array.isArray(node)) {
      for (const child of node) visit(child);
      return;
    }
    if (node === null || typeof node !== 'object') return;
    const lists =
      node.type === 'Program' || node.type === 'BlockStatement' || node.type === 'StaticBlock' || node.type === 'ClassBody'
        ? [node.body]
        : node.type === 'SwitchCase'
          ? [node.consequent]
          : node.type === 'VariableDeclaration'
            ? [node.declarations.slice(1)] // not between `let` and its first name
            : node.type === 'ObjectExpression'
              ? [node.properties]
              : [];
    for (const list of lists) for (const statement of list) if (statement.start > 0 && code[statement.start - 1] !== '\n') points.push(statement.start);
    for (const key in node) if (key !== 'type' && key !== 'start' && key !== 'end') visit(node[key]);
  };
  visit(parseAst(code));
  return [...new Set(points)].sort((a, b) => a - b);
}

const digits = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** The base-64 VLQ numbers of one segment of a source map's `mappings`. */
function decodeSegment(text) {
  const values = [];
  let value = 0;
  let shift = 0;
  for (const ch of text) {
    const digit = digits.indexOf(ch);
    if (digit < 0) throw new Error(`line_breaks: "${ch}" in a source map's mappings`);
    value += (digit & 31) << shift;
    if (digit & 32) shift += 5;
    else {
      values.push(value & 1 ? -(value >>> 1) : value >>> 1);
      value = 0;
      shift = 0;
    }
  }
  return values;
}

function encodeValue(n) {
  let v = n < 0 ? (-n << 1) | 1 : n << 1;
  let out = '';
  do {
    let digit = v & 31;
    v >>>= 5;
    if (v > 0) digit |= 32;
    out += digits[digit];
  } while (v > 0);
  return out;
}

/**
 * Breaks `code`'s lines at its statements; `map` (a source map object for
 * `code`, or undefined) is returned for the new text.
 */
export function breakLines(code, map) {
  const points = breakPoints(code);
  let text = '';
  let from = 0;
  for (const p of points) {
    text += code.slice(from, p) + '\n';
    from = p;
  }
  text += code.slice(from);
  if (map === undefined) return { code: text, map };

  // Old (line, column) → offset → offset + breaks before it → new (line, column).
  const lineStarts = [0];
  for (let i = 0; i < code.length; ++i) if (code[i] === '\n') lineStarts.push(i + 1);
  const newLineStarts = [0];
  for (let i = 0; i < text.length; ++i) if (text[i] === '\n') newLineStarts.push(i + 1);
  const movedBy = (offset) => {
    let lo = 0;
    let hi = points.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (points[mid] <= offset) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const lineOf = (offset) => {
    let lo = 0;
    let hi = newLineStarts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (newLineStarts[mid] <= offset) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  // Segments with absolute fields; the generated position moved.
  const lines = newLineStarts.map(() => []);
  let source = 0;
  let sourceLine = 0;
  let sourceColumn = 0;
  let name = 0;
  map.mappings.split(';').forEach((group, line) => {
    let column = 0;
    for (const segment of group.split(',')) {
      if (segment === '') continue;
      const v = decodeSegment(segment);
      column += v[0];
      const offset = lineStarts[line] + column;
      const moved = offset + movedBy(offset);
      const newLine = lineOf(moved);
      const out = [moved - newLineStarts[newLine]];
      if (v.length >= 4) {
        source += v[1];
        sourceLine += v[2];
        sourceColumn += v[3];
        out.push(source, sourceLine, sourceColumn);
        if (v.length === 5) {
          name += v[4];
          out.push(name);
        }
      }
      lines[newLine].push(out);
    }
  });
  // Re-encoded relative to the previous segment (columns per line, the rest across lines).
  let prev = [0, 0, 0, 0];
  const mappings = lines
    .map((segments) => {
      let column = 0;
      return segments
        .sort((a, b) => a[0] - b[0])
        .map((s) => {
          let out = encodeValue(s[0] - column);
          column = s[0];
          if (s.length >= 4) {
            out += encodeValue(s[1] - prev[0]) + encodeValue(s[2] - prev[1]) + encodeValue(s[3] - prev[2]);
            prev = [s[1], s[2], s[3], prev[3]];
            if (s.length === 5) {
              out += encodeValue(s[4] - prev[3]);
              prev[3] = s[4];
            }
          }
          return out;
        })
        .join(',');
    })
    .join(';');
  return { code: text, map: { ...map, mappings } };
}
