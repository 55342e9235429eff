// The idle motion's blinks (FAPs 19–20: top eyelids, 1024 IRISD = closed) and saccades (FAPs 23–26: eyeball yaw/pitch in AU) on an avatar: ARKit eyeBlink*/eyeLook* shapes, VRM blink and look-at, or eye bones.
import type { Object3D } from 'three';
import type { FapFrame } from '../core/fap.js';
import type { FaceControl } from './face-controls.js';

const AU_TO_DEG = (1e-5 * 180) / Math.PI;
/** A closed top lid: one IRISD0 (1024 IRISD) down, the lid over the whole iris (as the idle motion closes it). */
const LID_CLOSED = 1024;

export interface EyeDriveParts {
  blinkLeft?: FaceControl;
  blinkRight?: FaceControl;
  /** Both eyes at once (VRM's `blink`), used when one side is missing. */
  blink?: FaceControl;
  /** ARKit eyeLook{Up,Down,In,Out}{Left,Right}. */
  look?: Partial<Record<'upLeft' | 'downLeft' | 'inLeft' | 'outLeft' | 'upRight' | 'downRight' | 'inRight' | 'outRight', FaceControl>>;
  /** VRM look-at (degrees, yaw positive toward the face's left, pitch positive down; one object the drive reuses each frame). */
  lookAt?: (gaze: { readonly yaw: number; readonly pitch: number }) => void;
  /** Eye bones turned directly (Ready Player Me / Mixamo LeftEye, RightEye). */
  bones?: { left?: Object3D; right?: Object3D };
  /** Degrees an eyeLook shape turns the eye at weight 1 (default 30). */
  eyeTurn?: number;
}

export interface EyeDrive {
  /** What drives the lids and the gaze, for the report. */
  readonly blink: string[];
  readonly look: string[];
  apply(frame: FapFrame): void;
}

const clamp01 = (x: number) => (x < 0 ? 0 : x > 1 ? 1 : x);

export function createEyeDrive(parts: EyeDriveParts): EyeDrive {
  const { blinkLeft, blinkRight, blink, look, lookAt, bones } = parts;
  const turn = parts.eyeTurn ?? 30;
  const blinkNames = [blinkLeft, blinkRight].every(Boolean) ? [blinkLeft!.name, blinkRight!.name] : blink ? [blink.name] : [];
  const lookNames = look && Object.keys(look).length ? Object.values(look).map((c) => c!.name) : lookAt ? ['VRM look-at'] : bones && (bones.left || bones.right) ? ['eye bones'] : [];
  const restLeft = bones?.left?.rotation.clone();
  const restRight = bones?.right?.rotation.clone();
  // the shapes driven, each with its slot in `weights` (written each frame, then handed over as array + index: a number
  // passed to a call the compiler does not inline is boxed, an allocation a frame; scripts/bench-avatar.ts counts them)
  const SLOT = { blinkLeft: 0, blinkRight: 1, blink: 2, upLeft: 3, downLeft: 4, outLeft: 5, inLeft: 6, upRight: 7, downRight: 8, inRight: 9, outRight: 10 } as const;
  const weights = new Float64Array(11);
  const driven: FaceControl[] = [], slots: number[] = [];
  const drive = (c: FaceControl | undefined, slot: number) => { if (c) { driven.push(c); slots.push(slot); } };
  if (blinkLeft && blinkRight) { drive(blinkLeft, SLOT.blinkLeft); drive(blinkRight, SLOT.blinkRight); }
  else drive(blink, SLOT.blink);
  if (look) for (const [key, c] of Object.entries(look)) drive(c, SLOT[key as keyof typeof look]);
  const gaze = { yaw: 0.5, pitch: 0.5 }; // the look-at's scratch (doubles from the start: held in place)
  return {
    blink: blinkNames,
    look: lookNames,
    apply(frame) {
      const l = clamp01(frame[19] / LID_CLOSED), r = clamp01(frame[20] / LID_CLOSED);
      weights[SLOT.blinkLeft] = l;
      weights[SLOT.blinkRight] = r;
      weights[SLOT.blink] = (l + r) / 2;
      // one eye's yaw (FAPs 23/24, positive toward the face's left) and pitch (FAPs 25/26, positive down), degrees → its four
      // shapes: the left eye turns out toward the face's left, the right eye in
      const yl = frame[23] * AU_TO_DEG, yr = frame[24] * AU_TO_DEG, pl = frame[25] * AU_TO_DEG, pr = frame[26] * AU_TO_DEG;
      weights[SLOT.upLeft] = clamp01(-pl / turn);
      weights[SLOT.downLeft] = clamp01(pl / turn);
      weights[SLOT.outLeft] = clamp01(yl / turn);
      weights[SLOT.inLeft] = clamp01(-yl / turn);
      weights[SLOT.upRight] = clamp01(-pr / turn);
      weights[SLOT.downRight] = clamp01(pr / turn);
      weights[SLOT.inRight] = clamp01(yr / turn);
      weights[SLOT.outRight] = clamp01(-yr / turn);
      for (let i = 0; i < driven.length; i++) driven[i].setFrom(weights, slots[i]);
      if (look) return; // the eyeLook shapes turn the eyes
      if (lookAt) {
        gaze.yaw = (yl + yr) / 2;
        gaze.pitch = (pl + pr) / 2;
        lookAt(gaze);
      } else if (bones) {
        const rad = AU_TO_DEG * (Math.PI / 180);
        if (bones.left && restLeft) bones.left.rotation.set(restLeft.x + frame[25] * rad, restLeft.y + frame[23] * rad, restLeft.z);
        if (bones.right && restRight) bones.right.rotation.set(restRight.x + frame[26] * rad, restRight.y + frame[24] * rad, restRight.z);
      }
    },
  };
}
