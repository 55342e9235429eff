// The stream's frame store (src/playback/stream-frames.ts): pieces spliced in one after another are sampled across their joins,
// and a piece spliced in after the stored end leaves a gap that is sampled as a hold of the earlier piece, not a crash.
import { describe, expect, it } from 'vitest';
import { computeTracks } from '../src/core/compute-tracks.js';
import { createFapFrame } from '../src/core/fap.js';
import { unwrap } from '../src/core/result.js';
import { IT_VCV_PACK } from '../src/lipdata/it-vcv.js';
import { createStreamFrames } from '../src/playback/stream-frames.js';

const piece = (vowel: string) =>
  unwrap(computeTracks([{ phone: 'pau', start: 0, end: 0.1 }, { phone: 'm', start: 0.1, end: 0.2 }, { phone: vowel, start: 0.2, end: 0.5 }, { phone: 'pau', start: 0.5, end: 0.7 }], { pack: IT_VCV_PACK, fps: 100 }));

describe('stream frames', () => {
  it('samples the frames of contiguous pieces, each as its own tracks have it', () => {
    const a = piece('a1'), b = piece('u1');
    const frames = createStreamFrames(100);
    frames.splice(0, a, 0);
    frames.splice(a.frameCount, b, 0);
    const out = createFapFrame();
    frames.sampler.sample(30 / 100, out);
    expect(out[5]).toBeCloseTo(a.fap['5'][30], 5);
    frames.sampler.sample((a.frameCount + 30) / 100, out);
    expect(out[5]).toBeCloseTo(b.fap['5'][30], 5);
  });

  it('a piece spliced in after the stored end: the gap holds the earlier piece\'s last frame', () => {
    const a = piece('a1'), b = piece('o1');
    const frames = createStreamFrames(100);
    frames.splice(0, a, 0);
    const later = a.frameCount + 40; // 0.4 s after the end of the first piece
    frames.splice(later, b, 0);
    const out = createFapFrame();
    // before the fix: blocks[-1].start threw "Cannot read properties of undefined (reading 'start')"
    expect(() => frames.sampler.sample((a.frameCount + 10) / 100, out)).not.toThrow();
    for (const n of [3, 4, 5, 6, 53]) expect(out[n]).toBeCloseTo(a.fap[String(n)][a.frameCount - 1], 5);
    frames.sampler.sample((later + 30) / 100, out);
    expect(out[5]).toBeCloseTo(b.fap['5'][30], 5);
  });
});
