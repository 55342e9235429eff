// The head's shape as a smooth signed-distance field: skull, brow, eye sockets, nose, cheekbones, jaw, chin, neck.
import { type V3, sdEllipsoid, sdCapsule, sdSphere, smin, ssub } from './sdf.js';
import { EYE } from './landmarks.js';
import { orbitalFill } from './eye-opening.js';

function mirror(p: V3): V3 {
  return [Math.abs(p[0]), p[1], p[2]];
}

/** Signed distance (m) of p to the bare head surface, before lip and detail displacements. */
export function headSdf(p: V3): number {
  const q = mirror(p);
  let d = sdEllipsoid(p, [0, 0.028, -0.012], [0.074, 0.094, 0.098]); // cranium
  d = smin(d, sdEllipsoid(p, [0, 0.016, 0.028], [0.063, 0.05, 0.058]), 0.02); // forehead
  d = smin(d, sdCapsule(q, [0.006, 0.0165, 0.0795], [0.045, 0.0195, 0.0615], 0.0075), 0.012); // brow ridge
  d = smin(d, sdEllipsoid(p, [0, -0.03, 0.031], [0.057, 0.047, 0.056]), 0.02); // midface (rounder in plan, so the face turns at the cheekbones)
  d = smin(d, sdEllipsoid(q, [0.046, -0.0145, 0.05], [0.018, 0.0115, 0.019]), 0.012); // cheekbones
  d = smin(d, sdEllipsoid(q, [0.041, -0.041, 0.034], [0.02, 0.024, 0.026]), 0.024); // cheeks (buccal fullness, no hollow)
  d = smin(d, sdEllipsoid(p, [0, -0.064, 0.0505], [0.033, 0.029, 0.0395]), 0.016); // muzzle (over the teeth arch)
  d = smin(d, sdCapsule(q, [0.044, -0.064, -0.01], [0.02, -0.09, 0.055], 0.011), 0.032); // jaw line
  d = smin(d, sdEllipsoid(p, [0, -0.0905, 0.072], [0.0205, 0.0142, 0.016]), 0.012); // chin
  // neck: elliptic cylinder (approximate distance), blended into the head
  const nx = p[0] / 0.052, nz = (p[2] + 0.02) / 0.056;
  const neck = Math.max((Math.hypot(nx, nz) - 1) * 0.06, p[1] - 0.0, -0.27 - p[1]);
  d = smin(d, neck, 0.022);
  // nose
  let nose = smin(sdCapsule(p, [0, 0.005, 0.0795], [0, -0.011, 0.0905], 0.0045), sdCapsule(p, [0, -0.011, 0.0905], [0, -0.025, 0.1015], 0.0057), 0.006); // dorsum, narrower at the root
  nose = smin(nose, sdSphere(p, [0, -0.0285, 0.1005], 0.0085), 0.006);
  nose = smin(nose, sdCapsule(p, [0, -0.012, 0.082], [0, -0.03, 0.0935], 0.0075), 0.006); // lower nose body (joins the tip to the face)
  nose = smin(nose, sdSphere(q, [0.0112, -0.0338, 0.0855], 0.0068), 0.006);
  nose = smin(nose, sdCapsule(p, [0, -0.034, 0.0995], [0, -0.04, 0.089], 0.0035), 0.004); // columella
  d = smin(d, nose, 0.007);
  // eye sockets (the eyeball and lids sit in them)
  d = ssub(d, sdEllipsoid(q, [EYE.x + 0.0015, EYE.y - 0.003, 0.0738], [0.0172, 0.0098, 0.0098]), 0.019);
  // the skin wraps the lids round the opening instead of ending in the socket's steep wall
  d = smin(d, orbitalFill(q, 1), 0.006);
  return d;
}
