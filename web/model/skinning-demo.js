// The rigid-motion mode's skinning demo: a cylinder along x (0 to 2) bound to
// two bones — bone 0 at the origin, bone 1 at the joint x = 1 — its vertices
// weighted from one to the other across the joint, in the glTF JOINTS_0 /
// WEIGHTS_0 layout.  Bone 1 is twisted about its axis and bent about z; the
// mesh is skinned by quatkit's linear-blend kernel (skinLinear, bone
// matrices from poseToMat4) and by its dual-quaternion kernel (skinDualQuat),
// so that linear blending's collapse at large twist shows beside dual
// quaternions keeping the volume.
import { distance3 } from './rigid-motion.js';

export const rings = 13; // along x
export const around = 16; // vertices per ring
export const radius = 0.22;
export const jointRing = (rings - 1) / 2; // the ring at x = 1

/** The mesh at rest: positions (3 per vertex), joints (4 per vertex, u16) and weights (4 per vertex). */
export function restMesh() {
  const n = rings * around;
  const positions = new Float64Array(3 * n);
  const joints = new Uint16Array(4 * n);
  const weights = new Float64Array(4 * n);
  for (let r = 0; r < rings; ++r) {
    const x = (2 * r) / (rings - 1);
    // Bone 1's weight rises smoothly from x = 0.5 to x = 1.5 (½ at the joint).
    const u = Math.min(1, Math.max(0, (x - 0.5) / 1));
    const w1 = u * u * (3 - 2 * u);
    for (let k = 0; k < around; ++k) {
      const i = r * around + k;
      const a = (2 * Math.PI * k) / around;
      positions.set([x, radius * Math.cos(a), radius * Math.sin(a)], 3 * i);
      joints.set([0, 1, 0, 0], 4 * i);
      weights.set([1 - w1, w1, 0, 0], 4 * i);
    }
  }
  return { positions, joints, weights, count: n };
}

/**
 * The skinning transforms for a twist about x and a bend about z (radians) of
 * bone 1: bone pose ∘ inverse bind pose for each bone (quatkit's poses).
 */
export function boneTransforms(qk, api, twist, bend) {
  const bind1 = api.makePose(qk.identity(), [1, 0, 0]);
  const turn = qk.multiply(qk.fromAxisAngle([0, 0, 1], bend), qk.fromAxisAngle([1, 0, 0], twist));
  const bone1 = api.makePose(turn, [1, 0, 0]);
  return [api.makePose(qk.identity(), [0, 0, 0]), api.composePoses(bone1, api.invertPose(bind1))];
}

/** The mesh skinned both ways: { linear, dualQuat } (Float64Array, 3 per vertex), and the bones' joint and tip. */
export function skin(qk, api, mesh, twist, bend) {
  const bones = boneTransforms(qk, api, twist, bend);
  const matrices = new Float64Array(32);
  const poses = new Float64Array(14);
  bones.forEach((b, i) => {
    matrices.set(api.poseToMat4(b), 16 * i);
    const t = Array.isArray(b.translation) ? b.translation : [b.translation.x, b.translation.y, b.translation.z];
    poses.set([...qk.toArray(b.rotation), ...t], 7 * i);
  });
  const tip = api.transformPoint(bones[1], [2, 0, 0]);
  return {
    linear: api.skinLinear(mesh.positions, mesh.joints, mesh.weights, matrices),
    dualQuat: api.skinDualQuat(mesh.positions, mesh.joints, mesh.weights, poses),
    bones: [[0, 0, 0], [1, 0, 0], Array.isArray(tip) ? tip : [tip.x, tip.y, tip.z]],
  };
}

/** Half the smallest distance between opposite vertices of ring r: the ring's narrowest radius. */
export function ringRadius(qk, skinned, r = jointRing) {
  let least = Infinity;
  for (let k = 0; k < around / 2; ++k) {
    const i = 3 * (r * around + k);
    const j = 3 * (r * around + k + around / 2);
    least = Math.min(least, distance3(qk, skinned.subarray(i, i + 3), skinned.subarray(j, j + 3)) / 2);
  }
  return least;
}
