// Dev tool (not CI): render cost of two head.glb files on the same bench page (head-bench.html, 640×480, SwiftShader), loaded alternately: fps and Chromium CPU per frame medians, so a geometry change is measured apart from the load on the machine.
// Usage: npx tsx scripts/head/ab-bench.ts OLD.glb NEW.glb   (ROUNDS=6 by default; e.g. git show HEAD~1:models/head.glb > /tmp/old.glb)
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join } from 'node:path';
import type { AddressInfo } from 'node:net';
import { build } from 'vite';
import { readFileSync } from 'node:fs';
import { chromiumCpuMs } from '../bench/chromium-cpu.js';
import { median } from '../bench/measure.js';
import { startE2e } from '../../tests/e2e/harness.js';

const OUT = '/tmp/labbra-head-ab';
const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary', '.css': 'text/css' };
type Name = 'old' | 'new';
interface Run { fps: number; cpu: number; firstFrameMs: number }

/** The built bench page, with /models/head.glb answered from `glb`. */
async function serve(glb: Buffer): Promise<{ server: Server; url: string }> {
  const server = createServer((req, res) => {
    const p = decodeURIComponent((req.url ?? '/').split('?')[0]);
    if (p === '/models/head.glb') { res.writeHead(200, { 'content-type': TYPES['.glb'] }); res.end(glb); return; }
    const path = join(OUT, p);
    readFile(path).then((b) => { res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' }); res.end(b); },
      () => { res.writeHead(404); res.end(); });
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  return { server, url: `http://127.0.0.1:${(server.address() as AddressInfo).port}` };
}



const [oldPath, newPath] = process.argv.slice(2);
if (!oldPath || !newPath) {
  console.error('usage: npx tsx scripts/head/ab-bench.ts OLD.glb NEW.glb (two head.glb files made by npm run build:head)');
  process.exit(2);
}
await build({ configFile: false, root: process.cwd(), base: '/', logLevel: 'error', build: { outDir: OUT, emptyOutDir: true, rollupOptions: { input: 'head-bench.html' } } });
const servers: Record<Name, { server: Server; url: string }> = { old: await serve(readFileSync(oldPath)), new: await serve(readFileSync(newPath)) };
const e2e = await startE2e();
try {
  const page = await e2e.page(640, 480);
  const run = async (url: string): Promise<Run> => {
    await page.goto(url);
    await page.waitForFunction(() => document.title === 'loop' || document.title === 'done', undefined, { timeout: 120000, polling: 5 });
    const c0 = chromiumCpuMs();
    await page.waitForFunction(() => document.title === 'done', undefined, { timeout: 120000 });
    const c1 = chromiumCpuMs();
    const r = await page.evaluate(() => (window as unknown as { benchResult: { fps: number; frames: number; firstFrameMs: number } }).benchResult);
    return { fps: r.fps, cpu: (c1 - c0) / r.frames, firstFrameMs: r.firstFrameMs };
  };
  for (const n of ['old', 'new'] as const) await run(`${servers[n].url}/head-bench.html?seconds=0.3`); // warm up
  const runs: Record<Name, Run[]> = { old: [], new: [] };
  const rounds = Number(process.env.ROUNDS ?? 6);
  for (let k = 0; k < rounds; k++) for (const n of (k % 2 ? ['new', 'old'] : ['old', 'new']) as Name[]) runs[n].push(await run(`${servers[n].url}/head-bench.html?seconds=4`));
  for (const n of ['old', 'new'] as const) {
    const r = runs[n];
    console.log(`${n}: fps median ${median(r.map((x) => x.fps)).toFixed(1)} [${r.map((x) => x.fps.toFixed(1)).join(' ')}], Chromium CPU per frame median ${median(r.map((x) => x.cpu)).toFixed(1)} ms, first frame median ${median(r.map((x) => x.firstFrameMs)).toFixed(0)} ms`);
  }
} finally {
  servers.old.server.close(); servers.new.server.close();
  await e2e.close();
}
