// Eyeballs (sclera, iris, pupil) and eyelid shells tangent to the iris at neutral (MPEG-4 neutral face; FDP group 3).
import type { V3 } from './sdf.js';
import { smoothstep } from './sdf.js';
import { EYE, LID_R, LID_R_LOWER } from './landmarks.js';
import { upperLidEdge, lowerLidEdge } from './eye-opening.js';
import { type MeshPart, newPart, pushVertex, mix3, gridQuads } from './mesh-part.js';

const SCLERA: V3 = [0.95, 0.93, 0.9];
const IRIS_OUT: V3 = [0.22, 0.15, 0.09];
const IRIS_IN: V3 = [0.45, 0.3, 0.16];
const PUPIL: V3 = [0.02, 0.02, 0.02];
const LID: V3 = [0.9, 0.68, 0.57];
const LID_EDGE: V3 = [0.78, 0.52, 0.47];

export function eyeCentre(side: 1 | -1): V3 {
  return [side * EYE.x, EYE.y, EYE.cz];
}

/** A UV sphere around the eye centre, pole toward +z, coloured as an eye; the cornea bulges slightly. */
export function buildEyeball(side: 1 | -1): MeshPart {
  const part = newPart(side > 0 ? 'eye_l' : 'eye_r', side > 0 ? 'eye_l' : 'eye_r', 'eye');
  const c = eyeCentre(side);
  const segs = 24;
  const irisA = Math.asin(EYE.irisR / EYE.r), pupilA = Math.asin(EYE.pupilR / EYE.r);
  const idx: number[][] = [];
  const front = pushVertex(part, [c[0], c[1], c[2] + EYE.r + 0.0008], PUPIL);
  // rings (angle from the +z pole): close at the pupil and the iris edge, where the colour changes, sparse over the
  // sclera; the back of the ball (beyond 96° from the front pole) is always inside the socket: not built (the lid
  // opening reaches ≈ 56° from the pole, 79° with the eyeball turned 0.4 rad, the head's slider range)
  const deg = Math.PI / 180;
  const rings = [pupilA - 0.025, pupilA + 0.025, 14 * deg, 18.5 * deg, 23 * deg, irisA, irisA + 0.045, irisA + 0.09, 44 * deg, 60 * deg, 78 * deg, 96 * deg];
  for (const a of rings) {
    const row: number[] = [];
    const bulge = 0.0008 * Math.max(0, 1 - (a / irisA) ** 2);
    const r = EYE.r + bulge;
    let col: V3;
    if (a < pupilA) col = PUPIL;
    else if (a < irisA) {
      const t = (a - pupilA) / (irisA - pupilA);
      col = mix3(IRIS_IN, IRIS_OUT, smoothstep(0.2, 1, t));
    } else col = mix3(IRIS_OUT, SCLERA, smoothstep(irisA, irisA + 0.08, a));
    if (a >= pupilA - 0.025 && a < pupilA + 0.025) col = mix3(PUPIL, IRIS_IN, smoothstep(pupilA - 0.025, pupilA + 0.025, a));
    for (let j = 0; j < segs; j++) {
      const b = (2 * Math.PI * j) / segs;
      row.push(pushVertex(part, [c[0] + r * Math.sin(a) * Math.cos(b), c[1] + r * Math.sin(a) * Math.sin(b), c[2] + r * Math.cos(a)], col));
    }
    idx.push(row);
  }
  for (let j = 0; j < segs; j++) part.indices.push(front, idx[0][(j + 1) % segs], idx[0][j]);
  gridQuads(part, idx, true);
  // grid here runs with angle b counter-clockwise seen from the front: flip to face outward
  for (let k = 0; k < part.indices.length; k += 3) {
    const t = part.indices[k + 1]; part.indices[k + 1] = part.indices[k + 2]; part.indices[k + 2] = t;
  }
  return part;
}

export { upperLidEdge, lowerLidEdge } from './eye-opening.js';

/** Lid columns: LID_COLS + 1 vertices per row, from yaw −1.5 to 1.5 rad about the eye centre. */
export const LID_COLS = 22;
const LID_ROWS = 7;

/** Yaw (times the side) of lid column j: closer inside the opening (|phi| < 0.98), where the lid edge is seen, sparser beyond the canthi, where the lid lies under the skin. */
export function lidPhi(j: number): number {
  const u = -1 + (2 * j) / LID_COLS;
  return 1.5 * (0.7 * u + 0.3 * u * u * u);
}

/** The lid column nearest yaw phi (times the side). */
export function lidColumn(phi: number): number {
  let best = 0;
  for (let j = 1; j <= LID_COLS; j++) if (Math.abs(lidPhi(j) - phi) < Math.abs(lidPhi(best) - phi)) best = j;
  return best;
}

/** A lid: part of a sphere shell round the eye centre from its edge to well under the skin round the opening. */
export function buildLid(side: 1 | -1, upper: boolean): MeshPart {
  const kind = (upper ? 'lid_upper_' : 'lid_lower_') + (side > 0 ? 'l' : 'r');
  const part = newPart(kind, kind as MeshPart['kind'], 'skin');
  const c = eyeCentre(side);
  const cols = LID_COLS, rows = LID_ROWS;
  const idx: number[][] = [];
  for (let i = 0; i <= rows; i++) {
    const row: number[] = [];
    const t = (i / rows) ** 1.25; // 0 at the lid edge; rows closer there, where the lid curves most
    for (let j = 0; j <= cols; j++) {
      const phi = lidPhi(j);
      const edge = upper ? upperLidEdge(phi, side) : lowerLidEdge(phi, side);
      const far = edge + (upper ? 1.05 : -0.95);
      const pitch = edge + (far - edge) * t;
      // each lid one sphere round the eye centre (the edge a little thicker): whatever part of it a closing lid
      // brings into the opening is the same smooth convex shell; beyond the opening it lies under the orbital fill's skin
      const r = (upper ? LID_R : LID_R_LOWER) + 0.0004 * Math.sin(Math.PI * Math.min(1, t * 3));
      const yaw = phi * side;
      const p: V3 = [c[0] + r * Math.cos(pitch) * Math.sin(yaw), c[1] + r * Math.sin(pitch), c[2] + r * Math.cos(pitch) * Math.cos(yaw)];
      row.push(pushVertex(part, p, mix3(LID_EDGE, LID, smoothstep(0, 0.2, t))));
    }
    idx.push(row);
  }
  gridQuads(part, idx, false);
  // the inner rim of the lid: a thin strip turning in toward the eyeball
  const rim: number[] = [];
  for (let j = 0; j <= cols; j++) {
    const phi = lidPhi(j);
    const edge = upper ? upperLidEdge(phi, side) : lowerLidEdge(phi, side);
    const r = EYE.r + 0.0002, yaw = phi * side;
    rim.push(pushVertex(part, [c[0] + r * Math.cos(edge) * Math.sin(yaw), c[1] + r * Math.sin(edge), c[2] + r * Math.cos(edge) * Math.cos(yaw)], LID_EDGE));
  }
  gridQuads(part, [rim, idx[0]], false);
  // one orientation for all four lids (the grid's winding flips with the side and with upper/lower): the shell
  // faces away from the eye centre and its rim toward the opening, so the lids can be drawn front-faced
  if ((side > 0) === upper) {
    for (let k = 0; k < part.indices.length; k += 3) {
      const t = part.indices[k + 1]; part.indices[k + 1] = part.indices[k + 2]; part.indices[k + 2] = t;
    }
  }
  return part;
}
