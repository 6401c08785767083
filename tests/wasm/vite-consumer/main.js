// A consumer app, as a user writes it: the package by its name, no
// configuration. The test reads the result from #out.
import { createQuatkit } from 'quatkit';

const out = document.querySelector('#out');

createQuatkit()
  .then((qk) => {
    const q = qk.fromAxisAngle([0, 0, 1], Math.PI / 2); // 90° about +z
    out.textContent = JSON.stringify({ build: qk.build, q: qk.toArray(q, 'wxyz'), v: qk.rotate(q, [1, 0, 0]) });
    out.dataset.status = 'done';
  })
  .catch((error) => {
    out.textContent = String(error?.stack ?? error);
    out.dataset.status = 'error';
    console.error(error);
  });
