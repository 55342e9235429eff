// A three.js renderer on an opaque WebGL2 drawing buffer: the views paint a background colour, so the compositor need not blend the canvas (three.js itself always asks for alpha).
import { WebGLRenderer } from 'three';
import { isSoftwareWebGl } from './software-webgl.js';

export interface OpaqueRendererOptions {
  /** 4× MSAA; default on, except on software WebGL where it halves the frame rate. */
  antialias?: boolean;
  preserveDrawingBuffer?: boolean;
}

/** A WebGLRenderer drawing to `canvas` (a new one by default) through a context created with `alpha: false`; throws as WebGLRenderer does when WebGL2 is missing. */
export function createOpaqueRenderer(canvas: HTMLCanvasElement = document.createElement('canvas'), options: OpaqueRendererOptions = {}): WebGLRenderer {
  const antialias = options.antialias ?? !isSoftwareWebGl();
  const preserveDrawingBuffer = options.preserveDrawingBuffer ?? false;
  const context = canvas.getContext('webgl2', { alpha: false, antialias, depth: true, stencil: false, premultipliedAlpha: true, preserveDrawingBuffer });
  if (!context) throw new Error('WebGL2 is not available on this canvas');
  return new WebGLRenderer({ canvas, context, antialias, preserveDrawingBuffer });
}
