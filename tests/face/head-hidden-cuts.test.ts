// The committed head leaves out geometry no viewpoint sees (issue 5: software WebGL pays per triangle): the back of each eyeball stays hidden behind the lids at the eyeball slider's extremes, the teeth still reach past the lip corners, and the whole head keeps within the triangle goal.
import { beforeAll, describe, expect, it } from 'vitest';
import type { BufferAttribute, Mesh } from 'three';
import type { MpegHead } from '../../src/face/mpeg-head.js';
import { loadCommittedHead } from './committed-head.js';

let head: MpegHead;

beforeAll(async () => {
  head = await loadCommittedHead();
});

/** Angle (rad) between +z and p − c. */
function fromFront(p: number[], c: number[]): number {
  const d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
  return Math.acos(d[2] / Math.hypot(d[0], d[1], d[2]));
}

/** Positions of a mesh's vertices on edges used by one triangle only. */
function border(mesh: Mesh): number[][] {
  const pos = mesh.geometry.getAttribute('position') as BufferAttribute, idx = mesh.geometry.getIndex()!;
  const use = new Map<string, number>();
  for (let t = 0; t < idx.count; t += 3) for (let c = 0; c < 3; c++) {
    const a = idx.getX(t + c), b = idx.getX(t + ((c + 1) % 3));
    const k = a < b ? `${a},${b}` : `${b},${a}`;
    use.set(k, (use.get(k) ?? 0) + 1);
  }
  const out: number[][] = [];
  for (const [k, n] of use) if (n === 1) for (const v of k.split(',').map(Number)) out.push([pos.getX(v), pos.getY(v), pos.getZ(v)]);
  return out;
}

describe('geometry nobody sees is left out of models/head.glb', () => {
  it('each eyeball is open only at its back, farther round than the lid opening reaches with the eyeball turned 0.4 rad (the head page slider range)', () => {
    for (const [eye, lid] of [['eye_l', ['3.7', '3.11', '3.1', '3.3']], ['eye_r', ['3.8', '3.12', '3.2', '3.4']]] as const) {
      const c = head.meta.eyeCentres[eye];
      const open = border(head.object.getObjectByName(eye) as Mesh);
      expect(open.length).toBeGreaterThan(0);
      const cut = Math.min(...open.map((p) => fromFront(p, c)));
      // the lid opening's farthest points from the front: the canthi and the mid lid edges
      const opening = Math.max(...lid.map((k) => fromFront(head.meta.fdp[k].position, c)));
      expect(cut).toBeGreaterThan(opening + 0.4 + 0.25);
    }
  });

  it('the upper teeth reach past the lip corners (only the molars behind the cheeks are left out)', () => {
    const pos = (head.object.getObjectByName('teeth_upper') as Mesh).geometry.getAttribute('position') as BufferAttribute;
    let maxX = 0;
    for (let v = 0; v < pos.count; v++) maxX = Math.max(maxX, Math.abs(pos.getX(v)));
    const corner = Math.abs(head.meta.fdp['2.4'].position[0]);
    expect(maxX).toBeGreaterThan(corner);
  });

  it('draws at most 17 000 triangles in all (issue 5: software WebGL pays ≈ 1 µs per triangle)', () => {
    let tris = 0;
    head.object.traverse((o) => { const m = o as Mesh; if (m.isMesh) tris += m.geometry.getIndex()!.count / 3; });
    expect(tris).toBeLessThanOrEqual(17000);
  });
});
