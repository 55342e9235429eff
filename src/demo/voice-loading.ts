// The demo's eSpeak NG loading (issue 13, first sound): the page language's voice data is fetched on arrival, alongside the head, and a progress bar shows only while something is fetched.
import type { Result } from '../core/result.js';
import type { BrowserVoices } from '../tts/browser-voices.js';
import type { EspeakCatalog } from '../tts/espeak/espeak-catalog.js';

/** The eSpeak NG language of a voice menu id (`espeak:it`), or null for another engine. */
export function espeakLanguageOf(voiceId: string): string | null {
  return voiceId.startsWith('espeak:') ? voiceId.slice('espeak:'.length) : null;
}

/**
 * Makes eSpeak NG ready to speak `voiceId`'s language: at once when it is, otherwise with the progress bar `progress`
 * (a <div> holding a <progress> and a <span>) shown while the code or the data load. Other engines: nothing to do.
 */
export async function readyVoice(voices: BrowserVoices, voiceId: string, progress: HTMLElement): Promise<Result<EspeakCatalog | null>> {
  const language = espeakLanguageOf(voiceId);
  if (language === null) return { ok: true, value: null, warnings: [] };
  const bar = progress.querySelector('progress');
  const label = progress.querySelector('span');
  const loaded = await voices.loadEspeak((p) => {
    if (p.phase === 'ready') return;
    progress.hidden = false;
    if (label) label.textContent = p.message + (p.fromCache ? ' — from the browser cache' : '');
    if (!bar) return;
    if (p.total > 0) bar.value = p.loaded / p.total;
    else bar.removeAttribute('value');
  }, language);
  progress.hidden = true;
  return loaded;
}

/** Starts loading the voice of the menu's choice in the background (the visitor has not clicked yet). Errors wait for Speak. */
export function preloadVoice(voices: BrowserVoices, voiceId: string, onLoaded: () => void): void {
  const language = espeakLanguageOf(voiceId);
  if (language === null) return;
  void voices.loadEspeak(undefined, language).then((r) => r.ok && onLoaded());
}

