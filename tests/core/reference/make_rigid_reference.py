#!/usr/bin/python3
"""Independent reference for quatkit's rigid motion (screw.hpp): SE(3)
exponential coordinates, screw parameters and ScLERP from mpmath's matrix
exponential and logarithm of 4x4 homogeneous matrices, at 40 digits.

Run with the system interpreter (python3-mpmath):
    /usr/bin/python3 tests/core/reference/make_rigid_reference.py > tests/core/reference/rigid_reference.txt

Conventions held against quatkit (stated in pose.hpp, screw.hpp):
  * a pose (q, t) with q = (w, x, y, z) scalar first is T = [[R(q), t], [0, 1]],
    x -> R x + t (active rotation of column vectors, Hamilton product);
  * exponential coordinates are scipy 1.16's RigidTransform.as_exp_coords:
    [rx, ry, rz, vx, vy, vz] with T = expm(tau), tau = [[skew(r), v], [0, 0]];
    the principal logarithm (rotation angle |r| <= pi);
  * screw parameters of that twist: angle = |r|, direction l = r/|r|,
    displacement d = l.v along the axis, moment m = (v - d l)/angle
    (the Pluecker moment p x l of the axis line through a point p);
    for a pure translation angle = 0, l = v/|v|, d = |v|, m = 0;
  * ScLERP(T0, T1, s) = T0 expm(s logm(T0^-1 T1)), principal logm (shortest screw).

Inputs are drawn from Python's seeded Mersenne Twister (stable across
versions) and written with repr (shortest round trip), so the C++ test
reads exactly the doubles used here.  Outputs are the 40-digit values
rounded once to double.

Line formats (space separated; '|' separates groups):
  log    qw qx qy qz tx ty tz | rx ry rz vx vy vz | lx ly lz mx my mz angle d
  exp    rx ry rz vx vy vz | R00 R01 R02 R10 R11 R12 R20 R21 R22 | tx ty tz
  sclerp q0(4) t0(3) | q1(4) t1(3) | s | R (9, row-major) | t (3)
"""
import math
import random

import mpmath as mp

mp.mp.dps = 40
rng = random.Random(20261217)


def unit_quaternion():
    while True:
        q = [rng.gauss(0, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in q))
        if n > 1e-3:
            return [c / n for c in q]


def quaternion_about(angle, axis):
    n = math.sqrt(sum(c * c for c in axis))
    s = math.sin(angle / 2) / n
    return [math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s]


def vector(scale):
    return [rng.uniform(-scale, scale) for _ in range(3)]


def matrix_of(q, t):
    w, x, y, z = (mp.mpf(c) for c in q)
    n = mp.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return mp.matrix([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), mp.mpf(t[0])],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), mp.mpf(t[1])],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), mp.mpf(t[2])],
        [0, 0, 0, 1]])


def principal_log(m, r_guess):
    """The twist xi = [r, v] with expm(tau(xi)) = m and |r| <= pi.

    mpmath's logm (and sqrtm) leave the principal branch for rotations near
    a half turn (complex entries of size pi), so the logarithm is found as
    the root of expm(tau(xi)) - m: Gauss-Newton on all twelve entries, from
    the rotation vector r_guess (double precision) and v = t, with a
    finite-difference Jacobian at 40 digits.  The answer is verified
    (residual below 1e-30) and, wherever mp.logm returns a real matrix,
    checked against it."""
    xi = [mp.mpf(c) for c in r_guess] + [m[0, 3], m[1, 3], m[2, 3]]

    def residual(x):
        e = mp.expm(tau_of(x))
        return mp.matrix([e[i, j] - m[i, j] for i in range(3) for j in range(4)])

    h = mp.mpf(10) ** -18
    for _ in range(30):
        r = residual(xi)
        if mp.norm(r) < mp.mpf(10) ** -36:
            break
        J = mp.matrix(12, 6)
        for k in range(6):
            step = list(xi)
            step[k] += h
            col = (residual(step) - r) / h
            for i in range(12):
                J[i, k] = col[i]
        delta = mp.lu_solve(J.T * J, J.T * r)
        xi = [xi[k] - delta[k] for k in range(6)]
    assert mp.norm(residual(xi)) < mp.mpf(10) ** -30
    assert mp.sqrt(sum(c * c for c in xi[:3])) <= mp.pi
    L = mp.logm(m)
    if all(abs(mp.im(L[i, j])) < mp.mpf(10) ** -30 for i in range(4) for j in range(4)):
        from_logm = [mp.re(c) for c in (L[2, 1], L[0, 2], L[1, 0], L[0, 3], L[1, 3], L[2, 3])]
        assert max(abs(a - b) for a, b in zip(xi, from_logm)) < mp.mpf(10) ** -25
    return xi


def rotation_vector(q):
    """The rotation vector of a unit quaternion (w, x, y, z), short way (a guess for principal_log)."""
    if q[0] < 0:
        q = [-c for c in q]
    s = math.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    if s == 0:
        return [0.0, 0.0, 0.0]
    angle = 2 * math.atan2(s, q[0])
    return [c * angle / s for c in q[1:]]


def product(a, b):
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]]


def tau_of(xi):
    rx, ry, rz, vx, vy, vz = (mp.mpf(c) for c in xi)
    return mp.matrix([[0, -rz, ry, vx], [rz, 0, -rx, vy], [-ry, rx, 0, vz], [0, 0, 0, 0]])


def screw_of(xi):
    r, v = xi[:3], xi[3:]
    angle = mp.sqrt(sum(c * c for c in r))
    if angle == 0:
        dist = mp.sqrt(sum(c * c for c in v))
        l = [c / dist for c in v] if dist != 0 else [mp.mpf(1), mp.mpf(0), mp.mpf(0)]
        return l, [mp.mpf(0)] * 3, mp.mpf(0), dist
    l = [c / angle for c in r]
    d = sum(a * b for a, b in zip(l, v))
    m = [(vi - d * li) / angle for vi, li in zip(v, l)]
    return l, m, angle, d


def text(values):
    return ' '.join(repr(float(c)) for c in values)


def rotation_translation(m):
    return [m[i, j] for i in range(3) for j in range(3)], [m[0, 3], m[1, 3], m[2, 3]]


def pose_cases():
    """Random poses plus the named edge cases: identity, pure rotations, pure
    translations, tiny angles, angles near pi."""
    yield [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    yield [1.0, 0.0, 0.0, 0.0], [1.0, -2.0, 3.0]
    yield quaternion_about(2.0, [1, -2, 3]), [0.0, 0.0, 0.0]
    yield quaternion_about(1e-6, [0, 0, 1]), [0.5, 0.25, -1.0]
    yield quaternion_about(math.pi - 1e-3, [1, 1, 0]), [2.0, 0.0, -1.0]
    yield quaternion_about(math.pi / 2, [0, 0, 1]), [1.0, 2.0, 3.0]
    for _ in range(120):
        q = unit_quaternion()
        if q[0] < 0:
            q = [-c for c in q]
        if 2 * math.atan2(math.sqrt(q[1] ** 2 + q[2] ** 2 + q[3] ** 2), q[0]) > math.pi - 1e-3:
            continue  # the principal logarithm is ill-conditioned at a half turn
        yield q, vector(5.0)


def main():
    print('# quatkit rigid-motion reference: mpmath expm/logm at 40 digits.')
    print('# Generated by tests/core/reference/make_rigid_reference.py; do not edit.')
    for q, t in pose_cases():
        xi = principal_log(matrix_of(q, t), rotation_vector(q))
        l, m, angle, d = screw_of(xi)
        print('log', text(q), text(t), '|', text(xi), '|', text(l), text(m), text([angle, d]))
    for k in range(120):
        r = [c for c in unit_quaternion()[1:]]
        n = math.sqrt(sum(c * c for c in r))
        angle = rng.uniform(0, math.pi - 1e-2) if k > 2 else [0.0, 1e-7, 0.5][k]
        xi = [c * angle / n for c in r] + vector(4.0)
        R, tt = rotation_translation(mp.expm(tau_of(xi)))
        print('exp', text(xi), '|', text(R), '|', text(tt))
    count = 0
    while count < 120:
        q0, t0 = unit_quaternion(), vector(5.0)
        q1, t1 = unit_quaternion(), vector(5.0)
        if count == 0:
            q1, t1 = q0, t0
        rel = mp.inverse(matrix_of(q0, t0)) * matrix_of(q1, t1)
        cos_angle = (rel[0, 0] + rel[1, 1] + rel[2, 2] - 1) / 2
        if cos_angle < math.cos(math.pi - 1e-2):
            continue
        s = [0.0, 1.0, 0.5][count] if count < 3 else rng.uniform(-0.5, 1.5)
        m = matrix_of(q0, t0) * mp.expm(mp.mpf(s) * tau_of(principal_log(rel, rotation_vector(product([q0[0], -q0[1], -q0[2], -q0[3]], q1)))))
        R, tt = rotation_translation(m)
        print('sclerp', text(q0), text(t0), '|', text(q1), text(t1), '|', text([s]), '|', text(R), '|', text(tt))
        count += 1


if __name__ == '__main__':
    main()
