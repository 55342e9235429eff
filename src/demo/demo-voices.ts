// The demo page's voices: eSpeak NG, and Festival through the dev server's /festival proxy.
/// <reference types="vite/client" />
// The demo speaks from the start (issue 13, first sound): its eSpeak NG adapter (10 KB; the worker and the voice data
// stay files of their own) is in the page's script and made at once, so first-voice.ts can start its worker while the
// page's modules are still being evaluated.
import { createEspeakBrowser } from 'labbra-espeak';
import { createBrowserVoices } from '../tts/browser-voices.js';

/** The demo's eSpeak NG adapter (its worker is spawned by the first load). */
export const demoEspeak = createEspeakBrowser();

// A static build asks a Festival server only when told (?festival=URL).
const festivalParam = new URLSearchParams(location.search).get('festival');
export const demoVoices = createBrowserVoices({
  festivalUrl: festivalParam ?? (import.meta.env.MODE === 'development' ? '/festival' : null),
  createEspeak: async () => demoEspeak,
});
