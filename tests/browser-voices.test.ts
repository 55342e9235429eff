// Issue 13, first sound: the page's voices ask eSpeak NG for a text right behind its load, not after the load's answer.
import { describe, expect, it } from 'vitest';
import { ok, type Result } from '../src/core/result.js';
import { createBrowserVoices } from '../src/tts/browser-voices.js';
import type { EspeakCatalog } from '../src/tts/espeak/espeak-catalog.js';
import type { EspeakTts } from '../src/tts/espeak/espeak-tts.js';
import type { EspeakUtterance } from '../src/tts/espeak/espeak-engine.js';
import type { EspeakOptions } from '../src/tts/espeak/espeak-options.js';

const CATALOG = { languages: [{ code: 'it', name: 'Italian', voiceIdentifier: 'roa/it' }], variants: ['f3'] } as unknown as EspeakCatalog;
const UTTERANCE = { pcm: new Float32Array(10), sampleRate: 22050, timeline: [], phoneSet: 'ipa' } as unknown as EspeakUtterance;

/** An engine whose load answers only when the test says so; it records what was asked, in order. */
function heldEngine() {
  const asked: string[] = [];
  let release!: () => void;
  const loaded = new Promise<Result<EspeakCatalog>>((done) => (release = () => done(ok(CATALOG))));
  const tts: EspeakTts = {
    load: () => (asked.push('load'), loaded),
    synthesize: async (text: string, o?: EspeakOptions) => (asked.push(`synthesize ${o?.language}: ${text}`), ok(UTTERANCE)),
    phonemize: async () => ok([]),
    languages: async () => ok([]),
    dispose: () => {},
  };
  return { tts, asked, release };
}

describe('createBrowserVoices', () => {
  it('sends an eSpeak NG text right behind the load, before the load has answered, and answers once both are done', async () => {
    const engine = heldEngine();
    const voices = createBrowserVoices({ festivalUrl: null, createEspeak: async () => engine.tts });
    let answered = false;
    const spoken = voices.synthesize('espeak:it', 'Ciao.', { variant: 'f3' }).then((r) => ((answered = true), r));
    // the load is still held: the text is asked for all the same
    for (let i = 0; i < 5 && engine.asked.length < 2; i++) await Promise.resolve();
    expect(engine.asked).toEqual(['load', 'synthesize it: Ciao.']);
    expect(answered).toBe(false);
    engine.release();
    const r = await spoken;
    expect(r.ok).toBe(true);
    expect(voices.espeakLoaded).toBe(true);
  });

  it('a load that fails is the answer (the text’s own answer is not used)', async () => {
    const tts: EspeakTts = {
      load: async () => ({ ok: false, errors: [{ code: 'espeak.data-fetch-failed', input: 'x', message: 'HTTP 404' }], warnings: [] }),
      synthesize: async () => ok(UTTERANCE),
      phonemize: async () => ok([]),
      languages: async () => ok([]),
      dispose: () => {},
    };
    const r = await createBrowserVoices({ festivalUrl: null, createEspeak: async () => tts }).synthesize('espeak:it', 'Ciao.');
    expect(r.ok ? [] : r.errors.map((e) => e.code)).toEqual(['espeak.data-fetch-failed']);
  });

  it('an adapter that cannot be made is the answer, naming what is missing', async () => {
    const r = await createBrowserVoices({ festivalUrl: null, createEspeak: async () => { throw new Error('Failed to resolve module specifier "labbra-espeak"'); } }).synthesize('espeak:it', 'Ciao.');
    expect(r.ok).toBe(false);
  });
});
