// The frames of a stream's motion (issue 14): PRP and FAP tracks in blocks on one frame grid of stream time, spliced as pieces join, sampled without allocating.
import { SPEECH_FAPS, type FapFrame } from '../core/fap.js';
import type { PrpName } from '../core/prp.js';
import type { FapSampler } from '../core/sample.js';
import type { Tracks } from '../core/tracks.js';

/** A run of frames: frame `start + i` (at (start + i) / fps s of the stream) is column value i. */
interface Block {
  start: number;
  count: number;
  prp: Record<string, Float32Array>;
  fap: Float32Array[];
}

export interface StreamFrames {
  readonly fps: number;
  /** One past the last stored frame (0 when empty). */
  readonly end: number;
  /** The first stored frame (earlier ones were dropped). */
  readonly first: number;
  /** PRP `name` (mm) at frame `f` (the last frame's value past the end, 0 when empty or before the first). */
  prp(name: PrpName, f: number): number;
  /** FAP `n` at frame `f`, the same way. */
  fap(n: number, f: number): number;
  /**
   * Replaces every frame from `from` on with `tracks`' frames from `offset` on (tracks frame `offset + i`
   * becomes stream frame `from + i`; the values are copied). Frames before `from` stay.
   */
  splice(from: number, tracks: Tracks, offset: number): void;
  /** Forgets the frames before `f` (a long stream keeps only what is still to be shown). */
  dropBefore(f: number): void;
  /** Samples at stream time `time` (s), linear between frames; writes the FAPs into `out`. Allocates nothing. */
  readonly sampler: FapSampler;
}

export function createStreamFrames(fps: number): StreamFrames {
  const blocks: Block[] = [];
  let faps: number[] = [];
  let cursor = 0;

  /** The block holding frame f (or -1), starting the search at the last one found (playback moves forward). */
  const blockOf = (f: number): number => {
    if (blocks.length === 0) return -1;
    if (cursor >= blocks.length) cursor = blocks.length - 1;
    let b = cursor;
    while (b > 0 && f < blocks[b].start) b--;
    while (b < blocks.length - 1 && f >= blocks[b].start + blocks[b].count) b++;
    cursor = b;
    const block = blocks[b];
    return f >= block.start && f < block.start + block.count ? b : -1;
  };
  const end = (): number => (blocks.length ? blocks[blocks.length - 1].start + blocks[blocks.length - 1].count : 0);
  const first = (): number => (blocks.length ? blocks[0].start : 0);
  /** Column value of frame f, clamped to the stored frames (0 when empty). */
  const value = (column: (block: Block) => Float32Array | undefined, f: number): number => {
    if (blocks.length === 0) return 0;
    const clamped = f < first() ? first() : f >= end() ? end() - 1 : f;
    const b = blockOf(clamped);
    if (b < 0) return 0;
    const col = column(blocks[b]);
    return col ? col[clamped - blocks[b].start] : 0;
  };

  const frames: StreamFrames = {
    fps,
    get end() {
      return end();
    },
    get first() {
      return first();
    },
    prp: (name, f) => value((b) => b.prp[name], f),
    fap(n, f) {
      const c = faps.indexOf(n);
      return c < 0 ? 0 : value((b) => b.fap[c], f);
    },
    splice(from, tracks, offset) {
      // Cut the stored frames at `from`.
      while (blocks.length && blocks[blocks.length - 1].start >= from) blocks.pop();
      const last = blocks[blocks.length - 1];
      if (last && last.start + last.count > from) last.count = from - last.start;
      const count = tracks.frameCount - offset;
      if (count <= 0) return;
      if (blocks.length === 0) faps = Object.keys(tracks.fap).map(Number);
      const prp: Record<string, Float32Array> = {};
      for (const [name, col] of Object.entries(tracks.prp)) prp[name] = col.slice(offset);
      blocks.push({ start: from, count, prp, fap: faps.map((n) => (tracks.fap[String(n)] ?? new Float32Array(tracks.frameCount)).slice(offset)) });
    },
    dropBefore(f) {
      while (blocks.length > 1 && blocks[0].start + blocks[0].count <= f) {
        blocks.shift();
        cursor = Math.max(0, cursor - 1);
      }
    },
    sampler: {
      sample(time: number, out: FapFrame): FapFrame {
        if (blocks.length === 0) {
          for (let c = 0; c < SPEECH_FAPS.length; c++) out[SPEECH_FAPS[c]] = 0;
          return out;
        }
        const lo = first();
        const hi = end() - 1;
        let x = time * fps;
        if (!(x > lo)) x = lo;
        if (x > hi) x = hi;
        const i = Math.floor(x);
        const j = i < hi ? i + 1 : i;
        const k = x - i;
        const bi = blockOf(i);
        if (bi < 0) {
          // i falls between two pieces (one spliced in after the stored end): hold the earlier piece's last frame
          // (blockOf left the cursor on the later piece)
          const held = blocks[cursor - 1] ?? blocks[0];
          for (let c = 0; c < faps.length; c++) out[faps[c]] = held.fap[c][held.count - 1];
          return out;
        }
        const a = blocks[bi];
        const ai = i - a.start;
        // frame j is in the same block or the next one
        const bj = j < a.start + a.count ? bi : bi + 1;
        const c2 = blocks[bj] ?? a;
        const aj = j - c2.start;
        for (let c = 0; c < faps.length; c++) {
          const v0 = a.fap[c][ai];
          const v1 = c2.fap[c][aj];
          out[faps[c]] = v0 + k * (v1 - v0);
        }
        return out;
      },
    },
  };
  return frames;
}
