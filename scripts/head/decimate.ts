// Error-bounded mesh simplification of the skin by half-edge collapses with quadric error metrics (Garland & Heckbert 1997): the static skin (scalp, back of the head, neck), and the moving skin away from the mouth and eyes where every FAP target stays within a tolerance, so software WebGL draws fewer triangles where nothing is seen in detail.
import type { MeshData } from './split.js';

export interface DecimateOptions {
  /** Largest RMS distance (m) of a collapsed vertex's original planes from where it goes. */
  maxError: number;
  /** Largest colour difference (linear RGB, max channel) between the collapsed vertex and its target. */
  maxColour: number;
  /** Smallest cosine between a vertex's normal and its target's normal. */
  minNormalDot: number;
  /** Vertices (of this mesh) that must stay: feature points; the mesh's open borders are kept anyway. */
  locked: Set<number>;
  /** For a mesh with morph targets: the largest difference (m) between a collapsed vertex's displacement and its
   * target's, in every target (so the deformed surface stays as close as the rest one). Required then. */
  morphTolerance?: number;
  /** A tighter (or looser) error bound for some vertices: replaces maxError for vertex v (default: maxError everywhere). */
  maxErrorAt?: (v: number) => number;
  /** Which vertices may be collapsed at all (default: every one not locked). */
  movable?: (v: number) => boolean;
}

/**
 * Collapses vertices of `mesh` into neighbours while the result stays within `maxError` of the surface, keeps
 * colours and normals, flips no triangle and keeps the mesh manifold. Border vertices (shared with the other
 * skin pieces) never move, so no cracks open. Deterministic: passes over all edges in index order, each pass
 * collapsing the cheapest independent candidates. Returns the new mesh and old → new vertex indices (−1: gone).
 */
export function decimate(mesh: Omit<MeshData, 'remap'>, o: DecimateOptions): { mesh: Omit<MeshData, 'remap'>; remap: Int32Array } {
  if (mesh.morphs.length && o.morphTolerance === undefined) throw new Error(`decimate: ${mesh.name} has morph targets; give morphTolerance to simplify it`);
  const P = mesh.positions, N = mesh.normals, C = mesh.colors;
  const n = P.length / 3;
  const tris = mesh.indices.slice();
  const alive = new Uint8Array(tris.length / 3).fill(1);
  const vTris: number[][] = Array.from({ length: n }, () => []);
  for (let t = 0; t < tris.length / 3; t++) for (let c = 0; c < 3; c++) vTris[tris[3 * t + c]].push(t);
  // quadric (a b c d plane sums: 10 coefficients) and plane count per vertex
  const Q = new Float64Array(n * 10), count = new Float64Array(n);
  for (let t = 0; t < tris.length / 3; t++) {
    const pl = plane(P, tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
    if (!pl) continue;
    for (let c = 0; c < 3; c++) { addPlane(Q, tris[3 * t + c], pl); count[tris[3 * t + c]]++; }
  }
  // border vertices: on an edge used by one triangle
  const locked = new Uint8Array(n);
  const edgeUse = new Map<number, number>();
  for (let t = 0; t < tris.length / 3; t++) for (let c = 0; c < 3; c++) {
    const a = tris[3 * t + c], b = tris[3 * t + ((c + 1) % 3)];
    const k = Math.min(a, b) * n + Math.max(a, b);
    edgeUse.set(k, (edgeUse.get(k) ?? 0) + 1);
  }
  for (const [k, u] of edgeUse) if (u !== 2) { locked[Math.floor(k / n)] = 1; locked[k % n] = 1; }
  for (const v of o.locked) locked[v] = 1;
  if (o.movable) for (let v = 0; v < n; v++) if (!o.movable(v)) locked[v] = 1;
  const morphClose = (v: number, u: number): boolean => {
    for (const m of mesh.morphs) {
      const d = m.data;
      if (Math.abs(d[3 * v] - d[3 * u]) > o.morphTolerance! || Math.abs(d[3 * v + 1] - d[3 * u + 1]) > o.morphTolerance! || Math.abs(d[3 * v + 2] - d[3 * u + 2]) > o.morphTolerance!) return false;
    }
    return true;
  };
  const target = new Int32Array(n).fill(-1);
  const neighbours = (v: number): number[] => {
    const s = new Set<number>();
    for (const t of vTris[v]) if (alive[t]) for (let c = 0; c < 3; c++) if (tris[3 * t + c] !== v) s.add(tris[3 * t + c]);
    return [...s].sort((a, b) => a - b);
  };
  for (let pass = 0; pass < 64; pass++) {
    const cand: Array<{ v: number; u: number; cost: number }> = [];
    for (let v = 0; v < n; v++) {
      if (locked[v] || target[v] >= 0 || !vTris[v].some((t) => alive[t])) continue;
      let best = -1, bestCost = Infinity;
      for (const u of neighbours(v)) {
        if (C.length && Math.max(Math.abs(C[3 * v] - C[3 * u]), Math.abs(C[3 * v + 1] - C[3 * u + 1]), Math.abs(C[3 * v + 2] - C[3 * u + 2])) > o.maxColour) continue;
        if (N[3 * v] * N[3 * u] + N[3 * v + 1] * N[3 * u + 1] + N[3 * v + 2] * N[3 * u + 2] < o.minNormalDot) continue;
        if (mesh.morphs.length && !morphClose(v, u)) continue;
        const e = evalQ(Q, v, P[3 * u], P[3 * u + 1], P[3 * u + 2]) / Math.max(1, count[v]);
        if (e < bestCost) { bestCost = e; best = u; }
      }
      const bound = o.maxErrorAt ? o.maxErrorAt(v) : o.maxError;
      if (best >= 0 && bestCost <= bound * bound) cand.push({ v, u: best, cost: bestCost });
    }
    cand.sort((a, b) => a.cost - b.cost || a.v - b.v);
    const touched = new Uint8Array(n);
    let done = 0;
    for (const { v, u } of cand) {
      if (touched[v] || touched[u]) continue;
      const nv = neighbours(v);
      if (nv.some((w) => touched[w])) continue;
      if (!collapsible(v, u, nv)) continue;
      for (const t of vTris[v]) {
        if (!alive[t]) continue;
        const has = tris[3 * t] === u || tris[3 * t + 1] === u || tris[3 * t + 2] === u;
        if (has) { alive[t] = 0; continue; }
        for (let c = 0; c < 3; c++) if (tris[3 * t + c] === v) tris[3 * t + c] = u;
        vTris[u].push(t);
      }
      for (let k = 0; k < 10; k++) Q[10 * u + k] += Q[10 * v + k];
      count[u] += count[v];
      target[v] = u;
      touched[v] = 1; touched[u] = 1;
      for (const w of nv) touched[w] = 1;
      done++;
    }
    if (!done) break;
  }

  /** Link condition (exactly two shared neighbours) and no flipped or degenerate triangle around v. */
  function collapsible(v: number, u: number, nv: number[]): boolean {
    const nu = new Set(neighbours(u));
    if (nv.filter((w) => nu.has(w)).length !== 2) return false;
    for (const t of vTris[v]) {
      if (!alive[t]) continue;
      const ids = [tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]];
      if (ids.includes(u)) continue;
      const before = normal(P, ids[0], ids[1], ids[2]);
      const moved = ids.map((x) => (x === v ? u : x));
      const after = normal(P, moved[0], moved[1], moved[2]);
      if (!before || !after) return false;
      if (before[0] * after[0] + before[1] * after[1] + before[2] * after[2] < 0.5) return false;
    }
    return true;
  }

  // compact
  const remap = new Int32Array(n).fill(-1);
  const order: number[] = [];
  const indices: number[] = [];
  for (let t = 0; t < alive.length; t++) {
    if (!alive[t]) continue;
    for (let c = 0; c < 3; c++) {
      const v = tris[3 * t + c];
      if (remap[v] < 0) { remap[v] = order.length; order.push(v); }
      indices.push(remap[v]);
    }
  }
  const pick = (src: Float32Array) => {
    const a = new Float32Array(order.length * 3);
    order.forEach((v, i) => { a[3 * i] = src[3 * v]; a[3 * i + 1] = src[3 * v + 1]; a[3 * i + 2] = src[3 * v + 2]; });
    return a;
  };
  const morphs = mesh.morphs.map((m) => ({ fap: m.fap, data: pick(m.data) }));
  return { mesh: { name: mesh.name, positions: pick(P), colors: pick(C), normals: pick(N), indices, morphs }, remap };
}

function normal(P: Float32Array, a: number, b: number, c: number): [number, number, number] | null {
  const ux = P[3 * b] - P[3 * a], uy = P[3 * b + 1] - P[3 * a + 1], uz = P[3 * b + 2] - P[3 * a + 2];
  const vx = P[3 * c] - P[3 * a], vy = P[3 * c + 1] - P[3 * a + 1], vz = P[3 * c + 2] - P[3 * a + 2];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const l = Math.hypot(nx, ny, nz);
  return l < 1e-14 ? null : [nx / l, ny / l, nz / l];
}

function plane(P: Float32Array, a: number, b: number, c: number): [number, number, number, number] | null {
  const nrm = normal(P, a, b, c);
  if (!nrm) return null;
  return [nrm[0], nrm[1], nrm[2], -(nrm[0] * P[3 * a] + nrm[1] * P[3 * a + 1] + nrm[2] * P[3 * a + 2])];
}

function addPlane(Q: Float64Array, v: number, [a, b, c, d]: [number, number, number, number]): void {
  const q = 10 * v;
  Q[q] += a * a; Q[q + 1] += a * b; Q[q + 2] += a * c; Q[q + 3] += a * d;
  Q[q + 4] += b * b; Q[q + 5] += b * c; Q[q + 6] += b * d;
  Q[q + 7] += c * c; Q[q + 8] += c * d; Q[q + 9] += d * d;
}

/** Sum of squared distances of (x, y, z) to the planes accumulated in vertex v's quadric. */
function evalQ(Q: Float64Array, v: number, x: number, y: number, z: number): number {
  const q = 10 * v;
  return Q[q] * x * x + 2 * Q[q + 1] * x * y + 2 * Q[q + 2] * x * z + 2 * Q[q + 3] * x
    + Q[q + 4] * y * y + 2 * Q[q + 5] * y * z + 2 * Q[q + 6] * y
    + Q[q + 7] * z * z + 2 * Q[q + 8] * z + Q[q + 9];
}
