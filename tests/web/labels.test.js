// The view's label placer (web/render/labels.js), in Node: labels that
// overlap are pushed apart until no two share a pixel, whatever the input
// (seeded random crowds, one spot stacked with many labels, labels larger
// than the canvas); labels that do not overlap stay on their anchors; the
// boxes of a legend (obstacles) are left free.  Overlap is measured here
// from the boxes themselves, not with the placer's own test.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { placeLabels } from '../../web/render/labels.js';

/** Park–Miller: the same crowds on every run. */
function random(seed) {
  let s = seed;
  return () => (s = (s * 48271) % 2147483647) / 2147483647;
}
const boxesOf = (labels, at) => at.map((p, i) => ({ x: p.x, y: p.y, w: labels[i].w, h: labels[i].h }));
/** Two boxes share a pixel (their interiors intersect). */
const intersect = (a, b) => Math.abs(a.x - b.x) < (a.w + b.w) / 2 && Math.abs(a.y - b.y) < (a.h + b.h) / 2;
function collisions(boxes) {
  const out = [];
  for (let i = 0; i < boxes.length; ++i) for (let j = i + 1; j < boxes.length; ++j) if (intersect(boxes[i], boxes[j])) out.push([i, j]);
  return out;
}

test('labels: seeded random crowds come out with no two labels overlapping, inside the canvas', () => {
  for (let seed = 1; seed <= 60; ++seed) {
    const r = random(seed);
    const bounds = { width: 600, height: 400 };
    const labels = Array.from({ length: 5 + Math.floor(r() * 30) }, () => ({ x: 150 + r() * 300, y: 100 + r() * 200, w: 8 + r() * 60, h: 14 + r() * 4 }));
    const at = placeLabels(labels, bounds);
    const boxes = boxesOf(labels, at);
    assert.deepEqual(collisions(boxes), [], `seed ${seed}`);
    for (const b of boxes) {
      assert.ok(b.x - b.w / 2 >= 0 && b.x + b.w / 2 <= bounds.width && b.y - b.h / 2 >= 0 && b.y + b.h / 2 <= bounds.height, `seed ${seed}: a label left the canvas`);
    }
  }
});

test('labels: many labels on one spot, and labels larger than the canvas, still never collide', () => {
  const stacked = Array.from({ length: 40 }, (_, i) => ({ x: 100, y: 100, w: 20 + (i % 5) * 10, h: 16 }));
  assert.deepEqual(collisions(boxesOf(stacked, placeLabels(stacked, { width: 300, height: 200 }))), []);
  const huge = Array.from({ length: 6 }, () => ({ x: 50, y: 20, w: 400, h: 30 }));
  assert.deepEqual(collisions(boxesOf(huge, placeLabels(huge, { width: 300, height: 100 }))), []);
  const unbounded = Array.from({ length: 25 }, () => ({ x: 0, y: 0, w: 30, h: 15 }));
  assert.deepEqual(collisions(boxesOf(unbounded, placeLabels(unbounded))), []);
});

test('labels: labels apart from each other stay on their anchors; of two that overlap, the first stays', () => {
  const apart = [{ x: 50, y: 50, w: 30, h: 14 }, { x: 150, y: 50, w: 30, h: 14 }, { x: 50, y: 150, w: 30, h: 14 }];
  const at = placeLabels(apart, { width: 300, height: 300 });
  at.forEach((p, i) => {
    assert.equal(p.moved, false);
    assert.deepEqual([p.x, p.y], [apart[i].x, apart[i].y]);
  });
  const pair = [{ x: 100, y: 100, w: 40, h: 14 }, { x: 110, y: 102, w: 40, h: 14 }];
  const [first, second] = placeLabels(pair, { width: 300, height: 300 });
  assert.deepEqual([first.x, first.y, first.moved], [100, 100, false]);
  assert.equal(second.moved, true);
  // pushed only as far as needed: within two label heights of its anchor
  assert.ok(Math.hypot(second.x - 110, second.y - 102) <= 2 * 14 + 4, `moved ${Math.hypot(second.x - 110, second.y - 102)} px`);
});

test('labels: no label is put on an obstacle (a legend drawn in screen space)', () => {
  const legend = { x: 60, y: 30, w: 120, h: 60 };
  const labels = Array.from({ length: 12 }, (_, i) => ({ x: 20 + i * 8, y: 20 + (i % 3) * 10, w: 24, h: 14 }));
  const boxes = boxesOf(labels, placeLabels(labels, { width: 400, height: 300 }, [legend]));
  assert.deepEqual(collisions([legend, ...boxes]).filter(([i]) => i === 0), []);
  assert.deepEqual(collisions(boxes), []);
});
