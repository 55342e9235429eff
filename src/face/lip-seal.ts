// Rounded lips meet between the aperture and the corners (issue 11.4): the lateral seal morphs take back the midpoint FAPs' opening toward the corners — the inner contour's (8–11) and the outer contour's (55–58) — as the inner lip corners (FAPs 6/7, ISO/IEC 14496-2 2.4/2.5) are drawn in beyond the outer ones (53/54, 8.3/8.4).
import type { Mesh } from 'three';
import type { FapFrame } from '../core/fap.js';
import type { Fapu } from '../core/fapu.js';

/**
 * The seal morph targets, per side and lip, and the midpoint FAP whose opening each takes back: built in
 * scripts/head/deform.ts as that FAP's own vertical displacement times a shape that is 0 at the middle points
 * (2.6–2.9, 8.5–8.8 keep their FAPs' meaning) and 1 from SEAL_END (0.75) of the half-width to the corner, at an
 * opening of LIP_SEAL_REF metres. The inner-contour seals (8–11) bring the lips' edges together; the outer-contour
 * seals (55–58, since 17 Dec evening) bring their vermilion borders back to the neutral face's there, so the sealed
 * lateral lips are closed lips of their resting thickness, not lips stretched open round a closed slit.
 */
export const LIP_SEAL_TARGETS: ReadonlyArray<{ name: string; fap: number; inner: number; outer: number }> = [
  { name: 'lip_seal_l_upper', fap: 8, inner: 6, outer: 53 }, { name: 'lip_seal_r_upper', fap: 9, inner: 7, outer: 54 },
  { name: 'lip_seal_l_lower', fap: 10, inner: 6, outer: 53 }, { name: 'lip_seal_r_lower', fap: 11, inner: 7, outer: 54 },
  { name: 'lip_seal_l_upper_outer', fap: 55, inner: 6, outer: 53 }, { name: 'lip_seal_r_upper_outer', fap: 56, inner: 7, outer: 54 },
  { name: 'lip_seal_l_lower_outer', fap: 57, inner: 6, outer: 53 }, { name: 'lip_seal_r_lower_outer', fap: 58, inner: 7, outer: 54 },
];

/** The midpoint opening (m) a seal target is built for. */
export const LIP_SEAL_REF = 0.01;

/**
 * How far (m) the inner corner must be drawn in beyond the outer one for the lateral lips to be sealed wholly: 0.15 of
 * the head's half mouth width (25.8 mm), i.e. the aperture's edge at 0.85 of it, where the seal shape (whole from
 * 0.75) has closed the lips. (5.2 mm with the shape whole from 0.85 in the first version of 17 Dec: /o/'s aperture
 * ended nearer the corners; 37/70 at 20°/35° then against 39/70 now.)
 * The core's /o1/ draws its inner corners 6 mm beyond the outer ones (sealed), /u1/ 18 mm (its midpoints are closed
 * already), unrounded vowels not at all (no seal).
 */
export const LIP_SEAL_FULL_DRAW = 0.004;

/** One seal target on one mesh. */
export interface LipSealBinding {
  influences: number[];
  index: number;
  target: number; // index into LIP_SEAL_TARGETS
}

/** The seal targets of the head's meshes (none on a head built without them: then the seal does nothing). */
export function findLipSeals(meshes: readonly Mesh[]): LipSealBinding[] {
  const out: LipSealBinding[] = [];
  for (const mesh of meshes) {
    const dict = mesh.morphTargetDictionary, infl = mesh.morphTargetInfluences;
    if (!dict || !infl) continue;
    LIP_SEAL_TARGETS.forEach((t, target) => {
      const index = dict[t.name];
      if (index !== undefined) out.push({ influences: infl, index, target });
    });
  }
  return out;
}

/**
 * The seal's influence for target t of a frame: that lip's opening at the middle point (m, from its FAP in MNS; at
 * most the gap between the two lips' contours there, so lips pressed together are never pulled across each other) times how
 * far the inner corner is drawn in beyond the outer one (0..1).
 */
export function lipSealInfluence(t: { fap: number; inner: number; outer: number }, frame: FapFrame, fapu: Fapu): number {
  // stretch FAPs are positive outward on both sides (6/53 toward +x, 7/54 toward −x): drawn in = outer − inner
  const draw = (frame[t.outer] - frame[t.inner]) * fapu.MW / 1000;
  if (draw <= 0) return 0;
  // 8/9 (55/56) positive lower the upper lip, 10/11 (57/58) positive raise the lower one: a negative value opens
  const first = t.fap >= 55 ? 55 : 8;
  const upperFap = t.fap - first < 2 ? t.fap : t.fap - 2, lowerFap = upperFap + 2;
  const gap = -(frame[upperFap] + frame[lowerFap]) * fapu.MNS / 1000;
  const opening = Math.min(gap, -frame[t.fap] * fapu.MNS / 1000);
  if (opening <= 0) return 0;
  return (opening / LIP_SEAL_REF) * Math.min(1, draw / LIP_SEAL_FULL_DRAW);
}

/** Per-target influences of the current frame (one per LIP_SEAL_TARGETS entry), reused: no allocation per frame. */
const values = new Float64Array(LIP_SEAL_TARGETS.length);

/** Writes the seal targets' influences for `frame` (after the morph map): each target's value once, then every mesh's binding; no allocation. */
export function applyLipSeals(seals: readonly LipSealBinding[], frame: FapFrame, fapu: Fapu): void {
  if (seals.length === 0) return;
  for (let t = 0; t < LIP_SEAL_TARGETS.length; t++) values[t] = lipSealInfluence(LIP_SEAL_TARGETS[t], frame, fapu);
  for (let k = 0; k < seals.length; k++) {
    const s = seals[k];
    s.influences[s.index] = values[s.target];
  }
}
