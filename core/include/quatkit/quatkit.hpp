// quatkit/quatkit.hpp — everything in one include.
//
// quatkit: quaternions and 3-D rotations, header-only C++17.
// Conventions (stated once here, and where they matter in each header):
//   - q = [s, (x, y, z)] = w + xi + yj + zk, stored scalar first (w, x, y, z);
//     factories from_wxyz / from_xyzw name the order at every call site.
//   - Hamilton product (i² = j² = k² = ijk = −1); right-handed axes.
//   - Active rotations of column vectors: v' = q v q⁻¹; a * b applies b first.
//   - Radians everywhere.  Matrices are stored column-major.
//   - Euler angles in scipy's notation: "xyz" extrinsic, "XYZ" intrinsic.
//   - Errors: `try_*` functions return result<T>; unchecked forms state a
//     precondition and return a documented finite fallback when it is broken.
#pragma once

#include "result.hpp"
#include "vec3.hpp"
#include "quaternion.hpp"
#include "algebra.hpp"
#include "matrix.hpp"
#include "to_matrix.hpp"
#include "rotate.hpp"
#include "axis_angle.hpp"
#include "from_matrix.hpp"
#include "rotation_vector.hpp"
#include "exp_log.hpp"
#include "slerp.hpp"
#include "squad.hpp"
#include "integrate.hpp"
#include "euler.hpp"
#include "angular_distance.hpp"
#include "from_two_vectors.hpp"
#include "look_rotation.hpp"
#include "swing_twist.hpp"
#include "mean.hpp"
#include "align.hpp"
#include "random.hpp"
#include "text.hpp"
#include "batch.hpp"
#include "batch_algebra.hpp"
#include "batch_conversions.hpp"
#include "pose.hpp"
#include "dual_quaternion.hpp"
#include "screw.hpp"
#include "trs.hpp"
#include "skinning.hpp"
#include "rigid_batch.hpp"
#include "keyframe_track.hpp"
#include "gltf_sampler.hpp"
#include "rotation_spline.hpp"
#include "rotate_towards.hpp"
#include "squad_track.hpp"
#include "trajectory.hpp"
