// The committed head's skin (split by FAPs into four meshes, the static one and the sides of the jaw/cheek one simplified) is closed wherever it can be seen: its only open borders are the lip slit, the neck's cut end and the patch left out under the hair cap.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { BufferAttribute, Mesh, Object3D } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { hairlineTheta, UNDER_HAIR } from '../../scripts/head/hair.js';
import { CENTRE, MOUTH_Y, MOUTH_W } from '../../scripts/head/landmarks.js';

const SKIN = ['skin', 'skin_face', 'skin_lips', 'skin_brow'];
type P3 = [number, number, number];

function load(): Promise<Object3D> {
  const buf = readFileSync('models/head.glb');
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
  return new Promise((ok, fail) => new GLTFLoader().parse(ab, '', (g) => ok(g.scene), fail));
}

/** Edges (keyed by their end positions) and how many triangles of the given meshes use each; `part` is the size
 * (triangles) of the connected piece the edge belongs to (the eyebrow ribbons are small pieces of their own). */
function edgeUse(scene: Object3D, names: string[]): Map<string, { n: number; a: P3; b: P3; part: number }> {
  const out = new Map<string, { n: number; a: P3; b: P3; part: number }>();
  const parent = new Map<string, string>();
  const find = (k: string): string => { let r = k; while (parent.get(r) !== r) r = parent.get(r)!; parent.set(k, r); return r; };
  const join = (a: string, b: string) => { for (const k of [a, b]) if (!parent.has(k)) parent.set(k, k); parent.set(find(a), find(b)); };
  const tris: string[] = [];
  for (const name of names) {
    const mesh = scene.getObjectByName(name) as Mesh;
    const pos = mesh.geometry.getAttribute('position') as BufferAttribute;
    const idx = mesh.geometry.getIndex()!;
    const at = (i: number): P3 => [pos.getX(i), pos.getY(i), pos.getZ(i)];
    for (let t = 0; t < idx.count; t += 3) for (let c = 0; c < 3; c++) {
      const a = at(idx.getX(t + c)), b = at(idx.getX(t + ((c + 1) % 3)));
      const ka = a.join(','), kb = b.join(',');
      const k = ka < kb ? `${ka}|${kb}` : `${kb}|${ka}`;
      const e = out.get(k);
      if (e) e.n++; else out.set(k, { n: 1, a, b, part: 0 });
      join(ka, kb);
      if (c === 0) tris.push(ka);
    }
  }
  const size = new Map<string, number>();
  for (const t of tris) size.set(find(t), (size.get(find(t)) ?? 0) + 1);
  for (const e of out.values()) e.part = size.get(find(e.a.join(','))) ?? 0;
  return out;
}

/** Where the skin may be open: the lip slit, the neck's cut end, under the hair cap (left out, see build-head.ts). */
function allowedOpening(p: P3): boolean {
  const slit = Math.abs(p[0]) <= MOUTH_W * 1.05 && Math.abs(p[1] - MOUTH_Y) < 0.004 && p[2] > 0.06;
  return slit || p[1] < -0.2 || underHair(p);
}

/** Well inside the hair cap (polar angle from the centre below UNDER_HAIR + 0.05 of the hairline's: the cut's triangles reach a little past it). */
function underHair(p: P3): boolean {
  const x = p[0] - CENTRE[0], y = p[1] - CENTRE[1], z = p[2] - CENTRE[2];
  return Math.acos(y / Math.hypot(x, y, z)) < (UNDER_HAIR + 0.05) * hairlineTheta(Math.atan2(x, z));
}

describe('the skin of models/head.glb', () => {
  let scene: Object3D;
  beforeAll(async () => { scene = await load(); });

  /** Open edges of the skin outside the allowed openings, and stray pieces outside the hair. */
  function cracks(sc: Object3D): { bad: string[]; stray: number; ribbons: number } {
    const edges = [...edgeUse(sc, SKIN).values()];
    const skinSize = Math.max(...edges.map((e) => e.part));
    // the other pieces: the eyebrow ribbons (22 × 6 quads each, lying over the skin) and a few triangles kept
    // under the hair round feature-point vertices (11.4, 11.6)
    const other = edges.filter((e) => e.part < skinSize);
    const stray = other.filter((e) => e.part !== 264 && !(underHair(e.a) && underHair(e.b))).length;
    const open = edges.filter((e) => e.n === 1 && e.part === skinSize);
    const bad = open.filter((e) => !(allowedOpening(e.a) && allowedOpening(e.b))).map((e) => `${e.a.map((v) => v.toFixed(4))} – ${e.b.map((v) => v.toFixed(4))}`);
    return { bad, stray, ribbons: other.filter((e) => e.part === 264).length };
  }

  it('has no open edge on the visible face, head or neck (the split and the static-skin simplification leave no crack)', () => {
    const c = cracks(scene);
    expect(c.bad).toEqual([]);
    expect(c.stray).toBe(0);
    expect(c.ribbons).toBeGreaterThan(0);
  });

  it('the crack check finds a hole: one static-skin triangle on the neck taken out', () => {
    const sc = scene.clone(true);
    const mesh = sc.getObjectByName('skin') as Mesh;
    const g = mesh.geometry.clone();
    const idx = Array.from(g.getIndex()!.array);
    const pos = g.getAttribute('position') as BufferAttribute;
    const t = idx.findIndex((v, k) => k % 3 === 0 && pos.getY(v) < -0.13 && pos.getY(v) > -0.18 && pos.getZ(v) > 0) / 3;
    expect(t).toBeGreaterThanOrEqual(0);
    idx.splice(3 * t, 3);
    g.setIndex(idx);
    mesh.geometry = g;
    expect(cracks(sc).bad.length).toBeGreaterThanOrEqual(3);
  });

  it('uses no edge more than twice (manifold after simplification)', () => {
    const over = [...edgeUse(scene, SKIN).values()].filter((e) => e.n > 2);
    expect(over.length).toBe(0);
  });

  it('keeps its budget: at most 28 000 triangles in all, the static skin under a third of the moving skin', () => {
    let tris = 0;
    scene.traverse((o) => { const m = o as Mesh; if (m.isMesh) tris += m.geometry.getIndex()!.count / 3; });
    expect(tris).toBeLessThanOrEqual(28000);
    const count = (n: string) => (scene.getObjectByName(n) as Mesh).geometry.getIndex()!.count / 3;
    expect(count('skin')).toBeLessThan((count('skin_face') + count('skin_lips') + count('skin_brow')) / 3);
  });
});
