// Software WebGL detection (SwiftShader, llvmpipe): there, 4× MSAA costs more than half the frame rate, so the views draw without it.
let cached: boolean | undefined;

/** True when WebGL runs in software (SwiftShader, llvmpipe). Probed once with a throw-away context, then remembered. */
export function isSoftwareWebGl(): boolean {
  if (cached !== undefined) return cached;
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return (cached = false);
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return (cached = /swiftshader|llvmpipe|software/i.test(name));
}
