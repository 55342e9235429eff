// MpegHead.animationClip: an AnimationMixer playing it shows what applyFaps shows, frame for frame — lip contact and the lip seals (src/face/lip-seal.ts, issue 11.4) included, which the linear tracksToHeadAnimationClip leaves out.
import { beforeAll, describe, expect, it } from 'vitest';
import { AnimationMixer, type Mesh } from 'three';
import { computeTracks } from '../../src/core/compute-tracks.js';
import { createFapFrame } from '../../src/core/fap.js';
import type { Tracks } from '../../src/core/tracks.js';
import type { MpegHead } from '../../src/face/mpeg-head.js';
import { LIP_SEAL_TARGETS } from '../../src/face/lip-seal.js';
import { IT_VCV_PACK } from '../../src/lipdata/it-vcv.js';
import { loadCommittedHead } from './committed-head.js';

let head: MpegHead;
/** A second copy, touched only by the mixer (three's PropertyMixer writes a value only when it changed since its last write). */
let played: MpegHead;
let tracks: Tracks;

beforeAll(async () => {
  head = await loadCommittedHead();
  played = await loadCommittedHead();
  // "u1 s u" then "a1 p a": a rounded vowel (sealed lips) and a bilabial closure (lip contact)
  const timeline = [
    { phone: 'pau', start: 0, end: 0.3 }, { phone: 'u1', start: 0.3, end: 0.55 }, { phone: 's', start: 0.55, end: 0.67 },
    { phone: 'u', start: 0.67, end: 0.89 }, { phone: 'a1', start: 0.89, end: 1.14 }, { phone: 'p', start: 1.14, end: 1.26 },
    { phone: 'a', start: 1.26, end: 1.48 }, { phone: 'pau', start: 1.48, end: 1.8 },
  ];
  const r = computeTracks(timeline, { fps: 50, pack: IT_VCV_PACK });
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  tracks = r.value;
});

/** Every morph influence of every mesh, by "mesh:target". */
function influences(h: MpegHead = head): Map<string, number> {
  const out = new Map<string, number>();
  const meshes: Mesh[] = [];
  h.object.traverse((o) => { const m = o as Mesh; if (m.isMesh && m.morphTargetInfluences?.length) meshes.push(m); });
  for (const m of meshes) for (const [name, i] of Object.entries(m.morphTargetDictionary!)) out.set(`${m.name}:${name}`, m.morphTargetInfluences![i]);
  return out;
}

function frameAt(i: number) {
  const f = createFapFrame();
  for (const [n, v] of Object.entries(tracks.fap)) f[Number(n)] = v[i];
  return f;
}

describe('MpegHead.animationClip', () => {
  it('the mixer writes the influences applyFaps writes, at every frame, seals included', () => {
    const clip = head.animationClip(tracks, 'vcv');
    expect(clip.name).toBe('vcv');
    const names = clip.tracks.map((t) => t.name);
    for (const t of LIP_SEAL_TARGETS) expect(names.some((n) => n.endsWith(`[${t.name}]`))).toBe(true);
    const mixer = new AnimationMixer(played.object);
    mixer.clipAction(clip).play();
    let sealed = 0;
    for (let i = 0; i < tracks.frameCount; i++) {
      head.applyFaps(frameAt(i));
      const want = influences();
      mixer.setTime(i / tracks.fps);
      const got = influences(played);
      for (const [k, v] of want) expect(got.get(k), `${k} at frame ${i}`).toBeCloseTo(v, 4);
      if (LIP_SEAL_TARGETS.some((t) => (want.get(`skin_lips:${t.name}`) ?? 0) > 0.05)) sealed++;
    }
    // the rounded vowels seal their lateral lips over several frames: the clip carries that
    expect(sealed).toBeGreaterThan(5);
  });

  it('keeps the head as it was (the clip is recorded without changing the current face)', () => {
    head.applyFaps(frameAt(20));
    const before = influences();
    head.animationClip(tracks);
    expect(influences()).toEqual(before);
  });
});
