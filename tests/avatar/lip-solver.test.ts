// The retargeting solver (src/avatar/lip-solver.ts): recovers known weights, keeps every weight in [0, 1] at the box QP's optimum (KKT), does not flicker on a constant input, and follows the warm start.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createLipSolver } from '../../src/avatar/lip-solver.js';

function random(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => ((s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 4294967296);
}

/** A random m × n matrix (row-major) of lip motions in mm. */
function matrix(m: number, n: number, rnd: () => number, size = 10): Float64Array {
  const a = new Float64Array(m * n);
  for (let i = 0; i < a.length; i++) a[i] = (rnd() - 0.5) * size;
  return a;
}

const mul = (a: Float64Array, m: number, n: number, w: ArrayLike<number>): Float64Array => {
  const t = new Float64Array(m);
  for (let r = 0; r < m; r++) for (let k = 0; k < n; k++) t[r] += a[r * n + k] * w[k];
  return t;
};

/** The gradient of ½wᵀHw − gᵀw at the fixed point (w_prev = w): AᵀC(Aw − t) + μw. */
function gradient(a: Float64Array, m: number, n: number, c: Float64Array, t: ArrayLike<number>, w: ArrayLike<number>, mu: number): Float64Array {
  const r = mul(a, m, n, w);
  const g = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    let s = mu * w[k];
    for (let i = 0; i < m; i++) s += a[i * n + k] * c[i] * (r[i] - t[i]);
    g[k] = s;
  }
  return g;
}

describe('lip solver', () => {
  it('recovers known weights inside the box from the targets they make', () => {
    const rnd = random(3);
    const m = 19, n = 12;
    const a = matrix(m, n, rnd);
    const truth = Float64Array.from({ length: n }, () => 0.1 + 0.8 * rnd());
    const t = mul(a, m, n, truth);
    const solver = createLipSolver(a, m, n, new Float64Array(m).fill(1), { smoothing: 0.4, damping: 0 });
    // the smoothing only delays: a held target is reached over a few frames
    for (let f = 0; f < 40; f++) solver.solve(t);
    for (let k = 0; k < n; k++) expect(solver.weights[k]).toBeCloseTo(truth[k], 6);
  });

  it('recovers known weights at the bounds too (some 0, some 1)', () => {
    const rnd = random(11);
    const m = 19, n = 10;
    const a = matrix(m, n, rnd);
    const truth = Float64Array.from({ length: n }, (_, k) => (k % 3 === 0 ? 0 : k % 3 === 1 ? 1 : 0.5));
    const solver = createLipSolver(a, m, n, new Float64Array(m).fill(1), { smoothing: 0.4, damping: 0 });
    for (let f = 0; f < 40; f++) solver.solve(mul(a, m, n, truth));
    for (let k = 0; k < n; k++) expect(solver.weights[k]).toBeCloseTo(truth[k], 6);
  });

  it('keeps every weight in [0, 1] at the optimum of the bounded problem (KKT), for any targets', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 2 ** 30 }), fc.integer({ min: 2, max: 52 }), fc.double({ min: 0, max: 40, noNaN: true }), (seed, n, reach) => {
        const rnd = random(seed);
        const m = 19;
        const a = matrix(m, n, rnd);
        const c = Float64Array.from({ length: m }, () => 0.05 + 4 * rnd());
        const t = Float64Array.from({ length: m }, () => (rnd() - 0.5) * reach);
        const mu = 0.02;
        const solver = createLipSolver(a, m, n, c, { smoothing: 0.4, damping: mu });
        // a constant target: after the warm-started frames settle, the weights are the bounded optimum
        for (let f = 0; f < 60; f++) solver.solve(t);
        const w = solver.weights;
        const g = gradient(a, m, n, c, t, w, mu);
        const scale = 1 + Math.max(...g.map(Math.abs));
        for (let k = 0; k < n; k++) {
          expect(w[k]).toBeGreaterThanOrEqual(0);
          expect(w[k]).toBeLessThanOrEqual(1);
          if (w[k] > 1e-9 && w[k] < 1 - 1e-9) expect(Math.abs(g[k]) / scale).toBeLessThan(1e-6); // free: stationary
          else if (w[k] <= 1e-9) expect(g[k] / scale).toBeGreaterThan(-1e-6); // at 0: pushing out
          else expect(g[k] / scale).toBeLessThan(1e-6); // at 1: pushing out
        }
      }),
      { seed: 12, numRuns: 60 },
    );
  });

  it('does not flicker on a constant input: each frame moves less than the one before, and then nothing moves', () => {
    const rnd = random(5);
    const m = 19, n = 27;
    // near-duplicate columns: the case where an unregularised solve could jump between equivalent shapes
    const base = matrix(m, 9, rnd);
    const a = new Float64Array(m * n);
    for (let r = 0; r < m; r++) for (let k = 0; k < n; k++) a[r * n + k] = base[r * 9 + (k % 9)] * (1 + 0.01 * Math.floor(k / 9)) + (rnd() - 0.5) * 0.01;
    const t = Float64Array.from({ length: m }, () => (rnd() - 0.5) * 8);
    const solver = createLipSolver(a, m, n, new Float64Array(m).fill(1));
    const history: Float64Array[] = [new Float64Array(n)];
    for (let f = 0; f < 300; f++) history.push(Float64Array.from(solver.solve(t)));
    const step = (f: number) => Math.hypot(...history[f].map((x, k) => x - history[f - 1][k]));
    // a proximal-point iteration on a convex problem: the steps shrink (no oscillation, no flicker)
    for (let f = 2; f < history.length; f++) expect(step(f)).toBeLessThanOrEqual(step(f - 1) + 1e-12);
    expect(step(1)).toBeGreaterThan(0.01);
    for (let f = 250; f < history.length; f++) expect(step(f)).toBeLessThan(1e-9);
  });

  it('the smoothing holds a weight back by the amount it says: one frame of a step change moves part of the way', () => {
    const m = 1, n = 1;
    const solver = createLipSolver(Float64Array.of(1), m, n, Float64Array.of(1), { smoothing: 1, damping: 0 });
    // (w − 4)² + (w − 0)² at w_prev = 0 → w = … clipped: target 0.8 → w = 0.4 on the first frame
    solver.solve(Float64Array.of(0.8));
    expect(solver.weights[0]).toBeCloseTo(0.4, 12);
    solver.solve(Float64Array.of(0.8));
    expect(solver.weights[0]).toBeCloseTo(0.6, 12);
  });

  it('predict gives A·w and reset goes back to rest', () => {
    const a = Float64Array.of(2, 0, 0, 3);
    const solver = createLipSolver(a, 2, 2, Float64Array.of(1, 1), { smoothing: 0, damping: 0 });
    solver.solve(Float64Array.of(1, 1.5));
    const out = solver.predict(new Float64Array(2));
    expect(out[0]).toBeCloseTo(1, 12);
    expect(out[1]).toBeCloseTo(1.5, 12);
    solver.reset();
    expect([...solver.weights]).toEqual([0, 0]);
  });

  it('frees several held weights in one iteration: from rest, fewer iterations than one at a time takes', () => {
    const rnd = random(21);
    const m = 21, n = 52;
    // targets made by weights inside the box: from rest, most of the 52 weights must leave 0
    const a = matrix(m, n, rnd);
    const t = mul(a, m, n, Float64Array.from({ length: n }, () => 0.2 + 0.6 * rnd()));
    const solver = createLipSolver(a, m, n, new Float64Array(m).fill(1), { smoothing: 0, damping: 0.5 });
    solver.solve(t);
    const freed = solver.weights.filter((x) => x > 0).length;
    expect(freed).toBeGreaterThan(30);
    // freeing one weight per iteration takes 68 iterations here (35 freed, others freed and held again); several at once, 40
    expect(solver.sweeps).toBeLessThan(1.25 * freed);
  });
});
