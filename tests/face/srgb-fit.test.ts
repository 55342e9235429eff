// The pow-free sRGB encode of the head's materials (src/face/srgb-fit.ts) against the exact IEC 61966-2-1 curve.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { ENCODE_SRGB_GLSL, encodeSrgbFit, SRGB_FIT } from '../../src/face/srgb-fit.js';

const exact = (c: number): number => (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055);

describe('sRGB fit', () => {
  it('is within a third of an 8-bit level of the exact curve over [0, 1]', () => {
    let worst = 0;
    for (let i = 0; i <= 200000; i++) worst = Math.max(worst, Math.abs(encodeSrgbFit(i / 200000) - exact(i / 200000)) * 255);
    expect(worst).toBeLessThan(1 / 3);
    fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (c) => Math.abs(encodeSrgbFit(c) - exact(c)) * 255 < 1 / 3));
  });

  it('keeps 0 → 0 and 1 → 1 and is monotonic', () => {
    expect(encodeSrgbFit(0)).toBe(0);
    expect(encodeSrgbFit(1)).toBeCloseTo(1, 6);
    for (let i = 1; i <= 10000; i++) expect(encodeSrgbFit(i / 10000)).toBeGreaterThan(encodeSrgbFit((i - 1) / 10000));
  });

  it('puts the same coefficients in the GLSL, and no pow', () => {
    for (const k of SRGB_FIT) expect(ENCODE_SRGB_GLSL).toContain(k.toFixed(9));
    expect(ENCODE_SRGB_GLSL).not.toContain('pow');
  });
});
