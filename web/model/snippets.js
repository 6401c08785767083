// The texts the copy panel offers for a quaternion.  Every number is
// written by quatkit's format() with the shortest text that parses back
// exactly (digits = 0), so a pasted value is the very same double.

export const copyFormats = ['wxyz', 'xyzw', 'sheet', 'cpp', 'js'];

/** "[w, x, y, z]" */
const wxyz = (qk, q) => qk.format(q, 'array_wxyz');

/**
 * "[x, y, z, w]": the array notation of the quaternion whose components are
 * q's taken in xyzw order (fromWXYZ of toArray(q, 'xyzw')), so the numbers
 * are still formatted by quatkit.
 */
const xyzw = (qk, q) => qk.format(qk.fromWXYZ(qk.toArray(q, 'xyzw')), 'array_wxyz');

const inner = (text) => text.slice(1, -1);

export function snippet(qk, q, kind) {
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
    default:
      throw new RangeError(`snippet: unknown format ${kind}`);
  }
}
