// Issue 13, first sound: the demo loads its voice (and synthesises a linked text) while the head is still loading, and plays only once the head has drawn a frame.
import type { Page, Route } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { hook, useE2e, watchErrors } from './page-helpers.js';

const e2e = useE2e();
type Stamps = { synthesized: number; faceShown: number; played: number };

/** Holds the head's file until the test lets it through (the trigger that keeps the head loading). */
async function holdHead(page: Page): Promise<() => Promise<void>> {
  let held: Route | null = null;
  let arrived!: () => void;
  const asked = new Promise<void>((done) => (arrived = done));
  await page.route(/\/head[^/]*\.glb(\?|$)/, (route) => {
    // the dev server's module of the `?url` import is a script: only the file's bytes are held
    if (route.request().resourceType() === 'script') return route.continue();
    held = route;
    arrived();
  });
  return async () => {
    await asked;
    await held!.continue();
  };
}

describe('the demo’s first sound', () => {
  it('loads the voice of the page’s language while the head is still loading', async () => {
    const page = await e2e.page(1366, 900);
    const errors = watchErrors(page);
    const release = await holdHead(page);
    await page.goto(`${e2e.baseUrl}/`, { waitUntil: 'domcontentloaded' });
    await page.waitForFunction(`${hook}.espeakLoaded === true`, null, { timeout: 120000 });
    expect(await page.evaluate(`${hook}.faceReady`)).toBe(false);
    await release();
    await page.waitForFunction(`${hook}.faceReady === true`, null, { timeout: 120000 });
    expect(errors).toEqual([]);
    await page.context().close();
  }, 300000);

  it('synthesises a linked text while the head loads, and plays it only after the head has drawn a frame', async () => {
    const page = await e2e.page(1366, 900);
    const errors = watchErrors(page);
    const release = await holdHead(page);
    // No user gesture: the page asks for a click when it plays (the AudioContext stays suspended), which is the moment it plays.
    await page.goto(`${e2e.baseUrl}/?speak=1&text=${encodeURIComponent('Buongiorno a tutti.')}`, { waitUntil: 'domcontentloaded' });
    await page.waitForFunction(`${hook}.firstSound().synthesized > 0`, null, { timeout: 120000 });
    // The speech is ready; the head is held back: nothing plays, the speaker has not been asked.
    expect(await page.evaluate(`${hook}.faceReady`)).toBe(false);
    expect(await page.evaluate(`${hook}.firstSound()`)).toMatchObject({ faceShown: -1, played: -1 });
    expect(await page.evaluate(`${hook}.events.length`)).toBe(0);
    expect(await page.evaluate(`${hook}.state()`)).toBe('idle');
    await release();
    await page.waitForFunction(`${hook}.events.length > 0`, null, { timeout: 120000 });
    const stamps = (await page.evaluate(`${hook}.firstSound()`)) as Stamps;
    expect(stamps.faceShown).toBeGreaterThan(stamps.synthesized);
    expect(stamps.played).toBeGreaterThanOrEqual(stamps.faceShown);
    expect(await page.evaluate(`${hook}.events[0].type`)).toMatch(/^(blocked|start)$/);
    expect(await page.evaluate(`${hook}.lastSpoken.text`)).toBe('Buongiorno a tutti.');
    expect(errors).toEqual([]);
    await page.context().close();
  }, 300000);
});
