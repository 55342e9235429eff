// The `labbra/face` entry: the MPEG-4 head in three.js (FDP feature points, FAPU, one morph target per FAP) and its animation clips.
export { MpegHead } from './mpeg-head.js';
export type { MpegHeadOptions } from './mpeg-head.js';
export { createThreePointLights } from './lights.js';
export { isSoftwareWebGl } from './software-webgl.js';
export { parseHeadMeta } from './fdp.js';
export type { HeadMeta, FeaturePoint, MorphReference, Vec3 } from './fdp.js';
export { fapuFromFdp } from './fapu.js';
export { buildMorphMap, applyMorphMap } from './morph-map.js';
export type { MorphMap } from './morph-map.js';
export { buildLipPairs, resolveLipContact } from './lip-contact.js';
export type { LipPair } from './lip-contact.js';
export { tracksToAnimationClip, fapMorphName } from './fap-animation-clip.js';
export type { FapMorphBinding, FapMorphIndex, FapAnimationClipOptions } from './fap-animation-clip.js';
export { tracksToHeadAnimationClip } from './head-animation-clip.js';
export { animationClipToGlb, morphCarrierMesh } from './fap-animation-glb.js';
export { installFileReader } from './file-reader-shim.js';
