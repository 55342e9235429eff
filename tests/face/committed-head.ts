// Test helper: the committed models/head.glb set up as an MpegHead in Node (no browser, no fetch).
import { readFileSync } from 'node:fs';
import { MpegHead } from '../../src/face/mpeg-head.js';

export const HEAD_GLB = 'models/head.glb';

/** Parses models/head.glb; throws (failing the test's beforeAll) with the loader's issues if it does not load. */
export async function loadCommittedHead(): Promise<MpegHead> {
  const b = readFileSync(HEAD_GLB);
  const r = await MpegHead.parse(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength), HEAD_GLB);
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.value;
}
