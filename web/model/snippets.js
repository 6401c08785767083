// The texts the copy panel offers for a quaternion.  Quaternion components
// are written by quatkit's format() with the shortest text that parses back
// exactly (digits = 0), so a pasted value is the very same double; matrix
// entries and angles by JavaScript's own shortest round-trip text.
//
// Matrices are the user's (context.layout): quatkit's M for column vectors
// (v′ = M v), or its transpose for row vectors (v′ = v M); "row-major" and
// "column-major" then say how that matrix is flattened.  GLSL's mat3(…)
// takes columns; numpy's np.array([[…], …]) rows.
import { inLayout } from './matrix-layout.js';

export const copyFormats = ['wxyz', 'xyzw', 'sheet', 'cpp', 'js', 'matRow', 'matCol', 'glsl', 'numpy', 'euler', 'axisAngle', 'link'];

/** "[w, x, y, z]" */
const wxyz = (qk, q) => qk.format(q, 'array_wxyz');

/**
 * "[x, y, z, w]": the array notation of the quaternion whose components are
 * q's taken in xyzw order (fromWXYZ of toArray(q, 'xyzw')), so the numbers
 * are still formatted by quatkit.
 */
const xyzw = (qk, q) => qk.format(qk.fromWXYZ(qk.toArray(q, 'xyzw')), 'array_wxyz');

const inner = (text) => text.slice(1, -1);
const num = (v) => String(v); // shortest round trip; never "-0" (String(-0) is "0")
const glslFloat = (v) => (Number.isInteger(v) ? `${v}.0` : num(v));
const list = (values, f = num) => values.map(f).join(', ');

/** The 3×3 matrix of q in the user's layout, as rows. */
function rows(qk, q, layout) {
  const m = inLayout(qk.toMat3(q), 3, layout); // column-major
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 3 + r]));
}

/**
 * `context`: { layout: 'column' | 'row', seq: Euler sequence, unit: 'deg' | 'rad',
 * toUnit(rad) → angle in unit, link: the page's URL }.
 */
export function snippet(qk, q, kind, context = {}) {
  const { layout = 'column', seq = 'ZYX', unit = 'rad', toUnit = (a) => a, link = '' } = context;
  const unitName = unit === 'deg' ? 'degrees' : 'radians';
  switch (kind) {
    case 'wxyz':
      return wxyz(qk, q);
    case 'xyzw':
      return xyzw(qk, q);
    case 'sheet':
      return qk.format(q, 'sheet');
    case 'cpp':
      return [
        '#include <quatkit/quatkit.hpp>',
        '',
        `// ${qk.format(q, 'sheet')}`,
        `const quatkit::quatd q = quatkit::quatd::from_wxyz(${inner(wxyz(qk, q))});`,
        'const quatkit::mat3d m = quatkit::to_mat3(q);  // M_q, column-major',
      ].join('\n');
    case 'js':
      return [
        "import { createQuatkit } from 'quatkit';",
        '',
        'const qk = await createQuatkit();',
        `const q = qk.fromWXYZ(${wxyz(qk, q)}); // ${qk.format(q, 'sheet')}`,
        'const m = qk.toMat3(q); // M_q, column-major',
      ].join('\n');
    case 'matRow':
      return `[${list(rows(qk, q, layout).flat())}]`;
    case 'matCol': {
      const r = rows(qk, q, layout);
      return `[${list([0, 1, 2].flatMap((c) => r.map((row) => row[c])))}]`;
    }
    case 'glsl': {
      const r = rows(qk, q, layout);
      return `mat3(${list([0, 1, 2].flatMap((c) => r.map((row) => row[c])), glslFloat)}) // columns`;
    }
    case 'numpy':
      return `np.array([${rows(qk, q, layout).map((row) => `[${list(row)}]`).join(', ')}])`;
    case 'euler': {
      const e = qk.toEuler(q, seq);
      const kindName = seq === seq.toUpperCase() ? 'intrinsic' : 'extrinsic';
      return `[${list(e.angles.map(toUnit))}] // ${seq} (${kindName}), ${unitName}`;
    }
    case 'axisAngle': {
      const aa = qk.toAxisAngle(q);
      return `{ axis: [${list([aa.axis.x, aa.axis.y, aa.axis.z])}], angle: ${num(toUnit(aa.angle))} } // ${unitName}`;
    }
    case 'link':
      return link;
    default:
      throw new RangeError(`snippet: unknown format ${kind}`);
  }
}
