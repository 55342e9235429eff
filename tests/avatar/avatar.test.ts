// Avatar.fromObject on the test avatars (the head as ARKit, Oculus and VRM faces whose shapes mix its FAP morphs): conventions found, lip points found on the mesh, the solve closes, rounds, spreads and opens as the PRPs ask, eyes follow the idle motion, bad input is an issue.
import { readFileSync } from 'node:fs';
import { Mesh, Object3D } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { Avatar } from '../../src/avatar/avatar.js';
import { fapLipTargets, prpLipTargets, ROW, ROW_COUNT } from '../../src/avatar/lip-targets.js';
import { parseAvatar } from '../../src/avatar/load-avatar.js';
import { computeTracks } from '../../src/core/compute-tracks.js';
import { createFapFrame } from '../../src/core/fap.js';
import { DEFAULT_FAPU } from '../../src/core/fapu.js';
import { prpToFap } from '../../src/core/prp-to-fap.js';
import { IT_VCV_PACK } from '../../src/lipdata/it-vcv.js';
import { createPrpFrame, createPrpSampler } from '../../src/core/prp-sampler.js';
import type { Tracks } from '../../src/core/tracks.js';
import { AVATAR_FILES, type AvatarKind } from '../../scripts/avatar/build-avatars.js';
import { evaluate, loadAvatarFile } from '../../scripts/avatar/evaluate.js';
import { italianTimeline } from '../../scripts/bench/italian-timeline.js';

const FDP = JSON.parse(readFileSync('models/head-fdp.json', 'utf8')) as Record<string, { mesh: string; vertex: number; position: number[] }>;
/** Each test avatar's size against the head: the Oculus one is in cm and 10 % wider, the VRM one 0.92 of it. */
const SCALE: Record<AvatarKind, { across: number; vertical: number }> = { arkit: { across: 1, vertical: 1 }, oculus: { across: 110, vertical: 100 }, vrm: { across: 0.92, vertical: 0.92 } };
const KINDS = Object.keys(AVATAR_FILES) as AvatarKind[];

function tracksOf(phones: Array<[string, number]>): Tracks {
  let t = 0;
  const timeline = phones.map(([phone, d]) => { const s = { phone, start: t, end: t + d }; t += d; return s; });
  const r = computeTracks(timeline, { pack: IT_VCV_PACK, fps: 60, phones: 'festival-it' });
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.value;
}

/** Plays the tracks through the avatar; calls `at` at each phoneme's middle frame. */
function play(avatar: Avatar, tracks: Tracks, at: (phone: string) => void): void {
  const frame = createFapFrame();
  const prp = createPrpFrame();
  const sampler = createPrpSampler(tracks);
  avatar.reset();
  for (let i = 0; i < tracks.frameCount; i++) {
    for (const [n, c] of Object.entries(tracks.fap)) frame[Number(n)] = c[i];
    sampler.sample(i / tracks.fps, prp);
    avatar.applyFaps(frame, prp);
    const time = i / tracks.fps;
    const p = tracks.phonemes.find((q) => time >= q.start && time < q.end);
    if (p && Math.abs(time - (p.start + p.end) / 2) <= 0.5 / tracks.fps) at(p.phone);
  }
}

const weight = (a: Avatar, name: string) => a.weights[a.controlNames.indexOf(name)] ?? 0;

const avatars = {} as Record<AvatarKind, Avatar>;
beforeAll(async () => {
  for (const kind of KINDS) avatars[kind] = await loadAvatarFile(AVATAR_FILES[kind]);
}, 120000);

describe('the test avatars are found and measured', () => {
  it('finds each convention and drives the mouth with it, measured, without warnings', () => {
    expect(avatars.arkit.report.conventions.arkit?.length).toBe(52);
    expect(avatars.arkit.report.mouth).toBe('arkit');
    expect(avatars.oculus.report.conventions.oculus?.length).toBe(15);
    expect(avatars.oculus.report.mouth).toBe('oculus');
    expect(avatars.vrm.report.conventions.vrm).toEqual(['aa', 'ih', 'ou', 'ee', 'oh']);
    expect(avatars.vrm.report.mouth).toBe('vrm');
    for (const kind of KINDS) {
      expect(avatars[kind].report.method, kind).toBe('measured');
      expect(avatars[kind].report.warnings, kind).toEqual([]);
      expect(avatars[kind].report.unmapped, kind).toEqual([]);
    }
    expect(avatars.arkit.report.controls).toContain('mouthClose');
    expect(avatars.oculus.report.unused).toEqual(['viseme_sil']); // a zero shape moves no lip
  });

  it('finds the lip contact, corners, chin and the inner lips halfway to the corners on the mesh: the head’s own FDP 2.2, 2.3, 8.3, 8.4, 2.10, 2.6–2.9 — in metres facing +z, in cm facing −z, or scaled', () => {
    for (const kind of KINDS) {
      const p = avatars[kind].report.lipPoints;
      for (const [name, fdp] of [['upperInner', '2.2'], ['lowerInner', '2.3'], ['chin', '2.10'],
        ['upperInnerLeft', '2.6'], ['lowerInnerLeft', '2.8'], ['upperInnerRight', '2.7'], ['lowerInnerRight', '2.9']] as const) {
        expect({ kind, name, mesh: p[name]?.mesh, vertex: p[name]?.vertex }).toEqual({ kind, name, mesh: FDP[fdp].mesh, vertex: FDP[fdp].vertex });
      }
      // the corners: where the opening's tearing of the contact line fades out. Since the head's lip seal (main, 3d31294) the
      // head's corners stay sealed 2–3 mm inside its FDP 8.3 / 8.4: the vertex found is the contact row's next one in (2.1 mm)
      const skinPos = (avatars[kind].object.getObjectByName('skin_lips') as Mesh).geometry.attributes.position;
      for (const [name, fdp] of [['cornerLeft', '8.3'], ['cornerRight', '8.4']] as const) {
        const v = p[name]!.vertex, f = FDP[fdp];
        expect(p[name]!.mesh).toBe(f.mesh);
        const o = FDP[fdp === '8.3' ? '8.4' : '8.3'].vertex;
        // mm on the head: distances over the avatar's own FDP 8.3–8.4 width, times the head's
        const mm = 1000 * Math.abs(FDP['8.3'].position[0] - FDP['8.4'].position[0]) / Math.hypot(skinPos.getX(f.vertex) - skinPos.getX(o), skinPos.getY(f.vertex) - skinPos.getY(o), skinPos.getZ(f.vertex) - skinPos.getZ(o));
        const d = Math.hypot(skinPos.getX(v) - skinPos.getX(f.vertex), skinPos.getY(v) - skinPos.getY(f.vertex), skinPos.getZ(v) - skinPos.getZ(f.vertex)) * mm;
        expect(d, `${kind} ${name}: mm from FDP ${fdp}`).toBeLessThan(3);
        expect(Math.abs(skinPos.getY(v) - skinPos.getY(f.vertex)) * mm, `${kind} ${name}: height from FDP ${fdp}, mm`).toBeLessThan(1);
      }
    }
  });

  it('measures the avatar’s own FAPU: MW0 from its corners, MNS0 from its nose base, in its own units', () => {
    const mw = Math.abs(FDP['8.3'].position[0] - FDP['8.4'].position[0]);
    const mns = FDP['9.15'].position[1] - FDP['2.2'].position[1];
    for (const kind of KINDS) {
      const m = avatars[kind].report.measures!;
      // the corners a vertex inside the FDPs (see above): 7 to 8 % narrower
      expect(m.MW0 / (mw * SCALE[kind].across), kind).toBeGreaterThan(0.9);
      expect(m.MW0 / (mw * SCALE[kind].across), kind).toBeLessThan(1.001);
      // the nose base is found 12 % below the head's own 9.15 (where the columella passes the upper lip's front)
      expect(m.MNS0 / (mns * SCALE[kind].vertical), kind).toBeGreaterThan(0.8);
      expect(m.MNS0 / (mns * SCALE[kind].vertical), kind).toBeLessThan(1.05);
    }
  });
});

describe('the solve', () => {
  const speech = [['pau', 0.3], ['a1', 0.25], ['m', 0.2], ['u1', 0.25], ['m', 0.2], ['a', 0.25], ['p', 0.15], ['i1', 0.25], ['f', 0.2], ['o', 0.25], ['pau', 0.3]] as Array<[string, number]>;

  it('closes on /m p/, rounds on /u/, opens on /a/ (read from the drawn geometry) on every kind', () => {
    const tracks = tracksOf(speech);
    for (const kind of KINDS) {
      const seen: Record<string, number> = {};
      play(avatars[kind], tracks, (phone) => {
        const s = avatars[kind].lipState()!;
        seen[phone] = (seen[phone] ?? 0) + 1;
        if (phone === 'm' || phone === 'p') {
          expect(s.gap, `${kind} /${phone}/ gap`).toBeLessThanOrEqual(0.5);
          expect(s.sideGap, `${kind} /${phone}/ gap halfway to the corners`).toBeLessThanOrEqual(0.5);
        }
        if (phone === 'u1') {
          expect(s.width, `${kind} /u/ width`).toBeLessThan(-2);
          expect(s.protrusion, `${kind} /u/ protrusion`).toBeGreaterThan(0.5);
          expect(s.gap, `${kind} /u/ gap`).toBeGreaterThan(4);
        }
        if (phone === 'a1' || phone === 'a') expect(s.gap, `${kind} /${phone}/ gap`).toBeGreaterThan(6);
        if (phone === 'i1') expect(s.width, `${kind} /i/ width`).toBeGreaterThan(0.5);
      });
      expect(seen.m, kind).toBe(2);
    }
  });

  it('on the ARKit face a closure with the jaw open is jawOpen with mouthClose (no single shape closes it), rounding is funnel/pucker, /f/ rolls the lower lip', () => {
    const a = avatars.arkit;
    play(a, tracksOf(speech), (phone) => {
      if (phone === 'm') {
        expect(a.targets[ROW.chinY]).toBeLessThan(-4); // the data keeps the jaw 5 mm open on /m/
        expect(weight(a, 'jawOpen')).toBeGreaterThan(0.2);
        expect(weight(a, 'mouthClose')).toBeGreaterThan(0.2);
      }
      if (phone === 'u1') expect(weight(a, 'mouthFunnel') + weight(a, 'mouthPucker')).toBeGreaterThan(0.2);
      if (phone === 'i1') expect(weight(a, 'mouthStretchLeft') + weight(a, 'mouthSmileLeft') + weight(a, 'mouthDimpleLeft')).toBeGreaterThan(0.05);
      if (phone === 'f') expect(weight(a, 'mouthRollLower') + weight(a, 'mouthUpperUpLeft') + weight(a, 'mouthShrugLower')).toBeGreaterThan(0.1);
    });
    const o = avatars.oculus;
    play(o, tracksOf(speech), (phone) => {
      if (phone === 'f') expect(weight(o, 'viseme_FF')).toBeGreaterThan(0.2);
      if (phone === 'u1') expect(weight(o, 'viseme_U') + weight(o, 'viseme_O') + weight(o, 'viseme_CH') + weight(o, 'viseme_RR')).toBeGreaterThan(0.2);
    });
  });

  it('what the solver predicts is what is drawn (morph targets are linear): rows equal to 1e-6 mm', () => {
    const tracks = tracksOf(speech);
    for (const kind of KINDS) {
      const a = avatars[kind];
      const predicted = new Float64Array(ROW_COUNT), drawn = new Float64Array(ROW_COUNT);
      play(a, tracks, () => {
        a.predicted(predicted);
        a.drawnRows(drawn);
        for (let r = 0; r < ROW_COUNT; r++) expect(Math.abs(predicted[r] - drawn[r]), `${kind} row ${r}`).toBeLessThan(1e-6);
      });
    }
  });

  it('over 20 s of Italian: lips within 1.2 mm (median) and 2.5 mm (95 %) of the PRP targets (ARKit: 0.15, 0.8), every closure reached; the fixed table does worse', () => {
    const tracks = [computeTracks(italianTimeline(20, 3), { pack: IT_VCV_PACK, fps: 60, phones: 'festival-it' })].map((r) => { if (!r.ok) throw new Error(); return r.value; });
    for (const kind of KINDS) {
      const f = evaluate(avatars[kind], tracks);
      expect(f.lips.median, kind).toBeLessThan(kind === 'arkit' ? 0.15 : 1.2);
      expect(f.lips.p95, kind).toBeLessThan(kind === 'arkit' ? 0.8 : 2.5);
      expect(f.closuresAsked, kind).toBeGreaterThan(50);
      expect(f.closuresMissed, kind).toBe(0);
    }
  });

  it('the fixed name→PRP table (the fallback) misses the targets by more than measurement does', async () => {
    const tracks = [computeTracks(italianTimeline(10, 4), { pack: IT_VCV_PACK, fps: 60, phones: 'festival-it' })].map((r) => { if (!r.ok) throw new Error(); return r.value; });
    for (const kind of KINDS) {
      const table = await loadAvatarFile(AVATAR_FILES[kind], { method: 'table' });
      expect(table.report.method).toBe('table');
      const t = evaluate(table, tracks), m = evaluate(avatars[kind], tracks);
      expect(t.lips.p95, kind).toBeGreaterThan(1.3 * m.lips.p95);
    }
  });

  it('a FAP frame (a .fap file) gives the same lip targets as the PRPs it was made from', () => {
    const frame = createFapFrame();
    const a = new Float64Array(ROW_COUNT), b = new Float64Array(ROW_COUNT);
    for (const prp of [[3.6, 6.4, 13, 1, -0.1, -0.1], [-0.8, -1.5, 5.3, -0.7, 0.9, 0.6], [3, 5.3, 9.7, -3.4, 1.6, 1.1], [0.3, 0.5, 6.5, 0.4, -0.1, -1.8]]) {
      prpToFap(prp[0], prp[1], prp[2], prp[3], prp[4], prp[5], DEFAULT_FAPU, true, frame);
      const rest = { mid: 0, left: 0, right: 0 };
      const closeA = prpLipTargets([prp[0], prp[1], prp[2], prp[3], prp[4], prp[5]], true, rest, a);
      const closeB = fapLipTargets(frame, rest, b);
      expect(closeB).toBe(closeA);
      for (let r = 0; r < ROW_COUNT; r++) expect(b[r], `row ${r} of ${prp}`).toBeCloseTo(a[r], 3);
    }
  });
});

describe('eyes', () => {
  it('blinks and saccades of the idle motion drive eyeBlink* and eyeLook* on the ARKit face', () => {
    const a = avatars.arkit;
    const frame = createFapFrame();
    frame[19] = frame[20] = 1024; // lids closed
    frame[23] = frame[24] = (15 * Math.PI) / 180 / 1e-5; // 15° toward the face's left
    frame[25] = frame[26] = (-6 * Math.PI) / 180 / 1e-5; // 6° up
    a.applyFaps(frame, null);
    const influence = (name: string) => { const m = a.object.getObjectByName('lid_shells') as Mesh; return m.morphTargetInfluences![m.morphTargetDictionary![name]]; };
    expect(influence('eyeBlinkLeft')).toBe(1);
    expect(influence('eyeBlinkRight')).toBe(1);
    const eye = a.object.getObjectByName('eye_l') as Mesh;
    const look = (name: string) => eye.morphTargetInfluences![eye.morphTargetDictionary![name]];
    expect(look('eyeLookOutLeft')).toBeCloseTo(0.5, 5);
    expect(look('eyeLookInRight')).toBeCloseTo(0.5, 5);
    expect(look('eyeLookInLeft')).toBe(0);
    expect(look('eyeLookUpLeft')).toBeCloseTo(0.2, 5);
    expect(a.report.eyes.look.length).toBe(8);
    a.reset();
    expect(influence('eyeBlinkLeft')).toBe(0);
  });

  it('the Oculus face blinks through its ARKit lid shapes; the VRM face through its blink expressions and turns its eye bones by look-at', () => {
    expect(avatars.oculus.report.eyes).toEqual({ blink: ['eyeBlinkLeft', 'eyeBlinkRight'], look: [] });
    const v = avatars.vrm;
    expect(v.report.eyes).toEqual({ blink: ['blinkLeft', 'blinkRight'], look: ['VRM look-at'] });
    const frame = createFapFrame();
    frame[19] = 1024;
    frame[23] = frame[24] = (10 * Math.PI) / 180 / 1e-5; // 10° toward the face's left (+x in VRM 1.0)
    frame[25] = frame[26] = (5 * Math.PI) / 180 / 1e-5; // 5° down
    v.applyFaps(frame, null);
    const lids = v.object.getObjectByName('lid_shells') as Mesh;
    expect(lids.morphTargetInfluences![lids.morphTargetDictionary!['Fcl_EYE_Close_L']]).toBeCloseTo(1, 5);
    expect(lids.morphTargetInfluences![lids.morphTargetDictionary!['Fcl_EYE_Close_R']]).toBeCloseTo(0, 5);
    const eye = v.object.getObjectByName('leftEye')!;
    v.object.updateMatrixWorld(true);
    const front = eye.getWorldDirection(new (eye.position.constructor as typeof import('three').Vector3)());
    expect(front.x).toBeGreaterThan(Math.sin((8 * Math.PI) / 180)); // turned toward +x
    expect(front.y).toBeLessThan(-Math.sin((3 * Math.PI) / 180)); // and down
    v.reset();
  });
});

describe('bad input is an issue, never a throw', () => {
  it('an object without mouth shapes, a null root, bad options', async () => {
    const empty = Avatar.fromObject(new Object3D());
    expect(empty.ok).toBe(false);
    if (!empty.ok) expect(empty.errors[0].code).toBe('avatar.no-mouth');
    const nothing = Avatar.fromObject(null as unknown as Object3D);
    expect(nothing.ok).toBe(false);
    const bad = Avatar.fromObject(avatars.arkit.object, { mouth: 'klingon' as never, method: 'guess' as never, eyeTurn: -3, dataFace: { MW0: -1 } });
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.errors.map((e) => e.input)).toEqual(['avatar: options.mouth', 'avatar: options.method', 'avatar: options.eyeTurn', 'avatar: options.dataFace.MW0']);
    const junk = await parseAvatar(new Uint8Array([1, 2, 3, 4]).buffer, { input: 'junk.glb' });
    expect(junk.ok).toBe(false);
    if (!junk.ok) expect(junk.errors[0]).toMatchObject({ code: 'avatar.parse', input: 'junk.glb' });
  });

  it('lip points given as bad vertex indices fall back to the table with a warning naming them', async () => {
    const a = await loadAvatarFile(AVATAR_FILES.oculus, { lipPoints: { upperInner: { mesh: 'skin_lips', vertex: 99999 } } });
    expect(a.report.method).toBe('table');
    expect(a.report.warnings.map((w) => w.input)).toContain(`${AVATAR_FILES.oculus}: options.lipPoints.upperInner`);
  });

  it('lip points given as vertex indices are used as given', async () => {
    const lp = Object.fromEntries(Object.entries(avatars.arkit.report.lipPoints).map(([k, v]) => [k, { mesh: v!.mesh, vertex: v!.vertex }]));
    const a = await loadAvatarFile(AVATAR_FILES.arkit, { lipPoints: lp });
    expect(a.report.method).toBe('measured');
    expect(a.report.lipPoints).toEqual(avatars.arkit.report.lipPoints);
  });

  it('an explicit name map drives targets that follow no convention', async () => {
    const b = readFileSync(AVATAR_FILES.arkit);
    const renamed = await parseAvatar(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer, { input: 'renamed' });
    if (!renamed.ok) throw new Error();
    const root = renamed.value.object;
    // rename every target to a private name, then map those back
    const names: Record<string, string> = {};
    root.traverse((o) => {
      const m = o as Mesh;
      if (!m.isMesh || !m.morphTargetDictionary) return;
      m.morphTargetDictionary = Object.fromEntries(Object.entries(m.morphTargetDictionary).map(([k, i]) => { names[`Key_${i}`] = k; return [`Key_${i}`, i]; }));
    });
    const unmapped = Avatar.fromObject(root);
    expect(unmapped.ok).toBe(false);
    if (!unmapped.ok) expect(unmapped.errors[0].message).toContain('52 other morph target names');
    const mapped = Avatar.fromObject(root, { names });
    expect(mapped.ok).toBe(true);
    if (mapped.ok) {
      expect(mapped.value.report.mouth).toBe('arkit');
      expect(mapped.value.report.lipPoints).toEqual(avatars.arkit.report.lipPoints);
    }
  });
});
