// `npm run bench` part: growth with input size of the text-side steps that must stay linear (issue 15's long texts):
// wordsToTimeline (another TTS's word timings → phoneme timeline) and the sentence splitter. A ratio of times in one run
// (4× the input: linear 4, quadratic 16); moved here from the unit tests, where a timed ratio depended on the machine's load.
import type { PhonemizedWord, WordTiming } from '../src/core/word-timing.js';
import { wordsToTimeline } from '../src/core/words-to-timeline.js';
import { createSentenceSplitter } from '../src/tts/sentence-splitter.js';
import { loadavg } from 'node:os';

/** The phonemizer's reading of a text: one phone per letter, durations 0.01·k s (as the unit tests' reading). */
function readingOf(text: string): PhonemizedWord[] {
  const out: PhonemizedWord[] = [];
  for (const m of text.matchAll(/[\p{L}\p{N}']+/gu)) {
    const letters = [...m[0].replace(/'/g, '')];
    out.push({ text: m[0], textStart: m.index!, textEnd: m.index! + m[0].length, phones: letters.map((c, k) => ({ phone: c, duration: 0.01 * (k + 1) })) });
  }
  return out;
}

const median = (xs: number[]) => xs.slice().sort((a, b) => a - b)[xs.length >> 1];
const timed = (f: () => void, runs = 7) => median(Array.from({ length: runs }, () => { const t0 = performance.now(); f(); return performance.now() - t0; }));

function words(n: number) {
  const list: WordTiming[] = [];
  const parts: string[] = [];
  for (let i = 0; i < n; i++) {
    const w = ['ama', 'mia', 'pala', 'biro'][i % 4];
    parts.push(w);
    list.push({ word: w, start: i * 0.3, end: i * 0.3 + 0.25 });
  }
  const text = parts.join(' ');
  return { list, text, reading: readingOf(text) };
}

console.log(`# linearity: load average ${loadavg().map((x) => x.toFixed(1)).join(' ')}; 4× the input: linear 4, quadratic 16`);
{
  const small = words(2000), large = words(8000);
  const run = (w: ReturnType<typeof words>) => () => { if (!wordsToTimeline(w.list, w.reading, { text: w.text }).ok) throw new Error('wordsToTimeline failed'); };
  run(large)();
  const a = timed(run(small)), b = timed(run(large));
  console.log(`bench: wordsToTimeline 2 000 words median ${a.toFixed(2)} ms, 8 000 words ${b.toFixed(2)} ms: ×${(b / a).toFixed(1)}`);
}
{
  const sentence = 'La barca bianca parte piano per Palermo, e il dott. Rossi la guarda da lontano. ';
  const text = (n: number) => sentence.repeat(Math.ceil(n / sentence.length)).slice(0, n);
  const split = (t: string) => () => { const s = createSentenceSplitter(); s.push(t); s.flush(); };
  const small = text(50000), large = text(200000);
  split(large)();
  const a = timed(split(small)), b = timed(split(large));
  console.log(`bench: sentence splitter 50 000 characters in one push median ${a.toFixed(2)} ms, 200 000 ${b.toFixed(2)} ms: ×${(b / a).toFixed(1)}`);
}
