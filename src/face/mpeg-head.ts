// The MPEG-4 head (paper §3: "Our 3D facial model is compliant with MPEG-4 standard"): loads head.glb, measures its FAPU from its FDPs, applies FAP frames.
import {
  BackSide, DoubleSide, FrontSide, Group,
  type AnimationClip, type Material, type Mesh, type Object3D,
} from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { createFapFrame, FAP_COUNT, type FapFrame } from '../core/fap.js';
import type { Tracks } from '../core/tracks.js';
import { recordInfluencesClip } from './head-animation-clip.js';
import type { FaceMeasures, Fapu } from '../core/fapu.js';
import { fail, ok, type Result } from '../core/result.js';
import { parseHeadMeta, type HeadMeta } from './fdp.js';
import { fapuFromFdp } from './fapu.js';
import { applyMorphMap, buildMorphMap, type MorphMap } from './morph-map.js';
import { createGouraudMaterial } from './gouraud-material.js';
import { buildLipPairs, resolveLipContact, type LipPair } from './lip-contact.js';
import { applyLipSeals, findLipSeals, type LipSealBinding } from './lip-seal.js';
import { blendMorphs, createMorphBlend, morphDelta, type MorphBlend } from './morph-blend.js';

const AU = 1e-5;

/** Thin shells (ears, the lips' skin) are seen from both sides; closed surfaces and the eyelid shells (`lid_shells`: oriented outward, their rims closing on the eyeball) only from outside. */
const THIN = /^(ear_|skin_lips)/;

function faceMaterial(name: string, old: Material, mesh: string): Material {
  switch (name) {
    case 'skin':
      return createGouraudMaterial(name, THIN.test(mesh) ? DoubleSide : FrontSide);
    case 'eye':
      return createGouraudMaterial(name, FrontSide, { specular: { strength: 0.3, shininess: 220 } });
    case 'cavity':
      return createGouraudMaterial(name, BackSide, { unlit: true });
    case 'teeth': return createGouraudMaterial(name, FrontSide);
    case 'lining': return createGouraudMaterial(name, DoubleSide);
    case 'tongue': return createGouraudMaterial(name);
    case 'hair': return createGouraudMaterial(name);
    default: return old;
  }
}

/** Front-to-back draw order, so hidden inner parts fail the depth test early (cheap on software WebGL). */
function drawOrder(name: string): number {
  if (name === 'hair') return 0;
  if (name.startsWith('skin')) return 1;
  if (name.startsWith('lid_') || name.startsWith('ear_') || name === 'lids_ears') return 2;
  if (name.startsWith('eye_')) return 3;
  if (name.startsWith('lining')) return 4;
  if (name.startsWith('teeth')) return 5;
  if (name === 'tongue') return 6;
  return 7; // cavity last
}

export interface MpegHeadOptions {
  /**
   * Where morph targets are blended. 'cpu' (default): `applyFaps` writes the blended vertices and three.js draws
   * them with a morph-free shader — on software WebGL (SwiftShader) the shader would pay for every target at
   * every vertex. 'gpu': three.js's own morph-target shader (cheaper on a hardware GPU; an AnimationMixer then
   * needs no `updateMorphs` call).
   */
  morphs?: 'cpu' | 'gpu';
}

export class MpegHead {
  /** Add this to a scene. */
  readonly object: Object3D;
  readonly meta: HeadMeta;
  /** The head's own neutral-face measures (mm) and FAPU, computed from its FDPs at load. */
  readonly measures: FaceMeasures;
  readonly fapu: Fapu;
  /** FAPs this head renders (morph targets and eyeball rotations). */
  readonly supportedFaps: readonly number[];
  private readonly map: MorphMap;
  private readonly lipPairs: LipPair[];
  private readonly lipSeals: LipSealBinding[];
  private readonly blends: MorphBlend[];
  private readonly scenes = new WeakSet<Object3D>();
  private readonly work: FapFrame = createFapFrame();
  private readonly eyeL: Object3D | undefined;
  private readonly eyeR: Object3D | undefined;

  private constructor(object: Object3D, meta: HeadMeta, measures: FaceMeasures, fapu: Fapu, map: MorphMap, eyes: [Object3D?, Object3D?], options: MpegHeadOptions) {
    this.object = object;
    this.meta = meta;
    this.measures = measures;
    this.fapu = fapu;
    this.map = map;
    this.lipPairs = buildLipPairs(map, meta);
    this.lipSeals = findLipSeals(map.meshes);
    // after the lip pairs have read the morph targets: they move to the CPU (cheaper than the shader on software WebGL)
    this.blends = options.morphs === 'gpu' ? [] : map.meshes.map(createMorphBlend).filter((b): b is MorphBlend => b !== undefined);
    // the first draw in a scene attaches the blend to it; drawn under a root that is not a Scene (whose hook three.js never calls), blend here, a frame late
    const firstDraw = (scene: Object3D) => {
      if ((scene as { isScene?: boolean }).isScene && this.scenes.has(scene)) return;
      this.attachTo(scene);
      this.updateMorphs();
    };
    for (const b of this.blends) {
      const own = b.mesh.onBeforeRender; // kept: a hook the file's loader or its user set still runs
      b.mesh.onBeforeRender = function (this: Object3D, r, scene, camera, geometry, material, group) {
        firstDraw(scene);
        own.call(this, r, scene, camera, geometry, material, group);
      };
    }
    [this.eyeL, this.eyeR] = eyes;
    const s = new Set(map.faps);
    if (this.eyeL) { s.add(23); s.add(25); }
    if (this.eyeR) { s.add(24); s.add(26); }
    this.supportedFaps = [...s].sort((a, b) => a - b);
  }

  /** Fetch and set up a head .glb (e.g. `models/head.glb`). */
  static async load(url: string, options: MpegHeadOptions = {}): Promise<Result<MpegHead>> {
    let gltf: GLTF;
    try {
      gltf = await new GLTFLoader().loadAsync(url);
    } catch (e) {
      return fail({ code: 'head.load', input: url, message: `cannot load the head: ${(e as Error).message}`, expected: 'a reachable binary glTF (.glb) file' });
    }
    return MpegHead.fromScene(gltf.scene, url, options);
  }

  /** Parse a head from .glb bytes (works in Node too). */
  static async parse(data: ArrayBuffer, input = 'head.glb', options: MpegHeadOptions = {}): Promise<Result<MpegHead>> {
    try {
      const gltf = await new GLTFLoader().parseAsync(data, '');
      return MpegHead.fromScene(gltf.scene, input, options);
    } catch (e) {
      return fail({ code: 'head.parse', input, message: `not a readable glTF: ${(e as Error).message}`, expected: 'a binary glTF 2.0 (.glb) head' });
    }
  }

  /** Set up a head from an already loaded glTF scene. */
  static fromScene(scene: Object3D, input = 'head', options: MpegHeadOptions = {}): Result<MpegHead> {
    if (options.morphs !== undefined && options.morphs !== 'cpu' && options.morphs !== 'gpu') {
      return fail({ code: 'head.options.morphs', input: `${input}: options.morphs`, message: `unknown morph blending ${JSON.stringify(options.morphs)}`, expected: "'cpu' or 'gpu'" });
    }
    let extrasHolder: Object3D | undefined;
    scene.traverse((o) => { if (!extrasHolder && (o.userData as { mpeg4?: unknown }).mpeg4) extrasHolder = o; });
    const meta = parseHeadMeta(extrasHolder?.userData, input);
    if (!meta.ok) return meta;
    const f = fapuFromFdp(meta.value.fdp, input);
    if (!f.ok) return f;
    for (const [name, p] of Object.entries(meta.value.fdp)) {
      const mesh = scene.getObjectByName(p.mesh) as Mesh | undefined;
      const count = mesh?.geometry?.attributes.position?.count ?? 0;
      if (!mesh || p.vertex >= count) {
        return fail({ code: 'head.fdp.vertex', input: `${input}: extras.mpeg4.fdp["${name}"]`, message: `feature point refers to ${mesh ? `vertex ${p.vertex} of ${count}` : 'no such mesh'} in "${p.mesh}"`, expected: 'a mesh of the head and one of its vertices' });
      }
    }
    scene.traverse((o) => {
      const m = o as Mesh;
      if (m.isMesh) { m.material = faceMaterial((m.material as Material).name, m.material as Material, m.name); m.frustumCulled = false; m.renderOrder = drawOrder(m.name); }
    });
    // a scene an MpegHead already set up has its morph targets on the CPU, in that head: a second head on it would not move
    let taken: string | undefined;
    scene.traverse((o) => { const m = o as Mesh; if (!taken && m.isMesh && m.morphTargetDictionary && !m.geometry.morphAttributes.position) taken = m.name; });
    if (taken !== undefined) {
      return fail({ code: 'head.morphs.taken', input: `${input}: mesh "${taken}"`, message: 'this scene is already set up by an MpegHead (its morph targets were moved to that head\'s CPU blend)', expected: 'a freshly loaded glTF scene (load or parse the file again), or the first head with { morphs: \'gpu\' }' });
    }
    const map = buildMorphMap(scene, meta.value, f.value.fapu, input);
    if (!map.ok) return map;
    const eyes = (['eye_l', 'eye_r'] as const).map((name) => {
      const mesh = scene.getObjectByName(name);
      const c = meta.value.eyeCentres[name];
      if (!mesh || !c || !mesh.parent) return undefined;
      const pivot = new Group();
      pivot.name = `${name}_pivot`;
      pivot.position.set(c[0], c[1], c[2]);
      mesh.parent.add(pivot);
      pivot.add(mesh);
      mesh.position.set(mesh.position.x - c[0], mesh.position.y - c[1], mesh.position.z - c[2]);
      return pivot;
    }) as [Object3D?, Object3D?];
    return ok(new MpegHead(scene, meta.value, f.value.measures, f.value.fapu, map.value, eyes, options));
  }

  /**
   * Show one FAP frame (index = FAP number, values in FAPU, ISO/IEC 14496-2 meanings and signs: each lip
   * FAP places its feature point from the neutral face, open_jaw moves the jaw without opening the mouth;
   * the morph map subtracts what this head's jaw carries, jaw-carry.ts). Unsupported FAPs are ignored.
   * No allocation; the frame is not modified.
   */
  applyFaps(frame: FapFrame): void {
    const w = this.work;
    w.set(frame);
    resolveLipContact(this.lipPairs, w);
    applyMorphMap(this.map, w);
    applyLipSeals(this.lipSeals, w, this.fapu);
    // eyeballs 23–26: yaw positive = toward the face's left (+x), pitch positive = down
    if (this.eyeL) this.eyeL.rotation.set(w[25] * AU, w[23] * AU, 0);
    if (this.eyeR) this.eyeR.rotation.set(w[26] * AU, w[24] * AU, 0);
  }

  /**
   * Blends the meshes' `morphTargetInfluences` (written by `applyFaps`, `reset` or an AnimationMixer) into their
   * vertex buffers: the CPU's share of rendering, as the morph shader's would be. It runs by itself before each
   * render of a three.js Scene holding the head (see `attachTo`); call it yourself only to read the blended
   * positions outside rendering. Only meshes whose influences changed are touched; no allocation.
   */
  updateMorphs(): void {
    for (let i = 0; i < this.blends.length; i++) blendMorphs(this.blends[i]);
  }

  /**
   * Chains `updateMorphs` in front of `scene.onBeforeRender`, so every render of `scene` draws the current
   * influences (three.js uploads vertex buffers before any object's own render hook runs). Done automatically the
   * first time the head is drawn in a scene — that first frame shows the previous influences — so call this
   * yourself only to have the very first frame right. Once per scene; a no-op for `morphs: 'gpu'`.
   */
  attachTo(scene: Object3D): void {
    if (this.blends.length === 0 || this.scenes.has(scene)) return;
    this.scenes.add(scene);
    const before = scene.onBeforeRender;
    const head = this;
    type Hook = Object3D['onBeforeRender'];
    scene.onBeforeRender = function (this: Object3D, a: Parameters<Hook>[0], b: Parameters<Hook>[1], c: Parameters<Hook>[2], d: Parameters<Hook>[3], e: Parameters<Hook>[4], f: Parameters<Hook>[5]) {
      head.updateMorphs();
      before.call(this, a, b, c, d, e, f); // (no rest parameters: nothing allocated per frame)
    };
  }

  /** The position deltas (3 per vertex, model units) of the morph target of `fap` on mesh `meshName`, or undefined. */
  morphTarget(meshName: string, fap: number): Float32Array | undefined {
    const mesh = this.object.getObjectByName(meshName) as Mesh | undefined;
    const i = mesh?.morphTargetDictionary?.[`fap${fap}`];
    if (!mesh || i === undefined) return undefined;
    const b = this.blends.find((x) => x.mesh === mesh);
    if (b) return morphDelta(b, i);
    const a = mesh.geometry.morphAttributes.position?.[i];
    return a ? Float32Array.from(a.array) : undefined;
  }

  /**
   * The tracks as an AnimationClip of this head's morph-target influences (play it with an AnimationMixer on
   * `head.object`): every frame goes through `applyFaps`'s own steps (lip contact, the morph map with the jaw's
   * carry, the lip seals), so the mixer shows what `applyFaps` would, rounded lips sealed included. One track per
   * morph target the head drives; eyeball rotations (FAPs 23–26) are not in it. Allocates the clip (once per
   * utterance); the head's current influences are kept.
   */
  animationClip(tracks: Tracks, name = 'speech'): AnimationClip {
    const driven = new Set<string>();
    const targets: Array<{ mesh: Mesh; index: number }> = [];
    const add = (mesh: Mesh, index: number) => {
      const key = `${mesh.uuid}:${index}`;
      if (!driven.has(key)) { driven.add(key); targets.push({ mesh, index }); }
    };
    for (let k = 0; k < this.map.fap.length; k++) add(this.map.meshes[this.map.mesh[k]], this.map.index[k]);
    for (const s of this.lipSeals) {
      const mesh = this.map.meshes.find((m) => m.morphTargetInfluences === s.influences);
      if (mesh) add(mesh, s.index);
    }
    const columns: Array<[number, Float32Array]> = [];
    for (const [n, v] of Object.entries(tracks.fap)) {
      const f = Number(n);
      if (Number.isInteger(f) && f >= 0 && f < FAP_COUNT) columns.push([f, v]);
    }
    const w = this.work;
    return recordInfluencesClip(tracks, targets, (i) => {
      w.fill(0);
      for (const [f, v] of columns) w[f] = i < v.length ? v[i] : 0;
      resolveLipContact(this.lipPairs, w);
      applyMorphMap(this.map, w);
      applyLipSeals(this.lipSeals, w, this.fapu);
    }, name);
  }

  /** Back to the neutral face. */
  reset(): void {
    this.work.fill(0);
    applyMorphMap(this.map, this.work);
    applyLipSeals(this.lipSeals, this.work, this.fapu);
    this.eyeL?.rotation.set(0, 0, 0);
    this.eyeR?.rotation.set(0, 0, 0);
  }
}
