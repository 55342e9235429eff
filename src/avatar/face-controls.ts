// A face's controls: each named shape (an ARKit blend shape, an Oculus viseme, a VRM expression, or a custom target) and the morph targets it moves, found by name across all meshes.
import type { Mesh, Object3D } from 'three';
import { matchStandardName, normalizeName, type Convention, type StandardName } from './conventions.js';

/** One morph target a control moves, at `weight` per unit of the control. */
export interface MorphBind {
  mesh: Mesh;
  index: number;
  weight: number;
}

/** A weight the avatar can set: one blend shape / viseme / expression, possibly on several meshes. */
export interface FaceControl {
  /** The avatar's own name (morph target or VRM expression name). */
  readonly name: string;
  /** The standard name it stands for, when it follows a convention. */
  readonly standard: StandardName | undefined;
  readonly binds: readonly MorphBind[];
  /** Sets the weight (0 … 1); for a VRM expression, `flush` then applies it. */
  set(weight: number): void;
  /**
   * Sets the weight to `values[index]`: the per-frame form. A number passed to a call the compiler does not inline is boxed
   * (an allocation each frame); an array and an index are not (scripts/bench-avatar.ts counts the collections).
   */
  setFrom(values: ArrayLike<number>, index: number): void;
}

/** A morph target that follows no convention (reported, not driven). */
export interface UnmappedTarget {
  mesh: string;
  name: string;
}

export interface FoundControls {
  controls: FaceControl[];
  unmapped: UnmappedTarget[];
  /** Meshes with morph targets. */
  meshes: Mesh[];
}

/** A control writing `weight × bind.weight` into each bound influence (no allocation). */
export function morphControl(name: string, standard: StandardName | undefined, binds: MorphBind[]): FaceControl {
  const influences = binds.map((b) => b.mesh.morphTargetInfluences!);
  return {
    name,
    standard,
    binds,
    set(weight: number) {
      for (let i = 0; i < binds.length; i++) influences[i][binds[i].index] = weight * binds[i].weight;
    },
    setFrom(values: ArrayLike<number>, index: number) {
      const weight = values[index];
      for (let i = 0; i < binds.length; i++) influences[i][binds[i].index] = weight * binds[i].weight;
    },
  };
}

/**
 * Every morph target under `root`, grouped by the standard name it matches (or by the explicit map
 * `names`: the avatar's target name → a standard name, or to a name of the avatar's own choosing for a
 * custom control). Targets with the same name on several meshes (head, teeth, beard …) are one control.
 */
export function findMorphControls(root: Object3D, names: Readonly<Record<string, string>> = {}): FoundControls {
  const mapped = new Map<string, string>();
  for (const [from, to] of Object.entries(names)) mapped.set(normalizeName(from), to);
  const groups = new Map<string, { standard: StandardName | undefined; name: string; binds: MorphBind[] }>();
  const unmapped: UnmappedTarget[] = [];
  const meshes: Mesh[] = [];
  root.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || !mesh.morphTargetDictionary || !mesh.morphTargetInfluences) return;
    meshes.push(mesh);
    for (const [targetName, index] of Object.entries(mesh.morphTargetDictionary)) {
      const explicit = mapped.get(normalizeName(targetName));
      const standard = matchStandardName(explicit ?? targetName);
      const key = standard ? `${standard.convention}:${standard.name}` : explicit !== undefined ? `custom:${explicit}` : undefined;
      if (key === undefined) {
        unmapped.push({ mesh: mesh.name, name: targetName });
        continue;
      }
      let group = groups.get(key);
      if (!group) groups.set(key, (group = { standard, name: targetName, binds: [] }));
      group.binds.push({ mesh, index, weight: 1 });
    }
  });
  const controls = [...groups.values()].map((g) => morphControl(g.name, g.standard, g.binds));
  return { controls, unmapped, meshes };
}

/** The conventions present, with how many of their names were found. */
export function conventionCounts(controls: readonly FaceControl[]): Partial<Record<Convention, number>> {
  const out: Partial<Record<Convention, number>> = {};
  for (const c of controls) if (c.standard) out[c.standard.convention] = (out[c.standard.convention] ?? 0) + 1;
  return out;
}
