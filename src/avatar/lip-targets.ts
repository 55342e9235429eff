// Where the lip points should be this frame (mm on the data's face, face frame): from the PRPs (paper §3, with the §5 correlation rules) or from a FAP frame (ISO/IEC 14496-2 lip, jaw and corner FAPs).
import { applyCorrelationRules } from '../core/correlation-rules.js';
import { CORNER_FOLLOW, DEFAULT_LIP_READING, deriveInnerContour, innerHalfWidth, midpointShare, roundingDegree, type LipContour } from '../core/lip-contour.js';
import type { FapFrame } from '../core/fap.js';
import { DEFAULT_FACE_MEASURES, DEFAULT_FAPU, type Fapu } from '../core/fapu.js';

/**
 * The solver's rows: one coordinate of one lip point each (x toward the face's left, y up, z forward),
 * plus the inner-lip gap (upper inner y − lower inner y), which closures are judged by.
 */
export const ROW = {
  upperOuterY: 0, upperOuterZ: 1, upperInnerY: 2, upperInnerZ: 3, lowerInnerY: 4, lowerInnerZ: 5, lowerOuterY: 6, lowerOuterZ: 7,
  cornerLeftX: 8, cornerLeftY: 9, cornerRightX: 10, cornerRightY: 11, chinY: 12, gap: 13,
  upperOuterX: 14, lowerOuterX: 15, chinX: 16, cornerLeftZ: 17, cornerRightZ: 18,
  /** The inner gap halfway from the midline to each corner (FDP 2.6–2.8, 2.7–2.9): a closure closes across the mouth, not at one point. */
  gapLeft: 19, gapRight: 20,
} as const;
export const ROW_COUNT = 21;

/**
 * The row weights of a frame that asks for a closure: the inner gap halfway to the corners then counts
 * (the lips must meet across the mouth); while the lips are apart it barely does (how an avatar's lips
 * curve toward its corners is its own design, not the data's).
 */
export function closureRowWeights(): Float64Array {
  const c = defaultRowWeights();
  c[ROW.gapLeft] = c[ROW.gapRight] = 4;
  return c;
}

/**
 * How much each row counts (per mm²): lip heights and the corners' width most, protrusion a little less,
 * the corners' height and the jaw less (the data's JAW and LLH differ, and the lips are what is seen),
 * the inner gap most of all (a closure must close; halfway to the corners see closureRowWeights), the midline points' sideways drift and the corners'
 * depth barely (they only keep the solution symmetric and the corners from floating).
 */
export function defaultRowWeights(): Float64Array {
  const c = new Float64Array(ROW_COUNT);
  c[ROW.upperOuterY] = c[ROW.upperInnerY] = c[ROW.lowerInnerY] = c[ROW.lowerOuterY] = 1;
  c[ROW.upperOuterZ] = c[ROW.upperInnerZ] = c[ROW.lowerInnerZ] = c[ROW.lowerOuterZ] = 0.6;
  c[ROW.cornerLeftX] = c[ROW.cornerRightX] = 1;
  c[ROW.cornerLeftY] = c[ROW.cornerRightY] = 0.4;
  c[ROW.chinY] = 0.25;
  c[ROW.gap] = 8;
  c[ROW.gapLeft] = c[ROW.gapRight] = 0.1;
  c[ROW.upperOuterX] = c[ROW.lowerOuterX] = c[ROW.chinX] = 0.3;
  c[ROW.cornerLeftZ] = c[ROW.cornerRightZ] = 0.05;
  return c;
}

/** Scratch contour (no allocation per frame). */
const contour: LipContour = { innerULH: 0.5, innerLLH: 0.5, outerULH: 0.5, outerLLH: 0.5, UP: 0.5, LP: 0.5 };

/**
 * Lip-point targets from one frame of PRPs (`prp`: ULH, LLH, JAW, LW, UP, LP in mm from rest on the data's face, PRP_NAMES
 * order, then at index 7 the labiodental contact 0…1 as createPrpFrame has it, missing = 0; an array, not six numbers,
 * so that a call the compiler does not inline boxes nothing; the data's PRPs are the OUTER lip contour). The inner contour is derived by the core's own reading (deriveInnerContour: eversion,
 * thinning, the /f v/ contact `labiodental` 0…1) and paper §5's correlation rule. `restGap` is the
 * avatar's own inner-lip gap at rest in the same mm (0 for lips that touch at rest): the targets ask for
 * the gap the data has (never below 0: lips that would pass each other meet), not for the avatar's rest
 * gap plus the data's opening. Returns true when the frame asks for a closure (the inner lips meet).
 */
export function prpLipTargets(prp: ArrayLike<number>, correlation: boolean, restGap: RestGaps, out: Float64Array, dataMW0 = DEFAULT_FACE_MEASURES.MW0): boolean {
  const ULH = prp[0], LLH = prp[1], JAW = prp[2], LW = prp[3], UP = prp[4], LP = prp[5];
  const labiodental = prp.length > 7 ? prp[7] : 0;
  contour.outerULH = ULH;
  contour.outerLLH = LLH;
  contour.UP = UP;
  contour.LP = LP;
  deriveInnerContour(contour, LW, labiodental);
  const closure = contour.innerULH + contour.innerLLH <= 0;
  if (correlation) applyCorrelationRules(contour);
  const corner = CORNER_FOLLOW * (contour.outerULH - contour.outerLLH);
  // halfway to the corners the inner aperture shows this share of the midline opening (the core's ellipse, rounding included)
  const opening = contour.innerULH + contour.innerLLH;
  const share = midpointShare(dataMW0, LW, innerHalfWidth(dataMW0, LW, opening, roundingDegree(LW, contour.UP, contour.LP, DEFAULT_LIP_READING)));
  goal.iU = contour.innerULH;
  goal.iL = contour.innerLLH;
  goal.oU = contour.outerULH;
  goal.oL = contour.outerLLH;
  goal.UP = contour.UP;
  goal.LP = contour.LP;
  goal.JAW = JAW;
  goal.left = goal.right = LW / 2;
  goal.leftY = goal.rightY = corner;
  goal.gapLeft = goal.gapRight = share * opening;
  writeTargets(goal, restGap, out);
  return closure;
}

/** The avatar's own inner-lip gaps at rest (data-face mm, ≥ 0): at the midline and halfway to each corner. */
export interface RestGaps {
  mid: number;
  left: number;
  right: number;
}

/**
 * One frame's lip goal (data-face mm): inner and outer heights, protrusions, jaw, the corners' spread and raise, the
 * inner gap halfway to each corner. Passed as one scratch object, not 13 numbers: a call that is not inlined would box
 * each number it is given (an allocation a frame; scripts/bench-avatar.ts counts the collections).
 */
interface LipGoal {
  iU: number; iL: number; oU: number; oL: number; UP: number; LP: number; JAW: number;
  left: number; right: number; leftY: number; rightY: number; gapLeft: number; gapRight: number;
}
/** Scratch goal (no allocation per frame); doubles from the start, so its fields hold doubles in place. */
const goal: LipGoal = { iU: 0.5, iL: 0.5, oU: 0.5, oL: 0.5, UP: 0.5, LP: 0.5, JAW: 0.5, left: 0.5, right: 0.5, leftY: 0.5, rightY: 0.5, gapLeft: 0.5, gapRight: 0.5 };

/** Inner lips that would pass each other meet half way (with or without the correlation rule). */
function writeTargets(goal: LipGoal, rest: RestGaps, out: Float64Array): void {
  const restGap = rest.mid;
  let iU = goal.iU, iL = goal.iL;
  const { oU, oL, UP, LP, JAW, left, right, leftY, rightY, gapLeft, gapRight } = goal;
  if (iU + iL < 0) {
    const meet = (iU - iL) / 2;
    iU = meet;
    iL = -meet;
  }
  out[ROW.upperOuterY] = oU;
  out[ROW.upperOuterZ] = UP;
  out[ROW.upperInnerY] = iU - restGap / 2;
  out[ROW.upperInnerZ] = UP;
  out[ROW.lowerInnerY] = -iL + restGap / 2;
  out[ROW.lowerInnerZ] = LP;
  out[ROW.lowerOuterY] = -oL;
  out[ROW.lowerOuterZ] = LP;
  out[ROW.cornerLeftX] = left;
  out[ROW.cornerLeftY] = leftY;
  out[ROW.cornerRightX] = -right;
  out[ROW.cornerRightY] = rightY;
  out[ROW.chinY] = -JAW;
  out[ROW.gap] = Math.max(0, iU + iL) - restGap;
  out[ROW.upperOuterX] = out[ROW.lowerOuterX] = out[ROW.chinX] = 0;
  out[ROW.cornerLeftZ] = out[ROW.cornerRightZ] = 0.25 * (UP + LP);
  out[ROW.gapLeft] = Math.max(0, gapLeft) - rest.left;
  out[ROW.gapRight] = Math.max(0, gapRight) - rest.right;
}

/**
 * Lip-point targets from a FAP frame (FAPU of `fapu`, the face the frame was made for; default the
 * default face): inner lip mid-points from FAPs 4 and 5 (halfway to the corners 8–11), outer from 51 and 52, jaw from 3, each corner
 * from its outer stretch (53/54) and raise (59/60) — the avatar's one corner point is the lips' outer
 * corner —, protrusion from 16/17. Returns true when the inner lips are asked to meet.
 */
export function fapLipTargets(frame: FapFrame, restGap: RestGaps, out: Float64Array, fapu: Readonly<Fapu> = DEFAULT_FAPU): boolean {
  const mns = fapu.MNS, mw = fapu.MW;
  const JAW = frame[3] * mns;
  const iU = -frame[4] * mns;
  const oU = -frame[51] * mns;
  // ISO/IEC 14496-2: the lower-lip FAPs (5, 52, 10, 11) are the lip's own displacement from the neutral face, no jaw term
  // (the core's prpToFap writes them so; tests/avatar/avatar.test.ts checks it)
  const iL = -frame[5] * mns;
  const oL = -frame[52] * mns;
  const left = frame[53] * mw;
  const right = frame[54] * mw;
  const leftY = frame[59] * mns;
  const rightY = frame[60] * mns;
  // halfway to the corners: the upper lip's lm/rm point up by −FAP 8/9, the lower one's by FAP 10/11
  const gapLeft = (-frame[8] - frame[10]) * mns;
  const gapRight = (-frame[9] - frame[11]) * mns;
  goal.iU = iU;
  goal.iL = iL;
  goal.oU = oU;
  goal.oL = oL;
  goal.UP = frame[17] * mns;
  goal.LP = frame[16] * mns;
  goal.JAW = JAW;
  goal.left = left;
  goal.right = right;
  goal.leftY = leftY;
  goal.rightY = rightY;
  goal.gapLeft = gapLeft;
  goal.gapRight = gapRight;
  writeTargets(goal, restGap, out);
  return iU + iL <= 0.01;
}
