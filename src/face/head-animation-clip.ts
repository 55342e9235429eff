// FAP tracks → an AnimationClip for a head with FAP morph targets on several meshes (MPEG-4 FBA: each FAP moves its feature points by value × FAPU), one track per mesh and morph target.
import { AnimationClip, NumberKeyframeTrack, type Mesh } from 'three';
import type { Tracks } from '../core/tracks.js';

/**
 * Which morph target of which mesh each FAP drives, and its influence per FAPU: the shape of
 * `MorphMap` (src/face/morph-map.ts, built from the head's FDP/FAPU metadata), taken
 * structurally so any binding table of that shape works.
 */
export interface FapMorphBindings {
  fap: ArrayLike<number>;
  mesh: ArrayLike<number>;
  index: ArrayLike<number>;
  scale: ArrayLike<number>;
  meshes: readonly Mesh[];
}

/** The node name a track can bind to: the mesh's name, or its uuid when the name is empty or holds PropertyBinding's reserved characters. */
function nodeName(mesh: Mesh): string {
  return mesh.name && !/[[\].:/]/.test(mesh.name) ? mesh.name : mesh.uuid;
}

/**
 * One NumberKeyframeTrack per (mesh, morph target), named `<mesh>.morphTargetInfluences[<target>]`,
 * keyed at every frame time i / fps, with influence = Σ FAP value × scale over the bindings of that
 * target — the same numbers `applyMorphMap` writes frame by frame. Play it with an AnimationMixer
 * on the head's root. FAPs without a track in `tracks.fap` are skipped.
 */
export function tracksToHeadAnimationClip(tracks: Tracks, bindings: FapMorphBindings, name = 'speech'): AnimationClip {
  const frames = tracks.frameCount;
  const times = new Float32Array(frames);
  for (let i = 0; i < frames; i++) times[i] = i / tracks.fps;
  const weights = new Map<string, Float32Array>();
  for (let k = 0; k < bindings.fap.length; k++) {
    const values = tracks.fap[String(bindings.fap[k])];
    const mesh = bindings.meshes[bindings.mesh[k]];
    if (!values || !mesh || !mesh.morphTargetDictionary) continue;
    const target = Object.keys(mesh.morphTargetDictionary).find((key) => mesh.morphTargetDictionary![key] === bindings.index[k]);
    if (target === undefined) continue;
    const key = `${nodeName(mesh)}.morphTargetInfluences[${target}]`;
    let out = weights.get(key);
    if (!out) {
      out = new Float32Array(frames);
      weights.set(key, out);
    }
    const scale = bindings.scale[k];
    const n = Math.min(frames, values.length);
    for (let i = 0; i < n; i++) out[i] += values[i] * scale;
  }
  const keyframeTracks: NumberKeyframeTrack[] = [];
  if (frames > 0) for (const [key, values] of weights) keyframeTracks.push(new NumberKeyframeTrack(key, times, values));
  return new AnimationClip(name, Math.max(tracks.duration, frames > 0 ? (frames - 1) / tracks.fps : 0), keyframeTracks);
}

/**
 * An AnimationClip of whatever a head writes frame by frame: `writeFrame(i)` sets the meshes' morphTargetInfluences
 * for frame i (e.g. MpegHead's whole pipeline: lip contact, morph map, lip seals); then the `targets` (mesh, morph
 * index) are read into one NumberKeyframeTrack each, keyed at i / fps. Built once per utterance (it allocates the
 * tracks), not per rendered frame. The influences are restored afterwards.
 */
export function recordInfluencesClip(
  tracks: Pick<Tracks, 'fps' | 'duration' | 'frameCount'>,
  targets: ReadonlyArray<{ mesh: Mesh; index: number }>,
  writeFrame: (i: number) => void,
  name = 'speech',
): AnimationClip {
  const frames = tracks.frameCount;
  const times = new Float32Array(frames);
  for (let i = 0; i < frames; i++) times[i] = i / tracks.fps;
  const saved = targets.map((t) => t.mesh.morphTargetInfluences![t.index]);
  const values = targets.map(() => new Float32Array(frames));
  for (let i = 0; i < frames; i++) {
    writeFrame(i);
    for (let k = 0; k < targets.length; k++) values[k][i] = targets[k].mesh.morphTargetInfluences![targets[k].index];
  }
  targets.forEach((t, k) => { t.mesh.morphTargetInfluences![t.index] = saved[k]; });
  const keyframeTracks: NumberKeyframeTrack[] = [];
  if (frames > 0) {
    targets.forEach((t, k) => {
      const dict = t.mesh.morphTargetDictionary ?? {};
      const target = Object.keys(dict).find((key) => dict[key] === t.index) ?? String(t.index);
      keyframeTracks.push(new NumberKeyframeTrack(`${nodeName(t.mesh)}.morphTargetInfluences[${target}]`, times, values[k]));
    });
  }
  return new AnimationClip(name, Math.max(tracks.duration, frames > 0 ? (frames - 1) / tracks.fps : 0), keyframeTracks);
}
