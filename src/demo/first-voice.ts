// Issue 13, first sound: the first thing the demo's script does is start eSpeak NG's worker with the voice data of the
// language the page opens with, so that it loads alongside three.js and the head (off the main thread), not after them.
// Imported first by main.ts: it runs before the other modules of the page are evaluated.
import { ESPEAK_STARTER } from '../tts/browser-voices.js';
import { demoEspeak } from './demo-voices.js';
import { detectLanguage } from './detect-language.js';

/**
 * The eSpeak NG language the page starts with: the language of the text it opens with (a ?text= link, else the text
 * box) when the voice follows the text and that language is in the menu before eSpeak NG has loaded; else Italian.
 * main.ts's followTextLanguage makes the same choice once the page is set up (and loads another language if it differs).
 */
export function firstLanguage(text: string, followsText: boolean): string {
  const found = followsText ? detectLanguage(text) : null;
  return found && ESPEAK_STARTER.some((c) => c.language === found.language) ? found.language : 'it';
}

const box = document.getElementById('text') as HTMLTextAreaElement | null;
const auto = document.getElementById('voice-auto') as HTMLInputElement | null;
const linked = new URLSearchParams(location.search).get('text');
// Synchronously, so the worker is spawned now: a promise's continuation would run only after every module of the page.
void demoEspeak.load(undefined, { language: firstLanguage(linked ?? box?.value ?? '', auto?.checked ?? true) });
