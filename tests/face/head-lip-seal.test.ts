// The lateral lip seal (src/face/lip-seal.ts, issue 11.4): rounded lips meet between the aperture and the corners as the core's inner corners (FAPs 6/7) are drawn in beyond the outer ones (53/54); unrounded lips are untouched.
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Mesh } from 'three';
import { createFapFrame, type FapFrame } from '../../src/core/fap.js';
import { visemeFapFrame } from '../../src/core/viseme-frame.js';
import type { MpegHead } from '../../src/face/mpeg-head.js';
import { LIP_PRESS } from '../../src/face/lip-contact.js';
import { LIP_SEAL_TARGETS, lipSealInfluence } from '../../src/face/lip-seal.js';
import { IT_VCV_PACK } from '../../src/lipdata/it-vcv.js';
import { loadCommittedHead, slitPairs } from './committed-head.js';

let head: MpegHead;
let lips: Mesh;
/** The doubled slit vertices [upper, lower] with their x / half-width, left to right. */
let pairs: Array<[number, number, number]>;

beforeAll(async () => {
  head = await loadCommittedHead();
  ({ lips, pairs } = slitPairs(head));
});

function viseme(k: string): FapFrame {
  const r = visemeFapFrame(k, { pack: IT_VCV_PACK });
  if (!r.ok) throw new Error(k);
  return r.value;
}

/** Applies a frame (optionally with the seal's influences zeroed afterwards) and returns the slit gaps (m) by x / half-width. */
function gaps(frame: FapFrame, seal = true): Array<[number, number]> {
  head.applyFaps(frame);
  if (!seal) for (const mesh of [lips]) for (const t of LIP_SEAL_TARGETS) { const i = mesh.morphTargetDictionary![t.name]; if (i !== undefined) mesh.morphTargetInfluences![i] = 0; }
  head.updateMorphs();
  const P = lips.geometry.attributes.position;
  return pairs.map(([s, u, l]) => [s, P.getY(u) - P.getY(l)] as [number, number]);
}

/** Mean gap of both sides at |s| within 0.05 of `s`. */
function gapNear(g: Array<[number, number]>, s: number): number {
  const near = g.filter(([x]) => Math.abs(Math.abs(x) - s) < 0.05);
  return near.reduce((a, [, v]) => a + v, 0) / near.length;
}

describe('lateral lip seal', () => {
  it('the committed head carries the eight seal targets (inner and outer contour) on its lip mesh', () => {
    for (const t of LIP_SEAL_TARGETS) expect(lips.morphTargetDictionary![t.name]).toBeTypeOf('number');
  });

  it('acts only where the inner corners are drawn in beyond the outer ones (rounding), not on /a/ /i/ /e/', () => {
    for (const k of ['a1', 'i1', 'e1']) for (const t of LIP_SEAL_TARGETS) expect(lipSealInfluence(t, viseme(k), head.fapu)).toBe(0);
    const o = viseme('o1');
    expect(o[53] - o[6]).toBeGreaterThan(50); // the core draws /o1/'s inner corners in
    for (const t of LIP_SEAL_TARGETS) expect(lipSealInfluence(t, o, head.fapu)).toBeGreaterThan(0.2);
  });

  it('/o1/: the lips meet toward the corners (the aperture ends well inside them), the middle points keep their FAPs', () => {
    const o = viseme('o1');
    const off = gaps(o, false), on = gaps(o, true);
    expect(gapNear(off, 0.75)).toBeGreaterThan(0.004);
    expect(gapNear(on, 0.75)).toBeLessThan(0.35 * gapNear(off, 0.75));
    expect(gapNear(on, 0.9)).toBeLessThan(0.001);
    // at and inside the middle points (s ≤ 0.5) nothing changes
    expect(gapNear(on, 0)).toBeCloseTo(gapNear(off, 0), 6);
    expect(gapNear(on, 0.45)).toBeCloseTo(gapNear(off, 0.45), 5);
  });

  it('/o1/: the outer seals bring the lateral vermilion back toward the neutral face (closed lips of resting thickness)', () => {
    const o = viseme('o1');
    const outer = LIP_SEAL_TARGETS.filter((t) => t.fap >= 55).map((t) => lips.morphTargetDictionary![t.name]);
    head.reset(); head.updateMorphs();
    const P = lips.geometry.attributes.position;
    const rest = Float32Array.from(P.array as Float32Array);
    // the vertices the outer seals move
    const moved: number[] = [];
    const off = (drop: boolean) => {
      head.applyFaps(o);
      if (drop) for (const i of outer) lips.morphTargetInfluences![i] = 0;
      head.updateMorphs();
      return Float32Array.from(P.array as Float32Array);
    };
    const without = off(true), withSeal = off(false);
    for (let v = 0; v < P.count; v++) if (Math.abs(withSeal[3 * v + 1] - without[3 * v + 1]) > 2e-4) moved.push(v);
    expect(moved.length).toBeGreaterThan(10);
    const dev = (a: Float32Array) => moved.reduce((sum, v) => sum + Math.abs(a[3 * v + 1] - rest[3 * v + 1]), 0) / moved.length;
    expect(dev(withSeal)).toBeLessThan(0.75 * dev(without)); // 3.6 against 5.6 mm (the jaw and the lip centre FAPs still move them)
    // only beyond the middle points
    const halfW = Math.abs(head.meta.fdp['2.4'].position[0] - head.meta.fdp['2.5'].position[0]) / 2;
    for (const v of moved) expect(Math.abs(rest[3 * v]) / halfW).toBeGreaterThan(0.5);
  });

  it('unrounded /a1/ keeps its lens to the corners', () => {
    const a = viseme('a1');
    expect(gapNear(gaps(a, true), 0.75)).toBeCloseTo(gapNear(gaps(a, false), 0.75), 6);
  });

  it('never pulls the lips across each other (jaw, midpoint, inner and outer corner FAPs)', () => {
    const f = createFapFrame();
    fc.assert(fc.property(
      fc.integer({ min: 0, max: 1200 }), fc.integer({ min: -600, max: 800 }), fc.integer({ min: -600, max: 1000 }),
      fc.integer({ min: -600, max: 200 }), fc.integer({ min: -100, max: 100 }),
      (jaw, tm, bm, inner, outer) => {
        f.fill(0);
        f[3] = jaw; f[8] = f[9] = tm; f[10] = f[11] = bm; f[6] = f[7] = inner; f[53] = f[54] = outer;
        f[55] = f[56] = 1.1 * tm; f[57] = f[58] = 1.1 * bm; // the outer contour a little beyond the inner (its seals act too)
        for (const [, g] of gaps(f)) expect(g).toBeGreaterThan(-LIP_PRESS - 3e-4);
      }), { numRuns: 100 });
  });
});
