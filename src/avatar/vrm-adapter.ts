// VRM faces through @pixiv/three-vrm's VRM object (an optional peer dependency, imported only by labbra/avatar/vrm, src/avatar/vrm.ts): mouth expressions aa ih ou ee oh (VRM 0.x a i u e o), blink, look-at, and the registered loader plugin.
import type { Object3D } from 'three';
import type { GLTFParser } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { fail, ok, type Result } from '../core/result.js';
import { VRM0_MOUTH, VRM_MOUTH } from './conventions.js';
import type { FaceControl, MorphBind } from './face-controls.js';

/**
 * What the adapter needs of a three-vrm VRM (a `gltf.userData.vrm` from VRMLoaderPlugin), written out rather than
 * imported, so that labbra/avatar's types and code need no @pixiv/three-vrm installed (a three-vrm VRM is one).
 */
export interface VrmLike {
  readonly scene: Object3D;
  readonly expressionManager?: VrmExpressionManagerLike | null;
  readonly lookAt?: { yaw: number; pitch: number; update(delta: number): void } | null;
}
/** Of three-vrm's VRMExpressionManager: the expressions by name, their weights, and the update that applies them. */
export interface VrmExpressionManagerLike {
  getExpression(name: string): { readonly binds?: readonly unknown[] } | null | undefined;
  setValue(name: string, weight: number): void;
  update(): void;
}
type VRMExpressionManager = VrmExpressionManagerLike;

/** The morph targets an expression moves (its VRMExpressionMorphTargetBind binds). */
function bindsOf(manager: VRMExpressionManager, name: string): MorphBind[] {
  const e = manager.getExpression(name);
  const out: MorphBind[] = [];
  for (const b of e?.binds ?? []) {
    const m = b as unknown as { primitives?: MorphBind['mesh'][]; index?: number; weight?: number };
    if (!Array.isArray(m.primitives) || typeof m.index !== 'number') continue;
    for (const mesh of m.primitives) out.push({ mesh, index: m.index, weight: m.weight ?? 1 });
  }
  return out;
}

function expressionControl(manager: VRMExpressionManager, name: string, standard: string): FaceControl {
  return {
    name,
    standard: { convention: 'vrm', name: standard },
    binds: bindsOf(manager, name),
    set(weight: number) {
      manager.setValue(name, weight);
    },
    setFrom(values: ArrayLike<number>, index: number) {
      manager.setValue(name, values[index]);
    },
  };
}

/** The VRM's mouth expressions (found under their VRM 1.0 or VRM 0.x names) and its blink expressions. */
export function vrmControls(vrm: VrmLike): { mouth: FaceControl[]; blinkLeft?: FaceControl; blinkRight?: FaceControl; blink?: FaceControl } {
  const manager = vrm.expressionManager;
  if (!manager) return { mouth: [] };
  const mouth: FaceControl[] = [];
  for (const preset of VRM_MOUTH) {
    const name = manager.getExpression(preset) ? preset : manager.getExpression(VRM0_MOUTH[preset]) ? VRM0_MOUTH[preset] : undefined;
    if (name) mouth.push(expressionControl(manager, name, preset));
  }
  const get = (name: string) => (manager.getExpression(name) ? expressionControl(manager, name, name) : undefined);
  return { mouth, blinkLeft: get('blinkLeft'), blinkRight: get('blinkRight'), blink: get('blink') };
}

/** Applies the expressions' weights to the morph targets (three-vrm's expression update). */
export function vrmFlush(vrm: VrmLike): () => void {
  const manager = vrm.expressionManager;
  return manager ? () => manager.update() : () => undefined;
}

/** Gaze through VRM look-at (three-vrm: yaw positive toward the model's left, pitch positive down, as FAPs 23–26), degrees. */
export function vrmLookAt(vrm: VrmLike): ((gaze: { readonly yaw: number; readonly pitch: number }) => void) | undefined {
  const look = vrm.lookAt;
  if (!look) return undefined;
  return (gaze) => {
    look.yaw = gaze.yaw;
    look.pitch = gaze.pitch;
    look.update(0);
  };
}

/** A glTF loader plugin that reads VRM files (three-vrm's `(parser) => new VRMLoaderPlugin(parser)`). */
export type VrmLoaderPlugin = (parser: GLTFParser) => unknown;

/** Gets the plugin when the first .vrm file is read (labbra/avatar/vrm imports three-vrm only then). */
let registered: (() => Promise<VrmLoaderPlugin>) | null = null;

/**
 * Gives labbra's avatar loader three-vrm's VRMLoaderPlugin, or a function that imports it on first use:
 * `import 'labbra/avatar/vrm'` does it (src/avatar/vrm.ts). labbra itself never imports @pixiv/three-vrm, so that an
 * app without it builds.
 */
export function registerVrmLoader(plugin: VrmLoaderPlugin | { load: () => Promise<VrmLoaderPlugin> }): void {
  registered = typeof plugin === 'function' ? () => Promise.resolve(plugin) : plugin.load;
}

/** The registered VRM loader plugin, or an issue saying how to register one. */
export async function vrmLoaderPlugin(): Promise<Result<VrmLoaderPlugin>> {
  if (!registered) {
    return fail({
      code: 'avatar.vrm.loader',
      input: '@pixiv/three-vrm',
      message: "no VRM loader registered: a .vrm file's expressions, blink and look-at are read by three-vrm",
      expected: "npm install @pixiv/three-vrm, and import 'labbra/avatar/vrm' once (before the file loads)",
    });
  }
  try {
    return ok(await registered());
  } catch (e) {
    return fail({ code: 'avatar.vrm.package', input: '@pixiv/three-vrm', message: `cannot load the VRM loader: ${(e as Error).message}`, expected: 'npm install @pixiv/three-vrm (an optional peer dependency of labbra, needed for .vrm files)' });
  }
}
