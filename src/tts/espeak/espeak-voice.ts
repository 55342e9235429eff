// SPDX-License-Identifier: GPL-3.0-or-later — part of the labbra/espeak adapter, which links eSpeak NG (GPL-3.0).
// The page's eSpeak NG adapter (issue 3): spawns the worker on first use, so the page never freezes while it speaks.

import { fail, ok, type Result } from '../../core/result.js';
import { DEFAULT_LANGUAGE, normaliseLanguageCode, type EspeakCatalog, type EspeakLanguage } from './espeak-catalog.js';
import type { EspeakUtterance } from './espeak-engine.js';
import type { EspeakOptions } from './espeak-options.js';
import { workerStartName, type EspeakReply, type EspeakRequest, type EspeakWorkerStart } from './espeak-protocol.js';
import type { EspeakLoadOptions, EspeakProgress, EspeakProgressListener, EspeakTts } from './espeak-tts.js';
import type { PhonemizedWord } from '../../core/word-timing.js';

export interface EspeakBrowserOptions {
  /**
   * The URL of the voice data's catalog.json (`npm run pack:espeak -- --out DIR` writes it and the packs; serve the
   * folder as files, same origin or CORS). Default: the packs the bundler emitted with the worker.
   */
  dataUrl?: string;
  /**
   * Makes the worker; default `new Worker(new URL('./espeak-worker.js', import.meta.url), { type: 'module', name })`, the
   * name carrying the first load (`workerStartName(start)`) so that the worker starts without waiting for a message.
   */
  createWorker?: (start: EspeakWorkerStart) => Worker;
}

type Waiting = (reply: Extract<EspeakReply, { id: number }>) => void;

/** eSpeak NG in a Web Worker: `load(onProgress)`, `synthesize(text, options)`, `languages()`. */
export function createEspeakBrowser(options: EspeakBrowserOptions = {}): EspeakTts {
  let worker: Worker | undefined;
  /** One load per language (the first starts the worker; later ones mount that language's packs). */
  const loads = new Map<string, Promise<Result<EspeakCatalog>>>();
  let lastProgress: EspeakProgress | undefined;
  let nextId = 1;
  const waiting = new Map<number, Waiting>();
  const listeners = new Set<EspeakProgressListener>();

  const workerFailed = (message: string) =>
    fail({
      code: 'espeak.worker-failed',
      input: 'espeak-worker',
      message,
      expected: 'a page built by vite (the worker and espeak-ng.data are its assets) or options.createWorker',
    });

  const stopAll = (message: string): void => {
    const failed = workerFailed(message);
    for (const [id, resolve] of waiting) resolve({ type: 'loaded', id, result: failed });
    waiting.clear();
    worker?.terminate();
    worker = undefined;
    loads.clear();
  };

  const spawn = (request: EspeakRequest): Worker => {
    if (worker) return worker;
    const start: EspeakWorkerStart = { language: request.type === 'load' ? (request.language ?? DEFAULT_LANGUAGE) : (request.options.language ?? DEFAULT_LANGUAGE) };
    if (options.dataUrl !== undefined) start.dataUrl = options.dataUrl;
    const w = options.createWorker
      ? options.createWorker(start)
      : new Worker(new URL('./espeak-worker.js', import.meta.url), { type: 'module', name: workerStartName(start) });
    w.onmessage = (event: MessageEvent<EspeakReply>) => {
      const reply = event.data;
      if (reply.type === 'progress') {
        lastProgress = reply.progress;
        for (const listener of listeners) listener(reply.progress);
        return;
      }
      const resolve = waiting.get(reply.id);
      waiting.delete(reply.id);
      resolve?.(reply);
    };
    w.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      // A worker already given up (a later one is running) must not stop its successor.
      if (worker !== w) return;
      stopAll(`the eSpeak NG worker stopped: ${event.message || 'it could not be loaded'}`);
    };
    worker = w;
    return w;
  };

  const send = (request: EspeakRequest): Promise<Extract<EspeakReply, { id: number }>> =>
    new Promise((resolve) => {
      waiting.set(request.id, resolve);
      spawn(request).postMessage(request);
    });

  const load = (onProgress?: EspeakProgressListener, loadOptions: EspeakLoadOptions = {}): Promise<Result<EspeakCatalog>> => {
    const language = typeof loadOptions.language === 'string' ? normaliseLanguageCode(loadOptions.language) : DEFAULT_LANGUAGE;
    if (onProgress) {
      listeners.add(onProgress);
      if (lastProgress) onProgress(lastProgress);
    }
    let current = loads.get(language);
    if (!current) {
      if (!lastProgress || (lastProgress.phase !== 'ready' && loads.size === 0)) {
        const first: EspeakProgress = { phase: 'code', loaded: 0, total: 0, message: 'Loading eSpeak NG' };
        lastProgress = first;
        for (const listener of listeners) listener(first);
      }
      const started = send({ type: 'load', id: nextId++, dataUrl: options.dataUrl, language }).then(
        (reply): Result<EspeakCatalog> => (reply.type === 'loaded' ? reply.result : workerFailed('unexpected reply')),
      );
      current = started;
      loads.set(language, started);
      void started.then((r) => {
        if (!r.ok && loads.get(language) === started) loads.delete(language);
      });
    }
    return onProgress ? current.finally(() => listeners.delete(onProgress)) : current;
  };

  return {
    load,
    async synthesize(text: string, synthesizeOptions: EspeakOptions = {}): Promise<Result<EspeakUtterance>> {
      const { signal, ...rest } = synthesizeOptions;
      const aborted = () => fail({ code: 'espeak.aborted', input: 'options.signal', message: 'the synthesis was cancelled' });
      if (signal?.aborted) return aborted();
      // The synthesis is sent right behind the load, not after it: the worker then knows a text is waiting and skips
      // its warm-up (that first synthesis compiles eSpeak NG's code just as well).
      const loading = load(undefined, { language: rest.language });
      const replying = send({ type: 'synthesize', id: nextId++, text, options: rest });
      const loaded = await loading;
      if (!loaded.ok) return loaded;
      const reply = await replying;
      if (signal?.aborted) return aborted();
      // A 'loaded' reply here can only be the failure stopAll gave every waiting request.
      if (reply.type === 'loaded') return reply.result.ok ? workerFailed('unexpected reply') : reply.result;
      return reply.type === 'synthesized' ? reply.result : workerFailed('unexpected reply');
    },
    async phonemize(text: string, phonemizeOptions: EspeakOptions = {}): Promise<Result<PhonemizedWord[]>> {
      const { signal, ...rest } = phonemizeOptions;
      const aborted = () => fail({ code: 'espeak.aborted', input: 'options.signal', message: 'the phonemization was cancelled' });
      if (signal?.aborted) return aborted();
      const loaded = await load(undefined, { language: rest.language });
      if (!loaded.ok) return loaded;
      const reply = await send({ type: 'phonemize', id: nextId++, text, options: rest });
      if (signal?.aborted) return aborted();
      if (reply.type === 'phonemized') return reply.result;
      return reply.type === 'loaded' && !reply.result.ok ? reply.result : workerFailed('unexpected reply');
    },
    async languages(): Promise<Result<EspeakLanguage[]>> {
      const loaded = await load();
      return loaded.ok ? ok(loaded.value.languages) : loaded;
    },
    dispose(): void {
      stopAll('the eSpeak NG adapter was disposed');
      lastProgress = undefined;
    },
  };
}
