// A simple hair cap (short hair) over the skull, and ears (FDP groups 10 and 11).
import type { V3 } from './sdf.js';
import { smoothstep, bump } from './sdf.js';
import { headSdf } from './head-sdf.js';
import { CENTRE } from './landmarks.js';
import { castRay } from './skin.js';
import { type MeshPart, newPart, pushVertex, mix3, gridQuads } from './mesh-part.js';

const HAIR: V3 = [0.2, 0.12, 0.075];
const HAIR_TIP: V3 = [0.3, 0.19, 0.12];
const EAR: V3 = [0.91, 0.66, 0.56];
const EAR_IN: V3 = [0.8, 0.52, 0.46];

/** Polar angle (from +y, rad) of the hairline around the head; phi = 0 is the forehead. */
export function hairlineTheta(phi: number): number {
  const a = Math.abs(phi);
  const deg = a < 0.35 ? 46 + 2 * smoothstep(0.0, 0.35, a) // forehead
    : a < 1.2 ? 48 + 22 * smoothstep(0.35, 1.2, a)          // temples down to above the ears
    : a < 2.0 ? 70 + 6 * smoothstep(1.2, 2.0, a)            // over the ears
    : 76 + 50 * smoothstep(2.0, 2.9, a);                    // behind the ears down to the nape
  return (deg * Math.PI) / 180;
}

/**
 * The skin below this fraction of the hairline's polar angle is left out (build-head.ts): the cap stands ≥ 4.5 mm
 * off the skull there (its thickness only starts to fall at 0.8 of the way to the hairline), so no viewpoint sees it.
 */
export const UNDER_HAIR = 0.85;

function hairThickness(p: V3, t: number): number {
  const crown = 0.005 + 0.014 * smoothstep(0.0, 0.1, p[1]) + 0.005 * smoothstep(0.0, -0.08, p[2]) + 0.005 * smoothstep(0.045, 0.07, Math.abs(p[0])) * smoothstep(-0.01, 0.03, p[1]);
  return crown * (1 - smoothstep(0.8, 1, t)) - 0.0012 * smoothstep(0.9, 1, t);
}

const HAIR_COLS = 72, HAIR_ROWS = 11;

/** Azimuth of hair column j (0 = the forehead; evenly spaced: sparser columns at the back let the skin poke through the hairline there). */
function hairPhi(j: number): number {
  return -Math.PI + (2 * Math.PI * j) / HAIR_COLS;
}

/** Index of the hair vertex on the hairline (last row) nearest azimuth phi. */
export function hairEdgeVertex(phi: number): number {
  let best = 0;
  for (let j = 1; j < HAIR_COLS; j++) if (Math.abs(hairPhi(j) - phi) < Math.abs(hairPhi(best) - phi)) best = j;
  return HAIR_ROWS * HAIR_COLS + best;
}

export function buildHair(): MeshPart {
  const part = newPart('hair', 'hair', 'hair');
  const cols = HAIR_COLS, rows = HAIR_ROWS;
  const idx: number[][] = [];
  for (let i = 0; i <= rows; i++) {
    const t = 1 - (1 - (i + 0.3) / (rows + 0.3)) ** 1.5; // rows closer toward the hairline, where the cap thins and meets the skin
    const row: number[] = [];
    for (let j = 0; j < cols; j++) {
      const phi = hairPhi(j);
      const th = hairlineTheta(phi) * t;
      const d: V3 = [Math.sin(th) * Math.sin(phi), Math.cos(th), Math.sin(th) * Math.cos(phi)];
      const base = castRay(CENTRE, d, headSdf);
      const thick = hairThickness(base, t);
      const p: V3 = [base[0] + d[0] * thick, base[1] + d[1] * thick, base[2] + d[2] * thick];
      const streak = 0.5 + 0.5 * Math.sin(phi * 23 + t * 9);
      row.push(pushVertex(part, p, mix3(HAIR, HAIR_TIP, 0.1 * streak * t)));
    }
    idx.push(row);
  }
  // crown cap
  const top = castRay(CENTRE, [0, 1, 0], headSdf);
  const pole = pushVertex(part, [top[0], top[1] + hairThickness(top, 0), top[2]], HAIR);
  for (let j = 0; j < cols; j++) part.indices.push(pole, idx[0][j], idx[0][(j + 1) % cols]);
  gridQuads(part, idx, true);
  return part;
}

/** An ear: a thin, tilted disc with a rim and a hollow (concha). */
export function buildEar(side: 1 | -1): MeshPart {
  const part = newPart(side > 0 ? 'ear_l' : 'ear_r', 'ear', 'skin');
  const rings = 8, segs = 18; // small at 640×480
  const idx: number[][] = [];
  const c: V3 = [side * 0.0695, -0.019, -0.008];
  for (let i = 0; i <= rings; i++) {
    const a = (Math.PI * i) / rings; // 0: outward face centre … π: inward face centre
    const row: number[] = [];
    for (let j = 0; j < segs; j++) {
      const b = (2 * Math.PI * j) / segs;
      let lx = Math.cos(a), ly = Math.sin(a) * Math.sin(b), lz = Math.sin(a) * Math.cos(b);
      // ear outline: taller than wide, lobe narrower
      const hy = 0.031, hz = ly > 0 ? 0.019 : 0.015;
      const rim = Math.sin(a) ** 0.6;
      let thick = 0.0065;
      const hollow = lx > 0 ? 0.8 * bump((Math.sin(a)) / 0.75) : 0;
      lx = lx * thick * (1 - hollow) + (lx > 0 ? -0.0025 * hollow : 0);
      const p: V3 = [c[0] + side * (lx + 0.006 * rim), c[1] + ly * hy, c[2] + lz * hz];
      // tilt back about x and flare out
      const ty = p[1] - c[1], tz = p[2] - c[2];
      const tilt = 0.22;
      const y2 = ty * Math.cos(tilt) - tz * Math.sin(tilt), z2 = ty * Math.sin(tilt) + tz * Math.cos(tilt);
      const flare = 0.12 * (z2 < 0 ? 1 : 0.4);
      const x2 = p[0] - side * z2 * flare * 0.5;
      row.push(pushVertex(part, [x2, c[1] + y2, c[2] + z2], mix3(EAR, EAR_IN, hollow)));
      void thick;
    }
    idx.push(row);
  }
  gridQuads(part, idx, true);
  return part;
}
