// The palpebral opening of the generated head (MPEG-4 neutral face: lid edges tangent to the iris, FDP 3.1–3.12) and the skin that wraps the lids round it (the orbital fill).
import type { V3 } from './sdf.js';
import { smoothstep, smin } from './sdf.js';
import { EYE, LID_R, LID_R_LOWER } from './landmarks.js';

/** Yaw (rad, times the side, positive toward the ear) of the canthi, where the lid edges meet. */
export const CANTHUS = 0.98;

/** Upper lid edge pitch (rad) at yaw phi: tangent to the iris top at phi = 0, closed beyond the canthi. */
export function upperLidEdge(phi: number, _side: 1 | -1): number {
  const u = Math.min(1, Math.abs(phi) / CANTHUS);
  const tilt = 0.07 * phi; // outer canthus a little higher (on both eyes: phi is toward the ear on both)
  return Math.asin(EYE.irisR / LID_R) * Math.pow(1 - u * u, 0.55) + tilt;
}

/** Lower lid edge pitch (rad) at yaw phi: tangent to the iris bottom at phi = 0. */
export function lowerLidEdge(phi: number, _side: 1 | -1): number {
  const u = Math.min(1, Math.abs(phi) / CANTHUS);
  const tilt = 0.07 * phi;
  return -Math.asin(EYE.irisR / LID_R_LOWER) * Math.pow(1 - u * u, 0.75) + tilt;
}

/**
 * Share of the full closing rotation a lid column at yaw phi takes: the lids' opening there over the opening at
 * the middle, so a fully closed upper lid lands on the lower lid's edge all along (a curved lash line meeting the
 * canthi, which do not move).
 */
export function closingShare(phi: number, side: 1 | -1): number {
  return (upperLidEdge(phi, side) - lowerLidEdge(phi, side)) / (upperLidEdge(0, side) - lowerLidEdge(0, side));
}

/** Radius (m, from the eye centre) of the skin round the opening: just over the upper lid shell above the lower lid's edge, just over the lower lid shell below it. */
export const FILL_R = LID_R + 0.00015;
export const FILL_R_LOWER = LID_R_LOWER + 0.00015;
/** How far (rad) the skin's opening reaches above the upper lid edge and below the lower one: the lids seen at rest. */
const BAND_UP = 0.11, BAND_DOWN = 0.22;
const OPEN_YAW = CANTHUS + 0.05;

/** Signed angular distance (rad) of a direction (yaw times the side, pitch) outside the skin's opening (negative inside). */
export function outsideOpening(phi: number, pitch: number, side: 1 | -1): number {
  const u = Math.min(1, Math.abs(phi) / CANTHUS);
  const top = upperLidEdge(phi, side) + BAND_UP * (1 - 0.6 * u * u);
  const bottom = lowerLidEdge(phi, side) - BAND_DOWN * (1 - 0.5 * u * u);
  const dv = Math.max(pitch - top, bottom - pitch), dh = Math.abs(phi) - OPEN_YAW;
  return -smin(-dv, -dh, 0.06); // smooth max: rounded canthi
}

/**
 * Distance-like field of the orbital fill of the eye on `side` (negative inside): a shell round the eye centre just
 * over the lid shells all round the opening, fading 0.55–0.85 rad away from it (it only fills the socket: the
 * brow's undercut, the cheek's step under the eye), sinking inside the opening (where the lids and the eyeball
 * cover it), so the skin wraps the lids along a curve instead of ending in the socket's steep walls.
 */
export function orbitalFill(p: V3, side: 1 | -1): number {
  const x = p[0] - side * EYE.x, y = p[1] - EYE.y, z = p[2] - EYE.cz;
  const r = Math.hypot(x, y, z);
  if (r < 1e-6) return -FILL_R;
  if (z < -0.004) return r; // behind the eye: no fill (the head is there anyway)
  const pitch = Math.asin(y / r), phi = Math.atan2(x, z) * side;
  const d = outsideOpening(phi, pitch, side);
  if (d > 0.85) return r;
  // over the upper lid's shell down to the lower lid's edge, over the lower lid's below it (a closed upper lid never
  // reaches below that edge; beyond the canthi each lid shell lies under its own part); beyond 0.55–0.85 rad from
  // the opening it fades (brow, cheek and temple stand out further there); inside the opening it sinks, gently at
  // first, so the skin meets the lids at a shallow angle
  const shell = FILL_R_LOWER + (FILL_R - FILL_R_LOWER) * smoothstep(-0.12, 0, pitch - lowerLidEdge(phi, side));
  const rs = d >= 0 ? shell * (1 - smoothstep(0.55, 0.85, d)) : shell - 0.0012 * smoothstep(0, -0.12, d) - 0.0093 * smoothstep(-0.08, -0.25, d);
  return r - rs;
}
