// FAP morph targets by the project's own deformation: each FAP's feature point moves by a reference amount and its region follows with bounded, smooth fall-off (ISO/IEC 14496-2 Annex C directions).
import type { V3 } from './sdf.js';
import { bump, smoothstep } from './sdf.js';
import type { PartKind } from './mesh-part.js';
import { MOUTH_W, MOUTH_Y, NOSE_BASE_Y, TMJ, EYE, LID_R, LID_R_LOWER, mouthLineY } from './landmarks.js';
import { upperLipH, lowerLipH } from './skin.js';
import { upperLidEdge, lowerLidEdge, closingShare } from './eye-opening.js';

/** Reference amount each morph target is built for: metres for translations, radians for rotations. */
export interface MorphRef { fap: number; ref: number; unit: 'm' | 'rad' }

/** Feature points the deformation needs (neutral positions). */
export interface DeformAnchors {
  chin: V3;       // 2.1
  chinBoss: V3;   // 2.10
  cheekL: V3;     // 5.1
  cheekboneL: V3; // 5.3
  alaL: V3;       // 9.1
  noseTip: V3;    // 9.3
  browL: [V3, V3, V3]; // 4.1, 4.3, 4.5
}

export const MORPH_FAPS: MorphRef[] = [
  ...[3].map((fap) => ({ fap, ref: 0.02, unit: 'm' as const })),
  ...[4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18].map((fap) => ({ fap, ref: 0.01, unit: 'm' as const })),
  ...[19, 20, 21, 22].map((fap) => ({ fap, ref: 0.011, unit: 'm' as const })),
  ...[31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42].map((fap) => ({ fap, ref: 0.01, unit: 'm' as const })),
  ...[43, 44, 45, 46].map((fap) => ({ fap, ref: 0.01, unit: 'm' as const })),
  { fap: 47, ref: 0.35, unit: 'rad' },
  ...[51, 52, 53, 54, 55, 56, 57, 58, 59, 60].map((fap) => ({ fap, ref: 0.01, unit: 'm' as const })),
  ...[61, 62, 63, 64].map((fap) => ({ fap, ref: 0.006, unit: 'm' as const })),
];

/** A vertex as the deformation sees it. */
export interface DeformVertex { p: V3; part: PartKind; lower: number }

const LIP_PARTS = new Set<PartKind>(['skin', 'lining_upper', 'lining_lower']);

/** Lateral partition of unity over the mouth: mid (2.2/2.3), left/right middle (2.6–2.9), corners (2.4/2.5). */
function lateral(s: number): { mid: number; lm: number; rm: number; cl: number; cr: number } {
  const a = Math.abs(s);
  const mid = a < 0.5 ? 0.5 + 0.5 * Math.cos((Math.PI * a) / 0.5) : 0;
  // the middle points (2.6–2.9) carry the lip out to the corner, so the lip stays whole when the jaw opens
  const m = a < 0.5 ? 1 - mid : a < 1 ? 1 : bump((a - 1) / 0.9);
  const corner = a < 0.5 ? 0 : a < 1 ? 0.5 - 0.5 * Math.cos((Math.PI * (a - 0.5)) / 0.5) : bump((a - 1) / 0.9);
  return { mid, lm: s > 0 ? m : 0, rm: s < 0 ? m : 0, cl: s > 0 ? corner : 0, cr: s < 0 ? corner : 0 };
}

/**
 * Opening profile along the mouth line (FDP 2.2 → 2.6 → 2.4): how much of the lips' vertical opening (jaw and
 * inner/outer lip FAPs) a lip vertex at s = x / half mouth width takes. 1 from the midline to the middle points
 * 2.6–2.9 (s = 0.5), so each of those FDPs moves by its FAP, then falling as 1 − u² to 0 at the corners 2.4/2.5,
 * where upper and lower lip meet: the open mouth is a lens, not a box.
 */
export function openingProfile(s: number): number {
  const a = Math.abs(s);
  if (a <= 0.5) return 1;
  if (a >= 1) return 0;
  const u = (a - 0.5) / 0.5;
  return 1 - u * u;
}

/** Share of the jaw's drop the sealed lip corners (and the lips right beside them) follow. */
export const CORNER_JAW = 0.06;

/**
 * Corner seal of a vertex: 0 where the lips open freely, 1 at the corners on the contact line. It grows toward
 * the corners as the opening profile falls, fades with distance from the contact line (over the lip and the skin
 * next to it, so the lip stretches smoothly instead of folding) and beyond the corners into the cheek.
 */
export function cornerSeal(v: DeformVertex): number {
  const [x, y, z] = v.p;
  const s = x / MOUTH_W;
  const lateral = (1 - openingProfile(s)) * (1 - smoothstep(1, 1.7, Math.abs(s)));
  if (lateral === 0) return 0;
  const dy = y - mouthLineY(x);
  switch (v.part) {
    case 'lining_upper': case 'lining_lower': return lateral * (1 - smoothstep(0.004, 0.013, Math.abs(dy)));
    case 'skin': return z < 0.02 ? 0 : lateral * bump(dy / (dy >= 0 ? 0.009 : 0.013));
    default: return 0;
  }
}

/** Inner / outer contour shares of a lip vertex, with bounded fall-off toward the nose and chin. */
function contour(v: DeformVertex): { inner: number; outer: number; up: number; low: number } {
  const [x, y, z] = v.p;
  const up = 1 - v.lower, low = v.lower;
  if (v.part !== 'skin') return { inner: 1, outer: 0, up, low };
  if (z < 0.02) return { inner: 0, outer: 0, up, low };
  const s = x / MOUTH_W;
  const dy = y - mouthLineY(x);
  const lateralFade = 1 - smoothstep(1.0, 1.9, Math.abs(s));
  let t: number, span: number, beyond: number;
  if (v.lower < 0.5) {
    const h = Math.max(0.0025, upperLipH(s));
    t = Math.max(0, dy) / h;
    span = NOSE_BASE_Y - MOUTH_Y - h - 0.0015; // zero at the nose base (9.15)
    beyond = Math.max(0, dy) - h;
  } else {
    const h = Math.max(0.003, lowerLipH(s));
    t = Math.max(0, -dy) / h;
    span = 0.02;
    beyond = Math.max(0, -dy) - h;
  }
  if (t <= 1) {
    // at the corners the inner and outer contours meet (2.4 = 8.3 on this head): there each carries half, so
    // stretch/raise of either contour moves the corner, and both together (as the core sends them) move it once
    const corner = smoothstep(0.8, 1, Math.abs(s)) * (1 - smoothstep(0.5, 1, t));
    const o = smoothstep(0, 1, t) * (1 - corner) + 0.5 * corner;
    return { inner: (1 - o) * lateralFade, outer: o * lateralFade, up, low };
  }
  const fall = bump(Math.min(1, beyond / span));
  return { inner: 0, outer: fall * lateralFade, up, low };
}

function rotateX(p: V3, cy: number, cz: number, a: number): V3 {
  const y = p[1] - cy, z = p[2] - cz;
  return [p[0], cy + y * Math.cos(a) - z * Math.sin(a), cz + y * Math.sin(a) + z * Math.cos(a)];
}

/** How much of the jaw's motion a vertex follows (open_jaw carries chin, lower teeth, lower lip, tongue). */
export function jawWeight(v: DeformVertex): number {
  const free = ((): number => {
    switch (v.part) {
      case 'teeth_lower': case 'tongue': case 'lining_lower': return 1;
      case 'cavity': return v.lower;
      case 'skin': {
        const [, y, z] = v.p;
        const neck = z > 0.055 ? 1 : smoothstep(-0.14, -0.112, y);
        const back = smoothstep(-0.035, 0.01, z);
        return v.lower * neck * back;
      }
      default: return 0;
    }
  })();
  // toward the sealed corners both lips follow the jaw alike (CORNER_JAW), so they meet there
  const seal = cornerSeal(v);
  return free + (CORNER_JAW - free) * seal;
}

/** The jaw's opening angle that lowers FDP 2.1 by `ref` metres. */
export function jawAngle(chin: V3, ref: number): number {
  let a = 0, b = 0.8;
  for (let k = 0; k < 50; k++) {
    const m = (a + b) / 2;
    if (chin[1] - rotateX(chin, TMJ.y, TMJ.z, m)[1] < ref) a = m; else b = m;
  }
  return (a + b) / 2;
}

function side(x: number, left: boolean): number {
  return left ? (x >= 0 ? 1 : 0) : x <= 0 ? 1 : 0;
}

function browWeights(v: DeformVertex, a: DeformAnchors, left: boolean): [number, number, number] {
  if (v.part !== 'skin' || v.p[2] < 0.035) return [0, 0, 0];
  const [x, y] = v.p;
  const sx = left ? x : -x; // distance toward this side
  const [i, m, o] = a.browL;
  const xi = i[0], xm = m[0], xo = o[0];
  const yb = y - (sx < xm ? i[1] + (m[1] - i[1]) * Math.max(0, (sx - xi) / (xm - xi)) : m[1] + (o[1] - m[1]) * Math.min(1, (sx - xm) / (xo - xm)));
  const vert = yb >= 0 ? bump(yb / 0.03) : bump(yb / 0.012);
  let wi: number;
  if (sx < 0) wi = 0.5 * (1 - smoothstep(0, 0.012, -sx));
  else if (sx < xi) wi = 0.5 + 0.5 * smoothstep(0, xi, sx);
  else wi = 1 - smoothstep(xi, xm, sx);
  const wm = sx < xi ? 0 : sx < xm ? smoothstep(xi, xm, sx) : 1 - smoothstep(xm, xo, sx);
  const wo = sx < xm ? 0 : sx < xo ? smoothstep(xm, xo, sx) : 1 - smoothstep(xo, xo + 0.02, sx);
  return [wi * vert, wm * vert, wo * vert];
}

function dist(a: V3, b: V3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Displacement (m) of vertex v for FAP `fap` at its reference amount, written into out. */
export function fapDisplacement(fap: number, ref: number, v: DeformVertex, a: DeformAnchors, out: V3): void {
  out[0] = out[1] = out[2] = 0;
  const [x, y, z] = v.p;
  const lipPart = LIP_PARTS.has(v.part);
  const set = (w: number, dx: number, dy: number, dz: number) => {
    out[0] = w * dx * ref; out[1] = w * dy * ref; out[2] = w * dz * ref;
  };
  switch (fap) {
    case 3: { // open_jaw: the jaw drops (and slides back a little); chin 2.1 and the lower lip move alike, as the core's lower-lip FAPs assume
      set(jawWeight(v), 0, -1, -0.25);
      return;
    }
    case 14: set(jawWeight(v), 0, 0, 1); return; // thrust_jaw: forward
    case 15: set(jawWeight(v), -1, 0, 0); return; // shift_jaw: to the right (−x)
    case 18: { // depress_chin: chin boss up
      if (v.part !== 'skin') return;
      set(bump(dist(v.p, a.chinBoss) / 0.02) * v.lower, 0, 1, 0); return;
    }
  }
  if (lipPart && ((fap >= 4 && fap <= 13) || (fap >= 16 && fap <= 17) || (fap >= 51 && fap <= 60))) {
    const s = x / MOUTH_W;
    const lat = lateral(s);
    const c = contour(v);
    const outerFap = fap >= 51;
    const n = outerFap ? fap - 47 : fap; // 51 → 4 … 60 → 13
    const share = outerFap ? c.outer : c.inner;
    const bow = 1; // outward along the face for stretch
    const open = 1 - cornerSeal(v); // the lips' vertical FAPs fade toward the sealed corners (2.4/2.5 move by 12/13)
    switch (n) {
      case 4: set(c.up * share * lat.mid * open, 0, -1, 0); return;
      case 5: set(c.low * share * lat.mid * open, 0, 1, 0); return;
      case 8: set(c.up * share * lat.lm * open, 0, -1, 0); return;
      case 9: set(c.up * share * lat.rm * open, 0, -1, 0); return;
      case 10: set(c.low * share * lat.lm * open, 0, 1, 0); return;
      case 11: set(c.low * share * lat.rm * open, 0, 1, 0); return;
      case 12: set(share * lat.cl, 0, 1, 0); return;
      case 13: set(share * lat.cr, 0, 1, 0); return;
      case 6: set(share * lat.cl * bow, 0.96, 0, -0.28); return;
      case 7: set(share * lat.cr * bow, -0.96, 0, -0.28); return;
      case 16: if (!outerFap) set(c.low * (c.inner + c.outer) * bump(s / 1.35), 0, 0, 1); return; // push_b_lip
      case 17: if (!outerFap) set(c.up * (c.inner + c.outer) * bump(s / 1.35), 0, 0, 1); return; // push_t_lip
    }
    return;
  }
  if (fap >= 19 && fap <= 22) { // eyelids: the lid slides over the eyeball along meridians about the eye centre
    const kinds: PartKind[] = ['lid_upper_l', 'lid_upper_r', 'lid_lower_l', 'lid_lower_r'];
    if (v.part !== kinds[fap - 19]) return;
    const upper = fap <= 20, sgn: 1 | -1 = fap % 2 === 1 ? 1 : -1;
    const cx = sgn * EYE.x;
    const rel: V3 = [x - cx, y - EYE.y, z - EYE.cz];
    const r = Math.hypot(rel[0], rel[1], rel[2]);
    const pitch = Math.asin(rel[1] / r), yaw = Math.atan2(rel[0], rel[2]);
    const phi = yaw * sgn;
    const edge = upper ? upperLidEdge(phi, sgn) : lowerLidEdge(phi, sgn);
    const w = upper ? 1 - smoothstep(0, 1.2, pitch - edge) : 1 - smoothstep(0, 1.2, edge - pitch);
    // at the middle the edge (FDP 3.1 / 3.3) moves `ref` vertically; elsewhere each column closes in proportion to
    // its opening, so the closed upper lid lies along the lower lid's edge and the canthi stay put
    const lidR = upper ? LID_R : LID_R_LOWER;
    const e0 = Math.asin(EYE.irisR / lidR);
    const beta = e0 + Math.asin(Math.min(1, ref / lidR - Math.sin(e0)));
    const p2 = pitch + (upper ? -1 : 1) * beta * closingShare(phi, sgn) * w;
    out[0] = r * Math.cos(p2) * Math.sin(yaw) - rel[0];
    out[1] = r * Math.sin(p2) - rel[1];
    out[2] = r * Math.cos(p2) * Math.cos(yaw) - rel[2];
    return;
  }
  if (fap >= 31 && fap <= 38) {
    const left = fap % 2 === 1;
    const [wi, wm, wo] = browWeights(v, a, left);
    switch (fap) {
      case 31: case 32: set(wi, 0, 1, 0); return;
      case 33: case 34: set(wm, 0, 1, 0); return;
      case 35: case 36: set(wo, 0, 1, 0); return;
      case 37: set(Math.max(wi, wm * 0.8), -1, 0, 0); return; // squeeze toward the nose
      case 38: set(Math.max(wi, wm * 0.8), 1, 0, 0); return;
    }
  }
  if (fap >= 39 && fap <= 42) {
    if (v.part !== 'skin') return;
    const left = fap % 2 === 1;
    const sg = left ? 1 : -1;
    const mirror: V3 = [sg * Math.abs(x), y, z];
    if (side(x, left) === 0) return;
    if (fap <= 40) {
      const c: V3 = [sg * a.cheekL[0], a.cheekL[1], a.cheekL[2]];
      set(bump(dist(mirror, c) / 0.032) * (1 - v.lower * 0.3), sg, 0, 0.15);
    } else {
      const c: V3 = [sg * a.cheekboneL[0], a.cheekboneL[1], a.cheekboneL[2]];
      set(bump(dist(mirror, c) / 0.026) * (1 - smoothstep(-0.012, 0.002, y)), 0, 1, 0);
    }
    return;
  }
  if (fap >= 43 && fap <= 47) {
    if (v.part !== 'tongue') return;
    const tip = smoothstep(0.03, 0.075, z);
    switch (fap) {
      case 43: set(tip * tip, -1, 0, 0); return; // shift_tongue_tip: to the right (−x)
      case 44: set(tip * tip, 0, 1, 0); return;
      case 45: set(tip, 0, 0, 1); return;
      case 46: set(bump((z - 0.046) / 0.032), 0, 1, 0); return;
      case 47: out[1] = Math.abs(x) * Math.tan(ref) * smoothstep(0.01, 0.04, z); return; // tongue_roll: sides up
    }
  }
  if (fap >= 61 && fap <= 64) {
    if (v.part !== 'skin' || z < 0.06) return;
    if (fap <= 62) {
      const sg = fap === 61 ? 1 : -1;
      if (side(x, fap === 61) === 0) return;
      const c: V3 = [sg * a.alaL[0], a.alaL[1], a.alaL[2]];
      set(bump(dist(v.p, c) / 0.012), sg, 0, 0);
    } else {
      const w = bump(dist(v.p, a.noseTip) / 0.022) * smoothstep(0.005, -0.01, y) * (1 - v.lower);
      if (fap === 63) set(w, 0, 1, 0); else set(w, -1, 0, 0);
    }
  }
}
