// Morph targets blended on the CPU (glTF 2.0 §3.7.2.2: position = base + Σ wᵢ·Δᵢ, same for normals): software WebGL pays for every morph target in every vertex of the shader, the CPU only for the vertices a target moves.
import { DynamicDrawUsage, type BufferAttribute, type Mesh } from 'three';

/** One morph target, kept only where it moves something. */
interface SparseTarget {
  vertex: Uint32Array;
  /** xyz per listed vertex. */
  dPos: Float32Array;
  dNrm: Float32Array | null;
}

export interface MorphBlend {
  readonly mesh: Mesh;
  /** The mesh's `morphTargetInfluences` (written by `applyMorphMap`, an AnimationMixer …). */
  readonly influences: number[];
  readonly targets: readonly SparseTarget[];
  /** The rest shape, over the vertex range [lo, hi) that some target moves. */
  readonly lo: number;
  readonly hi: number;
  readonly basePos: Float32Array;
  readonly baseNrm: Float32Array | null;
  /** Influences of the last blend (NaN: never blended). */
  readonly last: Float32Array;
  /** Reused upload ranges (three's `updateRanges` entries), so a blend allocates nothing. */
  readonly posRange: { start: number; count: number };
  readonly nrmRange: { start: number; count: number };
}

function sparse(delta: ArrayLike<number>, dNormal: ArrayLike<number> | null, base: ArrayLike<number> | null, baseN: ArrayLike<number> | null, count: number): SparseTarget {
  const at = (a: ArrayLike<number>, b: ArrayLike<number> | null, i: number) => (b ? a[i] - b[i] : a[i]);
  const moved: number[] = [];
  for (let v = 0; v < count; v++) {
    let any = false;
    for (let c = 0; c < 3 && !any; c++) any = at(delta, base, 3 * v + c) !== 0 || (dNormal !== null && at(dNormal, baseN, 3 * v + c) !== 0);
    if (any) moved.push(v);
  }
  const vertex = Uint32Array.from(moved);
  const dPos = new Float32Array(3 * moved.length), dNrm = dNormal ? new Float32Array(3 * moved.length) : null;
  moved.forEach((v, k) => {
    for (let c = 0; c < 3; c++) {
      dPos[3 * k + c] = at(delta, base, 3 * v + c);
      if (dNrm && dNormal) dNrm[3 * k + c] = at(dNormal, baseN, 3 * v + c);
    }
  });
  return { vertex, dPos, dNrm };
}

/**
 * Takes a mesh's morph targets over to the CPU: reads them into sparse lists and removes them from the
 * geometry, so three.js draws the blended buffers with a plain (morph-free) shader. The mesh keeps its
 * `morphTargetInfluences` and `morphTargetDictionary`; `blendMorphs` applies them. Undefined for a mesh without morphs.
 */
export function createMorphBlend(mesh: Mesh): MorphBlend | undefined {
  const g = mesh.geometry;
  const mPos = g.morphAttributes.position, mNrm = g.morphAttributes.normal;
  const influences = mesh.morphTargetInfluences;
  if (!mPos || mPos.length === 0 || !influences) return undefined;
  const pos = g.attributes.position as BufferAttribute, nrm = (g.attributes.normal as BufferAttribute | undefined) ?? null;
  const count = pos.count;
  const relative = g.morphTargetsRelative;
  const targets = mPos.map((t, i) => sparse(t.array, nrm && mNrm?.[i] ? mNrm[i].array : null, relative ? null : pos.array, relative || !nrm ? null : nrm.array, count));
  let lo = count, hi = 0;
  for (const t of targets) if (t.vertex.length) { lo = Math.min(lo, t.vertex[0]); hi = Math.max(hi, t.vertex[t.vertex.length - 1] + 1); }
  if (hi <= lo) { lo = 0; hi = 0; }
  g.morphAttributes = {};
  pos.setUsage(DynamicDrawUsage);
  nrm?.setUsage(DynamicDrawUsage);
  return {
    mesh, influences, targets, lo, hi,
    basePos: (pos.array as Float32Array).slice(3 * lo, 3 * hi),
    baseNrm: nrm ? (nrm.array as Float32Array).slice(3 * lo, 3 * hi) : null,
    last: new Float32Array(influences.length).fill(NaN),
    posRange: { start: 3 * lo, count: 3 * (hi - lo) },
    nrmRange: { start: 3 * lo, count: 3 * (hi - lo) },
  };
}

/** Writes base + Σ influence × target into the mesh's position and normal buffers when the influences changed; no allocation. */
export function blendMorphs(b: MorphBlend): boolean {
  const w = b.influences, last = b.last;
  let changed = false;
  for (let i = 0; i < w.length; i++) if (w[i] !== last[i]) { changed = true; last[i] = w[i]; }
  if (!changed || b.hi === b.lo) return false;
  const g = b.mesh.geometry;
  const pos = g.attributes.position as BufferAttribute, nrm = g.attributes.normal as BufferAttribute | undefined;
  const P = pos.array as Float32Array, N = nrm ? (nrm.array as Float32Array) : null;
  const o = 3 * b.lo;
  P.set(b.basePos, o);
  if (N && b.baseNrm) N.set(b.baseNrm, o);
  for (let t = 0; t < b.targets.length; t++) {
    const k = w[t];
    if (k === 0) continue;
    const { vertex, dPos, dNrm } = b.targets[t];
    for (let j = 0; j < vertex.length; j++) {
      const p = 3 * vertex[j], q = 3 * j;
      P[p] += k * dPos[q]; P[p + 1] += k * dPos[q + 1]; P[p + 2] += k * dPos[q + 2];
    }
    if (N && dNrm) {
      for (let j = 0; j < vertex.length; j++) {
        const p = 3 * vertex[j], q = 3 * j;
        N[p] += k * dNrm[q]; N[p + 1] += k * dNrm[q + 1]; N[p + 2] += k * dNrm[q + 2];
      }
    }
  }
  if (pos.updateRanges.length === 0) pos.updateRanges.push(b.posRange);
  pos.needsUpdate = true;
  if (nrm) {
    if (nrm.updateRanges.length === 0) nrm.updateRanges.push(b.nrmRange);
    nrm.needsUpdate = true;
  }
  return true;
}

/** A copy of one target's position deltas, dense (3 per vertex), for inspection and tests. */
export function morphDelta(b: MorphBlend, target: number): Float32Array {
  const out = new Float32Array(3 * b.mesh.geometry.attributes.position.count);
  const t = b.targets[target];
  if (!t) return out;
  t.vertex.forEach((v, j) => { out[3 * v] = t.dPos[3 * j]; out[3 * v + 1] = t.dPos[3 * j + 1]; out[3 * v + 2] = t.dPos[3 * j + 2]; });
  return out;
}
