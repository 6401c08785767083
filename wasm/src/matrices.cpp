// Raw exports: quaternion ↔ matrix (quatkit/to_matrix.hpp, from_matrix.hpp)
// and the matrix measures of matrix.hpp.  Matrices arrive as 9 or 16
// doubles in column-major order (the storage order of mat3 / mat4).
#include <emscripten/emscripten.h>

#include <quatkit/from_matrix.hpp>
#include <quatkit/matrix.hpp>
#include <quatkit/to_matrix.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

#define MAT3(p) double p##0, double p##1, double p##2, double p##3, double p##4, double p##5, double p##6, double p##7, double p##8
#define M3_(p) M3::from_column_major({p##0, p##1, p##2, p##3, p##4, p##5, p##6, p##7, p##8})

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_to_mat3(QUAT(q)) { return store_finite(qk::to_mat3(Q_(q)), "to_mat3: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_to_mat3_normalized(QUAT(q)) {
  return store_finite(qk::to_mat3_normalized(Q_(q)), "to_mat3_normalized: the result is not finite");
}
EMSCRIPTEN_KEEPALIVE int qk_to_mat4(QUAT(q), VEC(t)) { return store_finite(qk::to_mat4(Q_(q), V_(t)), "to_mat4: the result overflows"); }

/// tol NaN: the core's default tolerance (√ε).
EMSCRIPTEN_KEEPALIVE int qk_from_mat3(MAT3(m), double tol) {
  return store_result(tol == tol ? qk::try_from_mat3(M3_(m), tol) : qk::try_from_mat3(M3_(m)));
}
EMSCRIPTEN_KEEPALIVE int qk_from_mat3_orthogonalized(MAT3(m)) { return store_result(qk::try_from_mat3_orthogonalized(M3_(m))); }
/// All sixteen entries (the core reads the upper-left 3×3 block), tol as above.
EMSCRIPTEN_KEEPALIVE int qk_from_mat4(MAT3(m), double m9, double m10, double m11, double m12, double m13, double m14,
                                      double m15, double tol) {
  const M4 m = M4::from_column_major({m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15});
  return store_result(tol == tol ? qk::try_from_mat4(m, tol) : qk::try_from_mat4(m));
}

EMSCRIPTEN_KEEPALIVE int qk_orthogonality_error(MAT3(m)) {
  return store_finite(qk::orthogonality_error(M3_(m)), "orthogonality_error: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_determinant(MAT3(m)) { return store_finite(qk::determinant(M3_(m)), "determinant: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_is_rotation(MAT3(m), double tol) { return qk::is_rotation(M3_(m), tol); }

}  // extern "C"
