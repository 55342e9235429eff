// The built demo site served from localhost as a host would (hashed assets immutable, pages revalidated, no compression),
// and the page hook that records the first sound (issue 13, first sound): shared by bench:first-sound and its stages.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { readFile } from 'node:fs/promises';
import { extname, join } from 'node:path';

const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.glb': 'model/gltf-binary', '.svg': 'image/svg+xml', '.json': 'application/json', '.wasm': 'application/wasm' };

export interface Site { server: Server; url: string; bytes: number }

/** Serves `dir`; counts the bytes sent (reset `bytes` before a visit). */
export async function serveSite(dir: string): Promise<Site> {
  const site: Site = { server: undefined as unknown as Server, url: '', bytes: 0 };
  site.server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const file = join(dir, path.endsWith('/') ? `${path}index.html` : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, {
        'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
        'content-length': body.length,
        'cache-control': path.startsWith('/assets/') ? 'public, max-age=31536000, immutable' : 'no-cache',
      });
      res.end(body);
      site.bytes += body.length;
    } catch {
      res.writeHead(404).end();
    }
  });
  await new Promise<void>((ok) => site.server.listen(0, '127.0.0.1', () => ok()));
  site.url = `http://127.0.0.1:${(site.server.address() as AddressInfo).port}/`;
  return site;
}

/**
 * Records the first scheduled sound in the page: `window.__firstSound` in ms since the navigation started — performance.now()
 * at start(when) plus when − currentTime, i.e. when its first sample plays on the AudioContext's clock.
 */
export const FIRST_SOUND_HOOK = `(() => {
  const start = AudioBufferSourceNode.prototype.start;
  AudioBufferSourceNode.prototype.start = function (when, ...rest) {
    if (window.__firstSound === undefined && this.buffer && this.buffer.duration > 0.05) {
      const ahead = Math.max(0, (when ?? 0) - this.context.currentTime);
      window.__firstSound = performance.now() + ahead * 1000;
    }
    return start.call(this, when, ...rest);
  };
})()`;

/**
 * Records when the demo's head was first drawn, in ms since the navigation started: `window.__headShown`, the first animation
 * frame in which the page's test hook says the face is ready (the render loop draws the face in every frame). A page whose
 * hook tells the frame itself (`firstSound().faceShown`, stamped in the frame the render loop first drew the head) is read
 * from that instead (headShown() below).
 */
export const HEAD_SHOWN_HOOK = `(() => {
  const watch = () => {
    const l = window.__labbra;
    if (l && l.faceReady) { window.__headShown = performance.now(); return; }
    requestAnimationFrame(watch);
  };
  requestAnimationFrame(watch);
})()`;

/** In the page: when the head was first drawn (the page's own stamp when it has one), or undefined while it is not. */
export function headShown(): number | undefined {
  const w = window as unknown as { __headShown?: number; __labbra?: { firstSound?: () => { faceShown: number } } };
  const own = w.__labbra?.firstSound?.().faceShown;
  if (own !== undefined) return own > 0 ? own : undefined;
  return w.__headShown;
}
