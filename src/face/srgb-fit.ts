// The sRGB transfer (IEC 61966-2-1) without pow: 1.055·c^(1/2.4) − 0.055 fitted in c^(1/2), c^(1/4), c^(1/8) (coefficients from Ian Taylor, "sRGB approximations for HLSL", 2012), the linear segment kept; the per-vertex encode of the head's materials.

/** Weights of c^(1/2), c^(1/4), c^(1/8) and c. */
export const SRGB_FIT = [0.662002687, 0.68412206, -0.323583601, -0.022541147] as const;

/** Below this linear value the curve is the straight segment 12.92·c. */
export const SRGB_LINEAR_LIMIT = 0.0031308;

/** The fit in JavaScript (what the GLSL below computes), for tests. */
export function encodeSrgbFit(c: number): number {
  if (c <= SRGB_LINEAR_LIMIT) return c * 12.92;
  const s1 = Math.sqrt(c), s2 = Math.sqrt(s1), s3 = Math.sqrt(s2);
  return SRGB_FIT[0] * s1 + SRGB_FIT[1] * s2 + SRGB_FIT[2] * s3 + SRGB_FIT[3] * c;
}

const f = (x: number): string => x.toFixed(9);

/** GLSL `vec3 encodeSRGB( vec3 c )`: three square roots per component instead of exp2 and log2 (dearer on software WebGL). */
export const ENCODE_SRGB_GLSL = /* glsl */ `
vec3 encodeSRGB( vec3 c ) {
  vec3 s1 = sqrt( c ), s2 = sqrt( s1 ), s3 = sqrt( s2 );
  vec3 curve = ${f(SRGB_FIT[0])} * s1 + ${f(SRGB_FIT[1])} * s2 + ${f(SRGB_FIT[2])} * s3 + ${f(SRGB_FIT[3])} * c;
  return mix( curve, c * 12.92, vec3( lessThanEqual( c, vec3( ${SRGB_LINEAR_LIMIT} ) ) ) );
}
`;
