// Other people's faces driven by the model (issue 12): finds its conventions, measures what its mouth shapes do to its own lips, and each frame solves for the weights that put its lips where the PRPs say.
import { Vector3, type Mesh, type Object3D } from 'three';
import type { FapFrame } from '../core/fap.js';
import { resolveFaceMeasures, type FaceMeasures } from '../core/fapu.js';
import { createPrpFrame, createPrpSampler, type PrpSampler } from '../core/prp-sampler.js';
import type { Tracks } from '../core/tracks.js';
import { fail, ok, type LabbraIssue, type Result } from '../core/result.js';
import { ARKIT_MOUTH, type Convention } from './conventions.js';
import { createEyeDrive, type EyeDrive, type EyeDriveParts } from './eye-drive.js';
import { findMorphControls, type FaceControl, type UnmappedTarget } from './face-controls.js';
import { tableColumn, tableEntry } from './fallback-table.js';
import { findLipPoints } from './find-lip-points.js';
import { currentDisplacement, faceScale, measureControls, pointsToRows, type FaceScale, type LipMeasurement } from './lip-measure.js';
import { LIP_POINT_FDP, LIP_POINTS, P, type FaceFrame, type LipPointName } from './lip-points.js';
import { createLipSolver, type LipSolver, type LipSolverOptions } from './lip-solver.js';
import { closureRowWeights, defaultRowWeights, fapLipTargets, prpLipTargets, ROW, ROW_COUNT, type RestGaps } from './lip-targets.js';
import { vrmControls, vrmFlush, vrmLookAt, type VrmLike } from './vrm-adapter.js';
import type { VertexRef } from './vertex-probe.js';

type Vec3 = [number, number, number];

export interface AvatarOptions {
  /** Explicit names: the avatar's morph target name → the standard name it stands for ("Mouth_Open": "jawOpen"), or a name of your own for a custom mouth control. */
  names?: Record<string, string>;
  /** Which convention drives the mouth (default 'auto': ARKit, else Oculus visemes, else VRM). */
  mouth?: 'auto' | Convention;
  /** The lip points as vertex indices, instead of finding them (the chin and the inner points halfway to the corners may be left out). */
  lipPoints?: Partial<Record<LipPointName, { mesh: string; vertex: number }>>;
  /** World up (default +y) and the way the face looks (default: found). */
  up?: Vec3;
  forward?: Vec3;
  /** The face the PRPs were measured on, mm (default: the core's average adult face, as computeTracks' default FAPU). */
  dataFace?: Partial<FaceMeasures>;
  /** Apply paper §5's correlation rules to the PRPs before retargeting (default true; a FAP frame already carries them). */
  correlation?: boolean;
  /** 'measure' (default): from the avatar's geometry; 'table': the fixed name→PRP table (the fallback, for comparison). */
  method?: 'measure' | 'table';
  solver?: LipSolverOptions;
  /** Degrees an ARKit eyeLook shape turns the eye at weight 1 (default 30). */
  eyeTurn?: number;
  /** A three-vrm VRM (gltf.userData.vrm): its expressions, blink and look-at are used. */
  vrm?: VrmLike;
  /** Name of the avatar in issues (default "avatar"). */
  input?: string;
}

/** What `fromObject` found, as plain values. */
export interface AvatarReport {
  /** Standard names found, per convention. */
  conventions: Partial<Record<Convention, string[]>>;
  /** The convention whose shapes drive the mouth. */
  mouth: Convention | 'custom';
  /** How the shapes' effects are known: measured on the avatar's lips, or the fallback table. */
  method: 'measured' | 'table';
  /** The shapes the solver drives. */
  controls: string[];
  /** Mouth shapes found but left out (no effect on the lips, or unknown to the table). */
  unused: string[];
  /** Morph targets no control moves. */
  unmapped: UnmappedTarget[];
  eyes: { blink: string[]; look: string[] };
  /** The lip points used (mesh, vertex) and the FDP each stands for; null when not found. */
  lipPoints: Record<LipPointName, { mesh: string; vertex: number; fdp: string } | null>;
  /** The avatar's own MW0 and MNS0 (its world units) and its scale against the data's face (units per mm). */
  measures: { MW0: number; MNS0: number; scale: FaceScale } | null;
  /** The avatar's inner-lip gaps at rest (midline, halfway to each corner), data-face mm. */
  restGap: RestGaps;
  notes: string[];
  /** Why the geometry was not measured, and other warnings. */
  warnings: LabbraIssue[];
}

/** The lips as the drawn geometry has them now (data-face mm from rest; gap = inner lip opening including the rest gap). */
export interface LipState {
  gap: number;
  /** The inner gap halfway to the corners (the wider of the two sides). */
  sideGap: number;
  /** Change of the mouth's width (corner to corner). */
  width: number;
  /** Mean forward motion of the outer lip mid-points. */
  protrusion: number;
  /** Chin lowering (0 when no chin point). */
  jaw: number;
}

export class Avatar {
  readonly object: Object3D;
  readonly report: AvatarReport;
  /** The driven controls' names and, after each frame, their weights (same order). */
  readonly controlNames: readonly string[];
  readonly weights: Float64Array;
  /** This frame's lip-point targets (data-face mm, rows of ROW) and whether it asked for a closure. */
  readonly targets = new Float64Array(ROW_COUNT);
  closureAsked = false;
  private readonly controls: FaceControl[];
  private readonly solver: LipSolver;
  private readonly eyes: EyeDrive;
  private readonly flush: () => void;
  private readonly correlation: boolean;
  private readonly restGap: RestGaps;
  private readonly points: Array<VertexRef | undefined>;
  private readonly rest: Float64Array;
  private readonly frame: FaceFrame | null;
  private readonly scale: FaceScale | null;
  private readonly moved = new Float64Array(3 * LIP_POINTS.length);
  private readonly rows = new Float64Array(ROW_COUNT);
  private readonly present: boolean[];
  /** The utterance whose PRPs are sampled (a moment's tracks), its sampler (made once per utterance) and the frame it writes. */
  private prpTracks: Tracks | null = null;
  private prpSampler: PrpSampler | null = null;
  private readonly prp = createPrpFrame();

  /** @internal Use `Avatar.fromObject`. */
  constructor(init: {
    object: Object3D; report: AvatarReport; controls: FaceControl[]; solver: LipSolver; eyes: EyeDrive; flush: () => void; correlation: boolean;
    points: Array<VertexRef | undefined>; rest: Float64Array; frame: FaceFrame | null; scale: FaceScale | null;
  }) {
    this.object = init.object;
    this.report = init.report;
    this.controls = init.controls;
    this.controlNames = init.controls.map((c) => c.name);
    this.solver = init.solver;
    this.weights = init.solver.weights;
    this.eyes = init.eyes;
    this.flush = init.flush;
    this.correlation = init.correlation;
    this.restGap = init.report.restGap;
    this.points = init.points;
    this.present = init.points.map((p) => p !== undefined);
    this.rest = init.rest;
    this.frame = init.frame;
    this.scale = init.scale;
  }

  /** Sets up an avatar from a loaded scene (glTF `scene`, or `vrm.scene` with `options.vrm`). Never throws: problems are issues. */
  static fromObject(root: Object3D, options: AvatarOptions = {}): Result<Avatar> {
    try {
      return setUp(root, options);
    } catch (e) {
      return fail({ code: 'avatar.internal', input: options.input ?? 'avatar', message: `could not set up the avatar: ${(e as Error).message}`, expected: 'a three.js object holding meshes with morph targets' });
    }
  }

  /**
   * Shows one frame. The lips follow the PRPs when there are some: `source` is the render loop's moment
   * (the utterance's tracks and the time sampled: their PRPs are sampled here, the sampler made once per
   * utterance), or a PRP frame itself (ULH, LLH, JAW, LW, UP, LP in mm, PRP_NAMES order, then at index 7
   * the labiodental contact 0…1 as createPrpFrame has it; missing = 0). Otherwise (a .fap file's tracks,
   * no utterance: the FAPs decaying to rest) the FAP frame's lip and jaw FAPs. The eyes from FAPs 19–26
   * either way. No allocation.
   */
  applyFaps(frame: FapFrame, source?: ArrayLike<number> | { readonly tracks: Tracks | null; readonly position: number } | null): void {
    let prp: ArrayLike<number> | null = null;
    if (source && 'tracks' in source) {
      if (source.tracks !== this.prpTracks) {
        this.prpTracks = source.tracks;
        this.prpSampler = source.tracks ? createPrpSampler(source.tracks) : null;
      }
      if (this.prpSampler?.hasPrp) prp = this.prpSampler.sample(source.position, this.prp);
    } else if (source) prp = source;
    const t = this.targets;
    this.closureAsked = prp
      ? prpLipTargets(prp, this.correlation, this.restGap, t)
      : fapLipTargets(frame, this.restGap, t);
    const w = this.solver.solve(t, this.closureAsked ? 1 : 0);
    for (let k = 0; k < this.controls.length; k++) this.controls[k].setFrom(w, k);
    this.eyes.apply(frame);
    this.flush();
  }

  /** What the current weights do to the lip rows, by the measured (or table) model: data-face mm, ROW order. */
  predicted(out: Float64Array = new Float64Array(ROW_COUNT)): Float64Array {
    return this.solver.predict(out);
  }

  /** The lip rows as the drawn geometry has them now (morphs and skinning as set; data-face mm, ROW order), or null without lip points. */
  drawnRows(out: Float64Array = this.rows): Float64Array | null {
    if (!this.frame || !this.scale) return null;
    currentDisplacement(this.points, this.rest, this.moved);
    pointsToRows(this.moved, this.frame, this.scale, this.present, out);
    return out;
  }

  /** The lips as drawn now, read from the geometry (morphs and skinning as they are set). Null without lip points. */
  lipState(): LipState | null {
    const r = this.drawnRows();
    if (!r) return null;
    return {
      gap: this.restGap.mid + r[ROW.gap],
      sideGap: Math.max(this.restGap.left + r[ROW.gapLeft], this.restGap.right + r[ROW.gapRight]),
      width: r[ROW.cornerLeftX] - r[ROW.cornerRightX],
      protrusion: (r[ROW.upperOuterZ] + r[ROW.lowerOuterZ]) / 2,
      jaw: -r[ROW.chinY],
    };
  }

  /** Where a lip point is at rest (world), or null when it was not found. */
  restPoint(name: LipPointName): [number, number, number] | null {
    const i = LIP_POINTS.indexOf(name);
    if (!this.points[i]) return null;
    return [this.rest[3 * i], this.rest[3 * i + 1], this.rest[3 * i + 2]];
  }

  /** The face frame the lips were measured in (x the face's left, y up, z forward; world), or null. */
  get faceFrame(): FaceFrame | null {
    return this.frame;
  }

  /** Back to the neutral face (weights 0, eyes open and ahead). */
  reset(): void {
    this.solver.reset();
    for (const c of this.controls) c.set(0);
    this.eyes.apply(NEUTRAL);
    this.flush();
  }
}

const NEUTRAL: FapFrame = new Float32Array(69);

function setUp(root: Object3D, options: AvatarOptions): Result<Avatar> {
  const input = options.input ?? 'avatar';
  const warnings: LabbraIssue[] = [];
  const errors: LabbraIssue[] = [];
  if (options.names !== undefined && (typeof options.names !== 'object' || options.names === null || Object.values(options.names).some((v) => typeof v !== 'string'))) {
    errors.push({ code: 'avatar.options.names', input: `${input}: options.names`, message: 'names must map morph target names to standard names', expected: '{ "MyJawOpen": "jawOpen", … }' });
  }
  if (options.mouth !== undefined && !['auto', 'arkit', 'oculus', 'vrm'].includes(options.mouth)) {
    errors.push({ code: 'avatar.options.mouth', input: `${input}: options.mouth`, message: `unknown mouth convention ${JSON.stringify(options.mouth)}`, expected: "'auto', 'arkit', 'oculus' or 'vrm'" });
  }
  if (options.method !== undefined && options.method !== 'measure' && options.method !== 'table') {
    errors.push({ code: 'avatar.options.method', input: `${input}: options.method`, message: `unknown method ${JSON.stringify(options.method)}`, expected: "'measure' or 'table'" });
  }
  if (options.eyeTurn !== undefined && !(typeof options.eyeTurn === 'number' && options.eyeTurn > 0 && options.eyeTurn <= 90)) {
    errors.push({ code: 'avatar.options.eye-turn', input: `${input}: options.eyeTurn`, message: `eyeTurn is ${JSON.stringify(options.eyeTurn)}`, expected: 'degrees, > 0 and ≤ 90' });
  }
  const face = resolveFaceMeasures(options.dataFace, `${input}: options.dataFace`);
  if (!face.ok) errors.push(...face.errors);
  if (errors.length || !face.ok) return fail(errors);
  const dataFace = face.value;
  root.updateMatrixWorld(true);

  const found = findMorphControls(root, options.names);
  const vrm = options.vrm ? vrmControls(options.vrm) : { mouth: [] as FaceControl[] };
  const std = (c: FaceControl, conv: Convention) => c.standard?.convention === conv;
  const arkitMouth = found.controls.filter((c) => std(c, 'arkit') && (ARKIT_MOUTH as readonly string[]).includes(c.standard!.name));
  const oculus = found.controls.filter((c) => std(c, 'oculus'));
  const custom = found.controls.filter((c) => !c.standard);
  const byName = (list: FaceControl[], name: string) => list.find((c) => c.standard?.name === name);
  const conventions: AvatarReport['conventions'] = {};
  for (const c of [...found.controls, ...vrm.mouth]) if (c.standard) (conventions[c.standard.convention] ??= []).push(c.standard.name);

  let mouthKind: Convention | 'custom';
  const want = options.mouth ?? 'auto';
  if (want === 'arkit' || (want === 'auto' && byName(arkitMouth, 'jawOpen') && arkitMouth.length >= 5)) mouthKind = 'arkit';
  else if (want === 'oculus' || (want === 'auto' && byName(oculus, 'viseme_aa'))) mouthKind = 'oculus';
  else if (want === 'vrm' || (want === 'auto' && byName(vrm.mouth, 'aa'))) mouthKind = 'vrm';
  else mouthKind = 'custom';
  const candidates = (mouthKind === 'arkit' ? arkitMouth : mouthKind === 'oculus' ? oculus : mouthKind === 'vrm' ? vrm.mouth : []).concat(custom);
  if (candidates.length === 0) {
    const seen = Object.entries(conventions).map(([k, v]) => `${k}: ${v!.length}`).join(', ') || 'none';
    return fail({
      code: 'avatar.no-mouth',
      input: `${input}: morph targets`,
      message: `no mouth shapes${want !== 'auto' ? ` of the ${want} convention` : ''} (standard names found: ${seen}; ${new Set(found.unmapped.map((u) => u.name)).size} other morph target names)`,
      expected: "ARKit blend shapes (jawOpen, mouthClose …), Oculus visemes (viseme_aa …), a VRM's aa ih ou ee oh (options.vrm), or options.names mapping the avatar's targets",
    });
  }
  const open = mouthKind === 'arkit' ? byName(arkitMouth, 'jawOpen') : mouthKind === 'oculus' ? byName(oculus, 'viseme_aa') : mouthKind === 'vrm' ? byName(vrm.mouth, 'aa') : custom.find((c) => /open|aa$/i.test(c.name));
  const flush = options.vrm ? vrmFlush(options.vrm) : () => undefined;
  const meshes = [...new Set(candidates.flatMap((c) => c.binds.map((b) => b.mesh)))];

  // the lip points: given, or found on the geometry
  let points: Array<VertexRef | undefined> | null = null;
  let frame: FaceFrame | null = null;
  let MW0 = 0, MNS0 = 0;
  const notes: string[] = [];
  {
    if (options.lipPoints) {
      const given = givenLipPoints(root, options.lipPoints, options.up, input);
      if (given.ok) ({ points, frame, MW0, MNS0 } = given.value);
      else warnings.push(...given.errors);
      notes.push('lip points given as vertex indices; MNS0 taken as 0.44 MW0 (the default face\'s 22 / 50)');
    } else if (!open) {
      warnings.push({ code: 'avatar.measure.no-open', input: `${input}: morph targets`, message: 'no opening shape (jawOpen, viseme_aa, aa) to find the lips with', expected: 'an opening shape, or options.lipPoints' });
    } else {
      const lips = findLipPoints(meshes, candidates, open, flush, { up: options.up, forward: options.forward });
      if (lips.ok) ({ points, frame, MW0, MNS0 } = lips.value), notes.push(...lips.value.notes);
      else warnings.push(...lips.errors);
    }
  }

  let method: 'measured' | 'table';
  let columns: Float64Array;
  let used: FaceControl[];
  let restGap: RestGaps = { mid: 0, left: 0, right: 0 };
  let rest: Float64Array = new Float64Array(3 * LIP_POINTS.length);
  let scale: FaceScale | null = null;
  let m: LipMeasurement | null = null;
  if (points && frame) {
    scale = faceScale(MW0, MNS0, dataFace);
    m = measureControls(meshes, candidates, points, frame, scale, flush);
    restGap = m.restGap;
    rest = m.rest;
  }
  if (m && options.method !== 'table') {
    method = 'measured';
    // keep the shapes that move the lips at all (> 0.05 mm somewhere)
    const n0 = candidates.length;
    const keep = candidates.map((_, k) => { let s = 0; for (let r = 0; r < ROW_COUNT; r++) s = Math.max(s, Math.abs(m.a[r * n0 + k])); return s > 0.05; });
    used = candidates.filter((_, k) => keep[k]);
    columns = new Float64Array(ROW_COUNT * used.length);
    let j = 0;
    candidates.forEach((_, k) => { if (!keep[k]) return; for (let r = 0; r < ROW_COUNT; r++) columns[r * used.length + j] = m.a[r * n0 + k]; j++; });
  } else {
    method = 'table';
    if (options.method !== 'table') warnings.push({ code: 'avatar.measure.fallback', input, message: 'the lips could not be measured: the mouth follows the fixed name→PRP table', expected: 'see the warnings before this one' });
    used = candidates.filter((c) => tableEntry(c.standard));
    columns = new Float64Array(ROW_COUNT * used.length);
    used.forEach((c, k) => tableColumn(tableEntry(c.standard)!, columns, k, used.length));
    if (used.length === 0) return fail([...warnings, { code: 'avatar.table.unknown', input: `${input}: morph targets`, message: `the table knows none of the mouth shapes ${candidates.map((c) => c.name).join(', ')}`, expected: 'standard shape names, or measurable lips' }]);
  }
  const solver = createLipSolver(columns, ROW_COUNT, used.length, rowWeightsFor(points), options.solver);

  // the eyes: ARKit lid and look shapes, else the VRM's blink and look-at, else eye bones
  const arkit = (name: string) => found.controls.find((c) => c.standard?.convention === 'arkit' && c.standard.name === name);
  const parts: EyeDriveParts = { eyeTurn: options.eyeTurn };
  parts.blinkLeft = arkit('eyeBlinkLeft') ?? vrm.blinkLeft;
  parts.blinkRight = arkit('eyeBlinkRight') ?? vrm.blinkRight;
  parts.blink = vrm.blink;
  const look = {
    upLeft: arkit('eyeLookUpLeft'), downLeft: arkit('eyeLookDownLeft'), inLeft: arkit('eyeLookInLeft'), outLeft: arkit('eyeLookOutLeft'),
    upRight: arkit('eyeLookUpRight'), downRight: arkit('eyeLookDownRight'), inRight: arkit('eyeLookInRight'), outRight: arkit('eyeLookOutRight'),
  };
  const lookFound = Object.fromEntries(Object.entries(look).filter(([, c]) => c)) as EyeDriveParts['look'];
  if (lookFound && Object.keys(lookFound).length) parts.look = lookFound;
  else if (options.vrm) parts.lookAt = vrmLookAt(options.vrm);
  else {
    const left = root.getObjectByName('LeftEye'), right = root.getObjectByName('RightEye');
    if (left || right) parts.bones = { left, right };
  }
  const eyes = createEyeDrive(parts);

  const boundKeys = new Set<string>();
  for (const c of [...found.controls, ...vrm.mouth, ...[vrm.blink, vrm.blinkLeft, vrm.blinkRight].filter((x): x is FaceControl => !!x)]) for (const b of c.binds) boundKeys.add(`${b.mesh.uuid}:${b.index}`);
  const unmapped: UnmappedTarget[] = [];
  for (const mesh of found.meshes) for (const [name, index] of Object.entries(mesh.morphTargetDictionary ?? {})) if (!boundKeys.has(`${mesh.uuid}:${index}`)) unmapped.push({ mesh: mesh.name, name });

  const lipPoints = Object.fromEntries(LIP_POINTS.map((name, i) => {
    const p = points?.[i];
    return [name, p ? { mesh: p.mesh.name, vertex: p.vertex, fdp: LIP_POINT_FDP[name] } : null];
  })) as AvatarReport['lipPoints'];
  const report: AvatarReport = {
    conventions, mouth: mouthKind, method,
    controls: used.map((c) => c.name),
    unused: candidates.filter((c) => !used.includes(c)).map((c) => c.name),
    unmapped,
    eyes: { blink: eyes.blink, look: eyes.look },
    lipPoints,
    measures: scale ? { MW0, MNS0, scale } : null,
    restGap,
    notes,
    warnings,
  };
  const avatar = new Avatar({
    object: root, report, controls: used, solver, eyes, flush, correlation: options.correlation ?? true, points: points ?? [], rest, frame, scale,
  });
  avatar.reset();
  return ok(avatar, warnings);
}

/** The rows' weights, for open lips and for closures; rows of points not found count for nothing. */
function rowWeightsFor(points: Array<VertexRef | undefined> | null): Float64Array[] {
  return [defaultRowWeights(), closureRowWeights()].map((c) => {
    if (points && !points[P.chin]) c[ROW.chinY] = c[ROW.chinX] = 0;
    if (points && !(points[P.upperInnerLeft] && points[P.lowerInnerLeft])) c[ROW.gapLeft] = 0;
    if (points && !(points[P.upperInnerRight] && points[P.lowerInnerRight])) c[ROW.gapRight] = 0;
    return c;
  });
}

/** Lip points given by the user as (mesh name, vertex index): checked, with a frame from the corners and `up`. */
function givenLipPoints(root: Object3D, given: NonNullable<AvatarOptions['lipPoints']>, upOption: Vec3 | undefined, input: string): Result<{ points: Array<VertexRef | undefined>; frame: FaceFrame; MW0: number; MNS0: number }> {
  const errors: LabbraIssue[] = [];
  const points: Array<VertexRef | undefined> = new Array(LIP_POINTS.length);
  LIP_POINTS.forEach((name, i) => {
    const g = given[name];
    if (!g) {
      if (!OPTIONAL_POINTS.has(name)) errors.push({ code: 'avatar.lip-points.missing', input: `${input}: options.lipPoints.${name}`, message: `no ${name} point given`, expected: `{ mesh: "<mesh name>", vertex: <index> } for ${LIP_POINTS.filter((n) => !OPTIONAL_POINTS.has(n)).join(', ')} (${[...OPTIONAL_POINTS].join(', ')} optional)` });
      return;
    }
    const mesh = root.getObjectByName(g.mesh) as Mesh | undefined;
    const count = mesh?.isMesh ? mesh.geometry.attributes.position.count : 0;
    if (!mesh?.isMesh || !Number.isInteger(g.vertex) || g.vertex < 0 || g.vertex >= count) {
      errors.push({ code: 'avatar.lip-points.vertex', input: `${input}: options.lipPoints.${name}`, message: mesh?.isMesh ? `vertex ${g.vertex} of ${count}` : `no mesh "${g.mesh}"`, expected: 'a mesh of the avatar and one of its vertex indices' });
      return;
    }
    points[i] = { mesh, vertex: g.vertex };
  });
  if (errors.length) return fail(errors);
  const pos = new Float64Array(3 * LIP_POINTS.length);
  const probe = new Float64Array(3);
  points.forEach((p, i) => {
    if (!p) return;
    p.mesh.getVertexPosition(p.vertex, _v);
    _v.applyMatrix4(p.mesh.matrixWorld);
    probe[0] = _v.x; probe[1] = _v.y; probe[2] = _v.z;
    pos.set(probe, 3 * i);
  });
  const up = normalize(upOption ?? [0, 1, 0]);
  const l = pos.subarray(3 * P.cornerLeft, 3 * P.cornerLeft + 3), r = pos.subarray(3 * P.cornerRight, 3 * P.cornerRight + 3);
  const across = [l[0] - r[0], l[1] - r[1], l[2] - r[2]];
  const MW0 = Math.hypot(across[0], across[1], across[2]);
  const d = across[0] * up[0] + across[1] * up[1] + across[2] * up[2];
  const x = normalize([across[0] - d * up[0], across[1] - d * up[1], across[2] - d * up[2]]);
  const z = normalize([x[1] * up[2] - x[2] * up[1], x[2] * up[0] - x[0] * up[2], x[0] * up[1] - x[1] * up[0]]);
  const o = pos.subarray(3 * P.upperInner, 3 * P.upperInner + 3);
  if (!(MW0 > 0)) return fail({ code: 'avatar.lip-points.corners', input: `${input}: options.lipPoints`, message: 'the two corners are the same point', expected: 'the left and the right lip corner' });
  return ok({ points, frame: { origin: [o[0], o[1], o[2]], x, y: up, z }, MW0, MNS0: 0.44 * MW0 });
}

const _v = new Vector3();
/** Lip points that may be left out of options.lipPoints (their rows then count for nothing). */
const OPTIONAL_POINTS = new Set<string>(['chin', 'upperInnerLeft', 'lowerInnerLeft', 'upperInnerRight', 'lowerInnerRight']);
function normalize(v: number[]): Vec3 {
  const n = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / n, v[1] / n, v[2] / n];
}
