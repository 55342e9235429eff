// The head's eyelids (FAPs 19–22, FDP group 3): lid shells facing outward (drawn front-faced), a closing upper lid that stays clear of the eyeball along its whole morph path, closes onto the lower lid's edge and stays under the skin outside the opening.
import { beforeAll, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { BufferAttribute, Mesh } from 'three';
import type { MpegHead } from '../../src/face/mpeg-head.js';
import { loadCommittedHead } from './committed-head.js';
import { buildLid, eyeCentre } from '../../scripts/head/eyes.js';
import { headSdf } from '../../scripts/head/head-sdf.js';
import { outsideOpening } from '../../scripts/head/eye-opening.js';
import { fapDisplacement, type DeformAnchors } from '../../scripts/head/deform.js';

let head: MpegHead;
let lids: Mesh;

beforeAll(async () => {
  head = await loadCommittedHead();
  head.object.traverse((o) => { if (o.name === 'lid_shells') lids = o as Mesh; });
});

type V = [number, number, number];
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V, b: V) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: V) => Math.hypot(a[0], a[1], a[2]);

function vertex(i: number): V {
  const p = lids.geometry.getAttribute('position') as BufferAttribute;
  return [p.getX(i), p.getY(i), p.getZ(i)];
}

/** The centre of the eye a point belongs to. */
function centreOf(p: V): V {
  return head.meta.eyeCentres[p[0] > 0 ? 'eye_l' : 'eye_r'] as V;
}

/** The cornea's apex: the farthest any part of the eyeball reaches from its centre, at any rotation. */
const EYEBALL_REACH = 0.0128;

describe('eyelids of models/head.glb', () => {
  it('are one mesh, lid_shells, apart from the ears (ear_shells)', () => {
    expect(lids).toBeDefined();
    expect(head.meta.fdp['3.1'].mesh).toBe('lid_shells');
    const ears = Object.entries(head.meta.fdp).filter(([k]) => k.startsWith('10.'));
    expect(ears.length).toBeGreaterThan(0);
    for (const [, f] of ears) expect(f.mesh).toBe('ear_shells');
  });

  it('face outward: the shell away from its eye centre, the rim strip toward the opening (so front faces suffice)', () => {
    const idx = lids.geometry.getIndex()!;
    let shell = 0, rim = 0;
    for (let t = 0; t < idx.count; t += 3) {
      const a = vertex(idx.getX(t)), b = vertex(idx.getX(t + 1)), c = vertex(idx.getX(t + 2));
      const u = sub(b, a), v = sub(c, a);
      const n: V = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      const m: V = [(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3];
      const e = centreOf(m), rel = sub(m, e);
      const inner = Math.min(len(sub(a, e)), len(sub(b, e)), len(sub(c, e)));
      if (inner > 0.013) { // the shell
        expect(dot(n, rel)).toBeGreaterThan(0);
        shell++;
      } else { // the rim turning in to the eyeball: faces down on the upper lid, up on the lower (between the canthi)
        const phi = Math.atan2(Math.abs(rel[0]), rel[2]);
        if (phi > 0.85) continue;
        const pitch = Math.asin(rel[1] / len(rel));
        expect(Math.sign(n[1])).toBe(pitch > 0.07 * phi ? -1 : 1);
        rim++;
      }
    }
    expect(shell).toBeGreaterThan(1000);
    expect(rim).toBeGreaterThan(100);
  });

  it('a closing upper lid stays clear of the eyeball (at any rotation) at every amount from open to closed: property over amount and vertex', () => {
    const base = lids.geometry.getAttribute('position') as BufferAttribute;
    for (const fap of [19, 20]) {
      const d = head.morphTarget('lid_shells', fap)!;
      const moving: number[] = [];
      for (let i = 0; i < base.count; i++) if (Math.abs(d[3 * i]) + Math.abs(d[3 * i + 1]) + Math.abs(d[3 * i + 2]) > 1e-6 && len(sub(vertex(i), centreOf(vertex(i)))) > 0.013) moving.push(i);
      expect(moving.length).toBeGreaterThan(100);
      fc.assert(fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom(...moving), (t, i) => {
        const p = vertex(i), q: V = [p[0] + t * d[3 * i], p[1] + t * d[3 * i + 1], p[2] + t * d[3 * i + 2]];
        return len(sub(q, centreOf(p))) > EYEBALL_REACH + 0.0001;
      }), { numRuns: 3000 });
      // and the worst case over the moving vertices at half closure, where the straight path sags most
      let worst = Infinity;
      for (const i of moving) {
        const p = vertex(i);
        worst = Math.min(worst, len(sub([p[0] + 0.5 * d[3 * i], p[1] + 0.5 * d[3 * i + 1], p[2] + 0.5 * d[3 * i + 2]], centreOf(p))));
      }
      expect(worst).toBeGreaterThan(EYEBALL_REACH + 0.0001);
    }
  });

  it('closed (FAP 19/20 = 1024: one IRISD0 down), the upper lid edge lies on the lower lid edge: FDP 3.1/3.2 come down to 3.3/3.4', () => {
    for (const [fap, up, low] of [[19, '3.1', '3.3'], [20, '3.2', '3.4']] as const) {
      const influence = (head.measures.IRISD0 * 1e-3) / head.meta.morphs[String(fap)].ref; // FAP 1024 × IRISD (IRISD0 / 1024)
      const s = head.meta.fdp[up], d = head.morphTarget('lid_shells', fap)!;
      const y = s.position[1] + influence * d[3 * s.vertex + 1];
      expect((s.position[1] - y) * 1000).toBeCloseTo(head.measures.IRISD0, 1);
      expect(Math.abs(y - head.meta.fdp[low].position[1])).toBeLessThan(0.0003);
    }
  });
});

describe('eyelids of the generator', () => {
  it('the lid shells stay under the skin outside the skin\'s opening, open, half and fully closed (no straight lid edge against the brow, no lid flare against the cheek)', () => {
    const out: V = [0, 0, 0];
    for (const [side, upper] of [[1, true], [-1, true], [1, false], [-1, false]] as const) {
      const part = buildLid(side, upper), c = eyeCentre(side), fap = (upper ? 19 : 21) + (side > 0 ? 0 : 1);
      let checked = 0;
      for (let i = 0; i < part.positions.length / 3; i++) {
        const p0: V = [part.positions[3 * i], part.positions[3 * i + 1], part.positions[3 * i + 2]];
        fapDisplacement(fap, 0.011, { p: p0, part: part.kind, lower: 0 }, {} as DeformAnchors, out);
        for (const t of [0, 0.25, 0.5, 0.75, 1]) {
          const p: V = [p0[0] + t * out[0], p0[1] + t * out[1], p0[2] + t * out[2]];
          const rel = sub(p, c), r = len(rel);
          if (outsideOpening(Math.atan2(rel[0], rel[2]) * side, Math.asin(rel[1] / r), side) < 0.04) continue; // 0.04 rad outside the opening: the thicker lid edge may touch the skin right at it
          expect(headSdf(p)).toBeLessThan(0.0001);
          checked++;
        }
      }
      expect(checked).toBeGreaterThan(500);
    }
  });
});
