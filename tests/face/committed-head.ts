// Test helper: the committed models/head.glb set up as an MpegHead in Node (no browser, no fetch).
import { readFileSync } from 'node:fs';
import type { Mesh } from 'three';
import { MpegHead } from '../../src/face/mpeg-head.js';

export const HEAD_GLB = 'models/head.glb';

/** Parses models/head.glb; throws (failing the test's beforeAll) with the loader's issues if it does not load. */
export async function loadCommittedHead(): Promise<MpegHead> {
  const b = readFileSync(HEAD_GLB);
  const r = await MpegHead.parse(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength), HEAD_GLB);
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.value;
}

/**
 * The lip slit's doubled vertices (the lips are cut along the contact line): [x / half mouth width, upper copy, lower
 * copy] on the lips' mesh, left to right, read at the neutral face (the copy the jaw lowers more is the lower lip's).
 */
export function slitPairs(head: MpegHead): { lips: Mesh; pairs: Array<[number, number, number]> } {
  const up = head.meta.fdp['2.2'];
  const lips = head.object.getObjectByName(up.mesh) as Mesh;
  head.reset();
  head.updateMorphs();
  const P = lips.geometry.attributes.position;
  const jaw = head.morphTarget(up.mesh, 3)!;
  const halfW = Math.abs(head.meta.fdp['2.4'].position[0] - head.meta.fdp['2.5'].position[0]) / 2;
  const y0 = P.getY(up.vertex), seen = new Map<string, number>();
  const pairs: Array<[number, number, number]> = [];
  for (let v = 0; v < P.count; v++) {
    if (Math.abs(P.getY(v) - y0) > 0.003 || P.getZ(v) < 0.05) continue;
    const k = `${P.getX(v).toFixed(7)},${P.getY(v).toFixed(7)},${P.getZ(v).toFixed(7)}`;
    const o = seen.get(k);
    if (o === undefined) { seen.set(k, v); continue; }
    const [a, c] = jaw[3 * v + 1] <= jaw[3 * o + 1] ? [o, v] : [v, o];
    pairs.push([P.getX(v) / halfW, a, c]);
  }
  pairs.sort((p, q) => p[0] - q[0]);
  return { lips, pairs };
}
