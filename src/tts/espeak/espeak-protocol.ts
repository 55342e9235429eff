// SPDX-License-Identifier: GPL-3.0-or-later — part of the labbra/espeak adapter, which links eSpeak NG (GPL-3.0).
// The messages between the page's eSpeak NG adapter and its Web Worker.

import type { Result } from '../../core/result.js';
import type { EspeakCatalog } from './espeak-catalog.js';
import type { EspeakUtterance } from './espeak-engine.js';
import type { EspeakOptions } from './espeak-options.js';
import type { EspeakProgress } from './espeak-tts.js';
import type { PhonemizedWord } from '../../core/word-timing.js';

/** Page → worker. `id` pairs each request with its answer. `load` starts eSpeak NG (once) and mounts `language`'s voice data. */
export type EspeakRequest =
  | { type: 'load'; id: number; dataUrl?: string; language?: string }
  | { type: 'synthesize'; id: number; text: string; options: Omit<EspeakOptions, 'signal'> }
  | { type: 'phonemize'; id: number; text: string; options: Omit<EspeakOptions, 'signal'> };

/** Worker → page: progress while loading, then one answer per request (PCM buffers are transferred). */
export type EspeakReply =
  | { type: 'progress'; progress: EspeakProgress }
  | { type: 'loaded'; id: number; result: Result<EspeakCatalog> }
  | { type: 'synthesized'; id: number; result: Result<EspeakUtterance> }
  | { type: 'phonemized'; id: number; result: Result<PhonemizedWord[]> };

/** What a worker's name starts with when it carries its start (see `workerStartName`). */
const START_PREFIX = 'labbra-espeak ';

/** What the worker starts with before any message: the language to make ready and where the voice data is. */
export interface EspeakWorkerStart {
  language: string;
  dataUrl?: string;
}

/**
 * The worker's name (WorkerOptions.name, the worker's `self.name`) carrying its start (issue 13, first sound): the worker
 * begins loading eSpeak NG and the language's data as soon as its script runs. A message posted to a worker that has not
 * started yet waits for the page's main thread, which may be busy for a second building the head.
 */
export function workerStartName(start: EspeakWorkerStart): string {
  return START_PREFIX + JSON.stringify(start);
}

/** The start a worker's name carries, or null (another name, or none). */
export function readWorkerStart(name: unknown): EspeakWorkerStart | null {
  if (typeof name !== 'string' || !name.startsWith(START_PREFIX)) return null;
  try {
    const start = JSON.parse(name.slice(START_PREFIX.length)) as Partial<EspeakWorkerStart> | null;
    if (!start || typeof start.language !== 'string') return null;
    return typeof start.dataUrl === 'string' ? { language: start.language, dataUrl: start.dataUrl } : { language: start.language };
  } catch {
    return null;
  }
}
