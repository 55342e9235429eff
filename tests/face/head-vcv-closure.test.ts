// Issue 11.4 "bilabial /p b m/: lips pressed": at the apex of every bilabial still of the MediaPipe check (scripts/head/vcv-stills.ts, the core's own tracks) the head's mesh has no gap anywhere along the slit, so what the tracker reads there (as on the closed rest face) is its own noise.
import { beforeAll, describe, expect, it } from 'vitest';
import type { Mesh } from 'three';
import { createFapFrame } from '../../src/core/fap.js';
import type { MpegHead } from '../../src/face/mpeg-head.js';
import { buildStills, type Still } from '../../scripts/head/vcv-stills.js';
import { LIP_PRESS } from '../../src/face/lip-contact.js';
import { loadCommittedHead, slitPairs } from './committed-head.js';

let head: MpegHead;
let lips: Mesh;
/** The doubled slit vertices [x / half-width, upper, lower]. */
let pairs: Array<[number, number, number]>;
let stills: Still[];

beforeAll(async () => {
  head = await loadCommittedHead();
  ({ lips, pairs } = slitPairs(head));
  stills = buildStills();
});

/** Upper minus lower lip height (m) at every slit pair for a still's frame. */
function slitGaps(s: Still): number[] {
  const f = createFapFrame();
  for (const [n, v] of Object.entries(s.faps)) f[Number(n)] = v;
  head.applyFaps(f);
  head.updateMorphs();
  const P = lips.geometry.attributes.position;
  return pairs.map(([, u, l]) => P.getY(u) - P.getY(l));
}

describe('bilabial stills of the MediaPipe check', () => {
  it('find the slit (upper and lower copies of its vertices, across the mouth)', () => {
    expect(pairs.length).toBeGreaterThan(10);
    expect(Math.min(...pairs.map((p) => p[0]))).toBeLessThan(-0.8);
    expect(Math.max(...pairs.map((p) => p[0]))).toBeGreaterThan(0.8);
  });

  it('close the lips along the whole slit (no gap) in all seven contexts', () => {
    const bilabial = stills.filter((s) => s.cls === 'bilabial');
    expect(bilabial).toHaveLength(7);
    for (const s of bilabial) {
      const g = slitGaps(s);
      expect(Math.max(...g), s.word).toBeLessThanOrEqual(1e-6);
      // and not through each other: the core's closures bring the inner contour to contact (FAP 4 = −20, 5 = +20), at most pressed by LIP_PRESS
      expect(Math.min(...g), s.word).toBeGreaterThan(-LIP_PRESS - 3e-4);
    }
  });

  it('while the open stills are open (so the gap measure sees an opening)', () => {
    for (const s of stills.filter((q) => q.cls === 'open')) expect(Math.max(...slitGaps(s)), s.word).toBeGreaterThan(0.015);
  });
});
