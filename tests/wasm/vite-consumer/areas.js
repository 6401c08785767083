// The area entries in a consumer app, each by its name and ready on import,
// without the main entry: the page must fetch their two .wasm and not the
// main one's.  The result goes to #out as JSON, as main.js does.
import { build, sclerp } from 'quatkit/rigid';
import { build as motionBuild, sampleTrack } from 'quatkit/motion';

const out = document.querySelector('#out');
const half = sclerp({ rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: [0, 0, 0] }, { rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: [2, 0, 0] }, 0.5);
const q = sampleTrack(Float64Array.of(0, 1), Float64Array.of(1, 0, 0, 0, 0, 0, 0, 1), 0.5);
out.textContent = JSON.stringify({ build, motionBuild, x: half.translation.x, q: [q.w, q.x, q.y, q.z] });
out.dataset.status = 'done';
