// The -O3 copies of the core's double scalar functions that the batch kernels
// (src/batch_kernels.cpp) call without inlining them, and that the single
// operations call too: from_mat3, angular_distance, from_euler, to_euler and
// the rotation vectors both ways.
//
// Why a file of its own: a template that several objects instantiate is
// linked once, from the first object that has it.  Without this file that is
// an -Oz object of the single operations (matrices.cpp, geometry.cpp,
// euler.cpp …), in which even std::array::operator[] is a call: fromMat3Array
// took 110 ns per element instead of ~40, angularDistancePairs 86 instead of
// ~45 (bench/notes.md).  These explicit instantiations, built -O3 and listed
// right after runtime.cpp in wasm/CMakeLists.txt (so linked before the -Oz
// objects), make the -O3 copies the ones every caller uses.  The results are
// the same bits: wasm has no fused multiply-add and the build forbids FP
// contraction and fast-math (-ffp-contract=off), so -O3 and -Oz evaluate the
// same operations in the same order.  Float forms are not instantiated: the
// single operations are double, and the kernels run float data through the
// double functions.
#include <array>

#include <quatkit/angular_distance.hpp>
#include <quatkit/euler.hpp>
#include <quatkit/from_matrix.hpp>
#include <quatkit/rotation_vector.hpp>

namespace quatkit {
template quaternion<double> from_mat3<double>(const mat3<double>&) noexcept;
template double angular_distance<double>(const quaternion<double>&, const quaternion<double>&) noexcept;
template quaternion<double> from_euler<double>(const std::array<double, 3>&, euler_convention) noexcept;
template euler_angles<double> to_euler<double>(const quaternion<double>&, euler_convention) noexcept;
template quaternion<double> from_rotation_vector<double>(const vec3<double>&) noexcept;
template vec3<double> to_rotation_vector<double>(const quaternion<double>&) noexcept;
}  // namespace quatkit
