// A consumer app, as a user writes it: the package by its name, ready on
// import, no configuration. The test reads the result from #out (a failure
// to load rejects the import, so this module never runs and #out stays
// "loading": the test then reports the page's console error).
import { build, fromAxisAngle, rotate, toArray } from 'quatkit';

const out = document.querySelector('#out');
const q = fromAxisAngle([0, 0, 1], Math.PI / 2); // 90° about +z
out.textContent = JSON.stringify({ build, q: toArray(q, 'wxyz'), v: rotate(q, [1, 0, 0]) });
out.dataset.status = 'done';
