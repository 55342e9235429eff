// The voices a page can speak with (issue 3): eSpeak NG's languages (lazily loaded, GPL-3.0 chunk) and, when its server answers, Festival's voices.
import { fail, ok, type Result } from '../core/result.js';
import { espeakMissing } from './espeak-missing.js';
// The eSpeak NG voice is the package `labbra-espeak` (GPL-3.0, installed by the user; in this repository its source,
// src/tts/espeak, through the alias in vite.config.ts and the paths in tsconfig.json). Imported on first use only.
import type { EspeakCatalog, EspeakProgressListener, EspeakTts } from 'labbra-espeak';
import { festivalSpeak, festivalVoices, type FestivalVoiceInfo } from './festival-client.js';
import type { PieceOptions, PieceVoice, Utterance } from './voice.js';

/** One entry of the voice menu. `id` is `espeak:<language>` or `festival:<voice name>`. */
export interface VoiceChoice {
  id: string;
  label: string;
  engine: 'espeak' | 'festival';
  language: string;
}

export interface SpeakRequest {
  /** Speed factor, 1 = normal. */
  rate?: number;
  /** eSpeak NG pitch 0–100 (50 normal); Festival ignores it. */
  pitch?: number;
  /** eSpeak NG voice variant (`m1`, `f3` …). */
  variant?: string;
  signal?: AbortSignal;
}

/** The languages offered before eSpeak NG's catalog is loaded (issue 3: Italian first, the data's language). */
export const ESPEAK_STARTER: readonly VoiceChoice[] = [
  { id: 'espeak:it', label: 'Italian', engine: 'espeak', language: 'it' },
  { id: 'espeak:en', label: 'English', engine: 'espeak', language: 'en' },
  { id: 'espeak:fr', label: 'French', engine: 'espeak', language: 'fr' },
  { id: 'espeak:de', label: 'German', engine: 'espeak', language: 'de' },
  { id: 'espeak:es', label: 'Spanish', engine: 'espeak', language: 'es' },
];

export interface BrowserVoicesOptions {
  /** Base URL of the Festival voice server as the page reaches it (default `/festival`, the dev server's same-origin proxy). */
  festivalUrl?: string | null;
  /** Makes the eSpeak NG adapter (default: `createEspeakBrowser()` of the package labbra-espeak, imported on first use). */
  createEspeak?: () => Promise<EspeakTts>;
  /** Where the default adapter's worker takes the voice data from: a catalog.json URL (default: the packs bundled with the worker). */
  espeakDataUrl?: string;
}

export interface BrowserVoices {
  /** The menu: eSpeak NG languages (the five first), then the Festival voices found. */
  readonly choices: readonly VoiceChoice[];
  /** eSpeak NG voice variants (after loading). */
  readonly variants: readonly string[];
  readonly espeakLoaded: boolean;
  /** Asks the Festival server for its voices (none, without an error, when it does not answer). */
  findFestival(): Promise<FestivalVoiceInfo[]>;
  /**
   * Loads eSpeak NG once and the voice data of `language` (default `it`; about 0.4 MB for the five first languages,
   * the browser caches it), reporting progress. Call it when the page's head is ready, so that the first Speak is quick.
   */
  loadEspeak(onProgress?: EspeakProgressListener, language?: string): Promise<Result<EspeakCatalog>>;
  synthesize(voiceId: string, text: string, request?: SpeakRequest): Promise<Result<Utterance>>;
  /** eSpeak NG as the voice of streams and the phonemizer of other voices' timings (loads it once). */
  pieceVoice(): Promise<Result<PieceVoice>>;
}

export function createBrowserVoices(options: BrowserVoicesOptions = {}): BrowserVoices {
  const festivalUrl = options.festivalUrl === undefined ? '/festival' : options.festivalUrl;
  const createEspeak =
    options.createEspeak ??
    (async () => {
      const m = await import('labbra-espeak');
      return m.createEspeakBrowser({ dataUrl: options.espeakDataUrl });
    });
  let espeak: Promise<EspeakTts> | undefined;
  let espeakChoices: VoiceChoice[] = [...ESPEAK_STARTER];
  let festivalChoices: VoiceChoice[] = [];
  let festivalInfo = new Map<string, FestivalVoiceInfo>();
  let variants: string[] = [];
  let loaded = false;

  const tts = (): Promise<EspeakTts> => (espeak ??= createEspeak());

  const voices: BrowserVoices = {
    get choices() {
      return [...espeakChoices, ...festivalChoices];
    },
    get variants() {
      return variants;
    },
    get espeakLoaded() {
      return loaded;
    },
    async findFestival() {
      if (!festivalUrl) return [];
      const found = await festivalVoices(festivalUrl, AbortSignal.timeout(4000));
      if (!found.ok) return [];
      festivalInfo = new Map(found.value.map((v) => [v.name, v]));
      festivalChoices = found.value.map((v) => ({ id: `festival:${v.name}`, label: `${v.label}`, engine: 'festival', language: v.language }));
      return found.value;
    },
    async loadEspeak(onProgress, language) {
      let engine: EspeakTts;
      try {
        engine = await tts();
      } catch (error) {
        espeak = undefined;
        return fail(espeakMissing(error));
      }
      const catalog = await engine.load(onProgress, { language });
      if (catalog.ok) {
        loaded = true;
        variants = catalog.value.variants;
        const starters = new Set(ESPEAK_STARTER.map((c) => c.language));
        const rest = catalog.value.languages
          .filter((l) => !starters.has(l.code))
          .map((l): VoiceChoice => ({ id: `espeak:${l.code}`, label: `${l.name} (${l.code})`, engine: 'espeak', language: l.code }));
        espeakChoices = [...ESPEAK_STARTER, ...rest];
      }
      return catalog;
    },
    async synthesize(voiceId, text, request = {}) {
      const [engine, ...rest] = voiceId.split(':');
      const name = rest.join(':');
      if (engine === 'festival' && festivalUrl) {
        const info = festivalInfo.get(name);
        const r = await festivalSpeak(text, { voice: name, rate: request.rate, url: festivalUrl, signal: request.signal });
        if (!r.ok) return r;
        return { ok: true, value: { wav: r.value.audio, sampleRate: r.value.sampleRate, timeline: r.value.timeline, phoneSet: r.value.phoneSet ?? info?.phoneSet ?? 'auto' }, warnings: r.warnings };
      }
      if (engine === 'espeak' && name) {
        // The text is sent right behind the load, not after it (issue 13, first sound): the worker synthesises it as soon
        // as the language's data is in, without a round trip through the page (whose main thread may be busy with the head).
        const loading = voices.loadEspeak(undefined, name);
        let engineTts: EspeakTts;
        try {
          engineTts = await tts();
        } catch (error) {
          return fail(espeakMissing(error));
        }
        const synthesizing = engineTts.synthesize(text, { language: name, rate: request.rate, pitch: request.pitch, voice: request.variant || undefined, signal: request.signal });
        const loadedCatalog = await loading;
        if (!loadedCatalog.ok) return loadedCatalog;
        return synthesizing;
      }
      return fail({
        code: 'voice.unknown',
        input: 'voice',
        message: `unknown voice "${voiceId}"`,
        expected: voices.choices.map((c) => c.id).join(', '),
      });
    },
    async pieceVoice() {
      const loadedCatalog = await voices.loadEspeak();
      if (!loadedCatalog.ok) return loadedCatalog;
      const engine = await tts();
      const espeakOptions = (o: PieceOptions = {}) => ({ language: o.language, rate: o.rate, pitch: o.pitch, voice: o.variant || undefined, clausePause: o.clausePause, signal: o.signal });
      return ok<PieceVoice>({
        phoneSet: 'ipa',
        name: 'eSpeak NG',
        synthesize: (text, o) => engine.synthesize(text, espeakOptions(o)),
        phonemize: (text, o) => engine.phonemize(text, { ...espeakOptions(o), clausePause: false }),
      });
    },
  };
  return voices;
}

