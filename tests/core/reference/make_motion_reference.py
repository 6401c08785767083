#!/usr/bin/python3
"""Writes tests/core/reference/motion_scipy.txt: scipy's Slerp and
RotationSpline on seeded tracks, the independent reference that
tests/core/test_keyframe_track.cpp, test_rotation_spline.cpp and
tests/wasm/motion.test.js hold quatkit's keyframe_at and rotation_spline_at
against.  Run with Debian's /usr/bin/python3 (scipy 1.10):

    /usr/bin/python3 tests/core/reference/make_motion_reference.py

Conventions written out: quaternions scalar first (w x y z; scipy's as_quat
is x y z w and is reordered here), rotations active, angular velocity and
acceleration as scipy's RotationSpline(t, 1) and (t, 2) return them.
RotationSpline's fixed-point solve for the key rates is iterated to
convergence (TOL = 1e-15, MAX_ITER = 200) instead of scipy's default stop at
a relative change of 1e-9 after 10 iterations: the same method, converged,
so that the reference is good to ~1e-15 rather than ~1e-10.
Query times avoid the first 5% of each segment, where scipy's closed forms
for the acceleration's coefficients lose digits to cancellation (rotation
vectors between 1e-4 and ~0.05), and include every key time.
"""
import os
import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

RotationSpline.TOL = 1e-15
RotationSpline.MAX_ITER = 200


def wxyz(rotations):
    q = rotations.as_quat()
    return q[:, [3, 0, 1, 2]]


def fmt(values):
    return " ".join(repr(float(v)) for v in np.ravel(values))


def queries(times, rng):
    ts = list(times)
    for a, b in zip(times[:-1], times[1:]):
        for f in (0.05, 0.25, 0.5, 0.75, 0.95):
            ts.append(a + f * (b - a))
        ts.append(a + rng.uniform(0.05, 1.0) * (b - a))
    return np.array(sorted(ts))


def case(out, name, times, rotations, rng):
    times = np.asarray(times, dtype=float)
    q = wxyz(rotations)
    ts = queries(times, rng)
    slerp = Slerp(times, rotations)(ts)
    spline = RotationSpline(times, rotations)
    out.append(f"case {name} {len(times)} {len(ts)}")
    out.append("times " + fmt(times))
    out.append("keys " + fmt(q))
    out.append("query_times " + fmt(ts))
    out.append("slerp " + fmt(wxyz(slerp)))
    out.append("spline_rotation " + fmt(wxyz(spline(ts))))
    out.append("spline_velocity " + fmt(spline(ts, 1)))
    out.append("spline_acceleration " + fmt(spline(ts, 2)))
    out.append("end")


def main():
    rng = np.random.default_rng(20261217)
    out = [f"# scipy {scipy.__version__} Slerp and RotationSpline; written by make_motion_reference.py, do not edit"]
    # scipy's own RotationSpline docstring example
    case(out, "scipy_docstring", [0, 10, 20, 40],
         Rotation.from_euler("XYZ", [[-10, 20, 30], [0, 15, 40], [-30, 45, 30], [20, 45, 90]], degrees=True), rng)
    for n, spread in ((2, 1.0), (3, 0.8), (5, 1.2), (8, 0.6), (12, 1.5)):
        times = np.cumsum(np.concatenate(([rng.uniform(-1, 1)], rng.uniform(0.2, 2.0, n - 1))))
        steps = rng.normal(size=(n, 3)) * spread
        rotations = Rotation.from_rotvec(np.cumsum(steps, axis=0))
        # random signs: the keys' signs must not matter
        q = rotations.as_quat() * rng.choice([-1.0, 1.0], size=(n, 1))
        case(out, f"random_{n}", times, Rotation.from_quat(q), rng)
    # large turns (about 150 degrees) per segment, unequal intervals
    axis = rng.normal(size=(6, 3))
    axis /= np.linalg.norm(axis, axis=1)[:, None]
    rel = Rotation.from_rotvec(axis * np.radians(150))
    keys = [Rotation.identity()]
    for r in rel[:5]:
        keys.append(keys[-1] * r)
    case(out, "large_turns", [0.0, 0.3, 1.5, 1.8, 3.0, 3.1], Rotation.concatenate(keys), rng)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "motion_scipy.txt")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
