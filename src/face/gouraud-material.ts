// A matte (Lambert) material lit per vertex from an irradiance spherical harmonic (Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance Environment Maps": 9 L2 coefficients): the scene's ambient, hemisphere and directional lights folded into 9 colours once per frame, so the vertex shader does a short polynomial instead of a light loop and the fragment shader nothing (cheap on software WebGL; the head has ~3 px per triangle at 640×480).
import {
  Color, FrontSide, LinearSRGBColorSpace, NoToneMapping, ShaderMaterial, SRGBColorSpace, Vector3,
  type Camera, type Light, type Object3D, type Scene, type Side, type WebGLProgramParametersWithUniforms, type WebGLRenderer,
} from 'three';
import { ENCODE_SRGB_GLSL } from './srgb-fit.js';

const vertexShader = /* glsl */ `
#include <common>
#include <color_pars_vertex>
#include <morphtarget_pars_vertex>
uniform vec3 irradianceSH[ 9 ];
varying vec3 vLightFront;
#ifdef DOUBLE_SIDED
varying vec3 vLightBack;
#endif
#ifdef SPECULAR
uniform vec3 keyDir;
varying float vSpec;
#endif
#if defined( VERTEX_OUTPUT ) && ! defined( encodeSRGB )
// IEC 61966-2-1 sRGB transfer, per vertex (src/face/srgb-fit.ts): the fragment shader then only writes the interpolated colour
${ENCODE_SRGB_GLSL}#endif

void main() {
  #include <color_vertex>
  #include <beginnormal_vertex>
  #include <morphnormal_vertex>
  #include <begin_vertex>
  #include <morphtarget_vertex>
  #include <project_vertex>
  vec3 n = normalize( mat3( modelMatrix ) * objectNormal );
  // even (bands 0, 2) and odd (band 1) parts, so the back side is even − odd
  vec3 even = irradianceSH[ 0 ] + irradianceSH[ 4 ] * ( n.x * n.y ) + irradianceSH[ 5 ] * ( n.y * n.z )
    + irradianceSH[ 6 ] * ( 3.0 * n.z * n.z - 1.0 ) + irradianceSH[ 7 ] * ( n.x * n.z ) + irradianceSH[ 8 ] * ( n.x * n.x - n.y * n.y );
  vec3 odd = irradianceSH[ 1 ] * n.y + irradianceSH[ 2 ] * n.z + irradianceSH[ 3 ] * n.x;
  #ifdef UNLIT
  vLightFront = vec3( 1.0 );
  #else
  vLightFront = max( even + odd, vec3( 0.0 ) );
  #endif
  #ifdef DOUBLE_SIDED
  vLightBack = max( even - odd, vec3( 0.0 ) );
  #endif
  #ifdef VERTEX_OUTPUT
  vLightFront = encodeSRGB( min( vColor.rgb * vLightFront, vec3( 1.0 ) ) );
  #ifdef DOUBLE_SIDED
  vLightBack = encodeSRGB( min( vColor.rgb * vLightBack, vec3( 1.0 ) ) );
  #endif
  #endif
  #ifdef SPECULAR
  // n·h of the key light per vertex (0 where the light is behind the surface); the fragment shader raises it to the power
  vec3 h = normalize( keyDir + normalize( cameraPosition - ( modelMatrix * vec4( transformed, 1.0 ) ).xyz ) );
  vSpec = dot( n, keyDir ) > 0.0 ? max( dot( n, h ), 0.0 ) : 0.0;
  #endif
}
`;

const fragmentShader = /* glsl */ `
#include <common>
#ifndef VERTEX_OUTPUT
#include <color_pars_fragment>
#endif
varying vec3 vLightFront;
#ifdef DOUBLE_SIDED
varying vec3 vLightBack;
#endif
#ifdef SPECULAR
uniform vec3 keyColor;
uniform float shininess;
uniform float specular;
varying float vSpec;
#endif

void main() {
  #ifdef DOUBLE_SIDED
  vec3 light = gl_FrontFacing ? vLightFront : vLightBack;
  #else
  vec3 light = vLightFront;
  #endif
  #ifdef SPECULAR
  // Blinn-Phong highlight of the key light, normalised ((s + 8) / 8π): the power per pixel of the interpolated n·h, so the
  // glint stays round on a coarse mesh while costing one varying (only the eyes use it)
  vec3 glint = keyColor * ( specular * ( shininess + 8.0 ) / 25.13 * pow( vSpec, shininess ) );
  #else
  vec3 glint = vec3( 0.0 );
  #endif
  #ifdef VERTEX_OUTPUT
  gl_FragColor = vec4( min( light + glint, vec3( 1.0 ) ), 1.0 ); // a white glint: added after encoding, it saturates either way
  #else
  gl_FragColor = vec4( vColor.rgb * light + glint, 1.0 );
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
  #endif
}
`;

/** Shared by every such material: the 9 coefficients (already × 1/π, the Lambert BRDF), world space. */
const SH = Array.from({ length: 9 }, () => new Vector3());
/** The brightest directional light (world direction toward it, colour × intensity): the specular highlight's. */
const KEY_DIR = new Vector3(0, 0, 1), KEY_COLOR = new Color(0, 0, 0);
let keyPower = 0;
let shFrame = -1;
let shScene: Scene | null = null;
const dir = new Vector3(), tmp = new Vector3(), col = new Color();

// Clamped-cosine convolution per band (Â0 = π, Â1 = 2π/3, Â2 = π/4) × real SH basis constants, per polynomial term.
const B0 = 0.282095, B1 = 0.488603, B2 = 1.092548, B20 = 0.315392, B22 = 0.546274;
const A0 = Math.PI, A1 = (2 * Math.PI) / 3, A2 = Math.PI / 4;

const w = new Float64Array(9);

function addDirectional(c: Color, d: Vector3): void {
  const { x, y, z } = d;
  w[0] = A0 * B0 * B0; w[1] = A1 * B1 * B1 * y; w[2] = A1 * B1 * B1 * z; w[3] = A1 * B1 * B1 * x;
  w[4] = A2 * B2 * B2 * x * y; w[5] = A2 * B2 * B2 * y * z; w[6] = A2 * B20 * B20 * (3 * z * z - 1); w[7] = A2 * B2 * B2 * x * z; w[8] = A2 * B22 * B22 * (x * x - y * y);
  for (let k = 0; k < 9; k++) SH[k].add(tmp.set(c.r, c.g, c.b).multiplyScalar(w[k] / Math.PI));
}

function addLight(o: Object3D): void {
  const l = o as Light & { isDirectionalLight?: boolean; isHemisphereLight?: boolean; isAmbientLight?: boolean; target?: Object3D; groundColor?: Color };
  if (!l.isLight) return;
  col.copy(l.color).multiplyScalar(l.intensity);
  if (l.isAmbientLight) SH[0].add(tmp.set(col.r, col.g, col.b).multiplyScalar(1 / Math.PI));
  else if (l.isHemisphereLight && l.groundColor) {
    // mix(ground, sky, ½ n·u + ½) = (sky + ground)/2 + (sky − ground)/2 · n·u
    const g = l.groundColor, i = l.intensity;
    dir.setFromMatrixPosition(l.matrixWorld).normalize();
    SH[0].add(tmp.set(col.r + g.r * i, col.g + g.g * i, col.b + g.b * i).multiplyScalar(0.5 / Math.PI));
    tmp.set(col.r - g.r * i, col.g - g.g * i, col.b - g.b * i).multiplyScalar(0.5 / Math.PI);
    SH[1].addScaledVector(tmp, dir.y); SH[2].addScaledVector(tmp, dir.z); SH[3].addScaledVector(tmp, dir.x);
  } else if (l.isDirectionalLight && l.target) {
    dir.setFromMatrixPosition(l.matrixWorld).sub(tmp.setFromMatrixPosition(l.target.matrixWorld)).normalize();
    addDirectional(col, dir);
    const power = col.r + col.g + col.b;
    if (power > keyPower) { keyPower = power; KEY_DIR.copy(dir); KEY_COLOR.copy(col); }
  }
}

/** Folds the scene's visible lights into SH (once per rendered frame). */
function gatherLights(renderer: WebGLRenderer, scene: Scene): void {
  const frame = renderer.info.render.frame;
  if (frame === shFrame && scene === shScene) return;
  shFrame = frame; shScene = scene;
  for (const v of SH) v.set(0, 0, 0);
  keyPower = 0; KEY_COLOR.setRGB(0, 0, 0);
  scene.traverseVisible(addLight);
}

function onBeforeRender(renderer: WebGLRenderer, scene: Scene, _camera: Camera): void {
  gatherLights(renderer, scene);
}

export interface GouraudSpecular {
  /** Share of the key light reflected at the highlight's peak (0–1). */
  strength: number;
  /** Blinn-Phong exponent: larger is a smaller, sharper highlight. */
  shininess: number;
}

export interface GouraudOptions {
  /** A per-pixel highlight of the brightest directional light (the eyes' glint). */
  specular?: GouraudSpecular;
  /** The vertex colours as they are, no lighting (the mouth cavity), still encoded per vertex. */
  unlit?: boolean;
}

/**
 * A vertex-coloured matte material lit per vertex by the scene's ambient, hemisphere and directional lights;
 * with `specular`, plus a highlight of the brightest directional light; `unlit`, the colours alone.
 */
export function createGouraudMaterial(name: string, side: Side = FrontSide, options: GouraudOptions = {}): ShaderMaterial {
  const { specular, unlit } = options;
  const uniforms: Record<string, { value: unknown }> = { irradianceSH: { value: SH } };
  if (specular) Object.assign(uniforms, { keyDir: { value: KEY_DIR }, keyColor: { value: KEY_COLOR }, shininess: { value: specular.shininess }, specular: { value: specular.strength } });
  const defines: Record<string, string> = {};
  if (specular) defines.SPECULAR = '';
  if (unlit) defines.UNLIT = '';
  const m = new ShaderMaterial({ name, uniforms, vertexShader, fragmentShader, vertexColors: true, side, defines });
  m.onBeforeRender = onBeforeRender;
  m.onBeforeCompile = vertexOutput;
  return m;
}

/**
 * Matte parts drawn straight to an sRGB or linear target without tone mapping get their final colour per vertex
 * (VERTEX_OUTPUT): the fragment shader then costs one interpolation and a write, where per-pixel sRGB encoding was
 * a third of the frame on software WebGL. (The colour space and tone mapping are part of three's program key.)
 */
function vertexOutput(p: WebGLProgramParametersWithUniforms): void {
  if (p.toneMapping !== NoToneMapping) return;
  const srgb = p.outputColorSpace === SRGBColorSpace;
  if (!srgb && p.outputColorSpace !== LinearSRGBColorSpace) return;
  const head = `#define VERTEX_OUTPUT\n${srgb ? '' : '#define encodeSRGB( c ) ( c )\n'}`;
  p.vertexShader = head + p.vertexShader;
  p.fragmentShader = head + p.fragmentShader;
}
