// Issue 14 part 1: word timings + a phonemizer's reading → a timeline (placement, pauses, disagreements as warnings), and the timing shapes other voices return.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { computeTracks } from '../src/core/compute-tracks.js';
import { validateTimeline } from '../src/core/timeline.js';
import type { PhonemizedWord, WordTiming } from '../src/core/word-timing.js';
import { wordsToTimeline } from '../src/core/words-to-timeline.js';
import { readWordTimings } from '../src/formats/word-timings.js';
import { IT_VCV_PACK } from '../src/lipdata/it-vcv.js';

/** A reading of `text` where each word's phones are its letters, each lasting `unit` × its position (1, 2, 3 …). */
function readingOf(text: string, unit = 0.01): PhonemizedWord[] {
  const out: PhonemizedWord[] = [];
  for (const m of text.matchAll(/[\p{L}\p{N}']+/gu)) {
    const letters = [...m[0].replace(/'/g, '')];
    out.push({ text: m[0], textStart: m.index!, textEnd: m.index! + m[0].length, phones: letters.map((c, k) => ({ phone: c, duration: unit * (k + 1) })) });
  }
  return out;
}

describe('wordsToTimeline', () => {
  it('places each word’s phones inside its span with the phonemizer’s relative durations', () => {
    const text = 'ama mia';
    const words: WordTiming[] = [
      { word: 'ama', start: 0.2, end: 0.8 },
      { word: 'mia', start: 0.8, end: 1.4 },
    ];
    const r = wordsToTimeline(words, readingOf(text), { text, duration: 1.6 });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.warnings).toEqual([]);
    const t = r.value.timeline;
    expect(t.map((s) => s.phone).join(' ')).toBe('_ a m a m i a _');
    // durations 1:2:3 over 0.6 s → 0.1, 0.2, 0.3
    expect(t[1].start).toBeCloseTo(0.2, 12);
    expect(t[1].end).toBeCloseTo(0.3, 12);
    expect(t[2].end).toBeCloseTo(0.5, 12);
    expect(t[3].end).toBeCloseTo(0.8, 12);
    expect(t[7]).toMatchObject({ phone: '_', start: 1.4, end: 1.6 });
    expect(r.value.words.map((w) => [w.word, w.textStart, w.textEnd])).toEqual([['ama', 0, 3], ['mia', 4, 7]]);
  });

  it('makes a pause of a gap of at least minPause and closes a shorter one', () => {
    const text = 'ama mia ma';
    const words = [
      { word: 'ama', start: 0, end: 0.3 },
      { word: 'mia', start: 0.33, end: 0.6 },
      { word: 'ma', start: 0.9, end: 1.1 },
    ];
    const r = wordsToTimeline(words, readingOf(text), { text, minPause: 0.05 });
    expect(r.ok && r.value.timeline.map((s) => s.phone).join(' ')).toBe('a m a m i a _ m a');
    if (!r.ok) return;
    expect(r.value.timeline[2].end).toBeCloseTo(0.33, 12); // the 30 ms gap closed by the last /a/ of "ama"
    expect(r.value.timeline[6]).toMatchObject({ phone: '_', start: 0.6, end: 0.9 });
  });

  it('one timed word read as two (or two timed read as one) is one span, no warning', () => {
    const text = "l'acqua va";
    const twoTimed = [
      { word: "l'", start: 0, end: 0.1 },
      { word: 'acqua', start: 0.1, end: 0.5 },
      { word: 'va', start: 0.5, end: 0.7 },
    ];
    const oneRead: PhonemizedWord[] = [
      { text: "l'acqua", textStart: 0, textEnd: 7, phones: [{ phone: 'l', duration: 1 }, { phone: 'a', duration: 1 }, { phone: 'k', duration: 1 }, { phone: 'w', duration: 1 }, { phone: 'a', duration: 1 }] },
      { text: 'va', textStart: 8, textEnd: 10, phones: [{ phone: 'v', duration: 1 }, { phone: 'a', duration: 1 }] },
    ];
    const r = wordsToTimeline(twoTimed, oneRead, { text });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.warnings).toEqual([]);
    expect(r.value.timeline.slice(0, 5).map((s) => Number((s.end - s.start).toFixed(6)))).toEqual([0.1, 0.1, 0.1, 0.1, 0.1]);
    expect(r.value.words).toHaveLength(3);
  });

  it('a timed word not in the text takes the unmatched reading between its neighbours, with a warning naming both', () => {
    const text = 'alle 42 in punto';
    const words = [
      { word: 'alle', start: 0, end: 0.3 },
      { word: 'quarantadue', start: 0.3, end: 1.0 },
      { word: 'in', start: 1.0, end: 1.1 },
      { word: 'punto', start: 1.1, end: 1.5 },
    ];
    const reading = readingOf(text);
    const r = wordsToTimeline(words, reading, { text, phonemizer: 'eSpeak NG' });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const messages = r.warnings.map((w) => w.message).join('\n');
    expect(messages).toMatch(/"quarantadue".*not in the text/);
    expect(messages).toMatch(/the timings say "quarantadue".*eSpeak NG read "42" \/4 2\//);
    const four = r.value.timeline.find((s) => s.phone === '4')!;
    expect(four.start).toBeCloseTo(0.3, 12);
  });

  it('a word read but not timed is spoken within its neighbour, with a warning naming it and the neighbour', () => {
    const text = 'ama bella mia';
    const words = [
      { word: 'ama', start: 0, end: 0.5 },
      { word: 'mia', start: 0.5, end: 1 },
    ];
    const r = wordsToTimeline(words, readingOf(text), { text });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.warnings.map((w) => w.message).join()).toMatch(/read "bella" \/b e l l a\/ where the timings have no word; its phones are spoken within "ama"/);
    const b = r.value.timeline.find((s) => s.phone === 'b')!;
    expect(b.start).toBeGreaterThan(0);
    expect(b.end).toBeLessThanOrEqual(0.5 + 1e-12);
  });

  it('offsets that point at other letters warn naming both words', () => {
    const text = 'ama mia';
    const words = [
      { word: 'ama', start: 0, end: 0.5, textStart: 0, textEnd: 3 },
      { word: 'tua', start: 0.5, end: 1, textStart: 4, textEnd: 7 },
    ];
    const r = wordsToTimeline(words, readingOf(text), { text });
    expect(r.ok && r.warnings.map((w) => w.code)).toEqual(['alignment.word-mismatch']);
    expect(r.ok && r.warnings[0].message).toMatch(/the timings say "tua".*read "mia"/);
  });

  it('a timed word the phonemizer gives no phones for rests the lips, with a warning', () => {
    const text = 'ama hmm mia';
    const reading = readingOf(text).filter((w) => w.text !== 'hmm');
    const r = wordsToTimeline(
      [
        { word: 'ama', start: 0, end: 0.3 },
        { word: 'hmm', start: 0.3, end: 0.6 },
        { word: 'mia', start: 0.6, end: 0.9 },
      ],
      reading,
      { text },
    );
    expect(r.ok && r.warnings.map((w) => w.code)).toEqual(['alignment.timed-not-read']);
    expect(r.ok && r.value.timeline.find((s) => s.phone === '_')).toMatchObject({ start: 0.3, end: 0.6 });
  });

  it('bad times are errors naming the word; overlaps are clipped with a warning', () => {
    const bad = wordsToTimeline([{ word: 'ama', start: Number.NaN, end: 1 }], readingOf('ama'), { text: 'ama' });
    expect(!bad.ok && bad.errors[0]).toMatchObject({ code: 'alignment.word-time', index: 0 });
    const overlap = wordsToTimeline([{ word: 'ama', start: 0, end: 0.5 }, { word: 'mia', start: 0.3, end: 0.8 }], readingOf('ama mia'), { text: 'ama mia' });
    expect(overlap.ok && overlap.warnings.map((w) => w.code)).toEqual(['alignment.word-overlap']);
    expect(wordsToTimeline([], [], { text: '' }).ok).toBe(false);
  });

  it('property: valid timeline, each word’s phones inside its span in the predicted ratios, and computeTracks takes it', () => {
    const vocabulary = ['ama', 'mia', 'pala', 'biro', 'tema', 'muro', 'vela', 'fumo'];
    fc.assert(
      fc.property(
        fc.array(fc.record({ w: fc.integer({ min: 0, max: vocabulary.length - 1 }), gap: fc.double({ min: 0, max: 0.4, noNaN: true }), dur: fc.double({ min: 0.05, max: 0.6, noNaN: true }) }), { minLength: 1, maxLength: 12 }),
        fc.double({ min: 0.005, max: 0.1, noNaN: true }),
        (spec, unit) => {
          const text = spec.map((s) => vocabulary[s.w]).join(' ');
          let t = 0;
          const words: WordTiming[] = spec.map((s) => {
            const start = t + s.gap;
            t = start + s.dur;
            return { word: vocabulary[s.w], start, end: t };
          });
          const reading = readingOf(text, unit);
          const r = wordsToTimeline(words, reading, { text, duration: t + 0.2 });
          if (!r.ok) return false;
          expect(r.warnings).toEqual([]);
          expect(validateTimeline(r.value.timeline).ok).toBe(true);
          const speech = r.value.timeline.filter((s) => s.phone !== '_');
          let k = 0;
          words.forEach((w, i) => {
            const phones = reading[i].phones;
            const total = phones.reduce((a, p) => a + p.duration, 0);
            const span = speech.slice(k, k + phones.length);
            k += phones.length;
            expect(span[0].start).toBeGreaterThanOrEqual(w.start - 1e-9);
            // a short gap after the word is closed by its last phone
            expect(span[span.length - 1].end).toBeLessThanOrEqual((words[i + 1]?.start ?? w.end) + 1e-9);
            for (let j = 0; j < phones.length - 1; j++) {
              expect((span[j].end - span[j].start) / (w.end - w.start)).toBeCloseTo(phones[j].duration / total, 9);
            }
          });
          return computeTracks(r.value.timeline, { pack: IT_VCV_PACK, fps: 60, phones: 'sampa', unknownPhones: 'warn' }).ok;
        },
      ),
      { seed: 1414, numRuns: 150 },
    );
  });
});

describe('readWordTimings', () => {
  const text = 'Ciao, bella!';
  it('ElevenLabs / Soniox character timings (seconds), also inside alignment or timestamps', () => {
    const chars = [...text];
    const alignment = { characters: chars, character_start_times_seconds: chars.map((_, i) => i / 10), character_end_times_seconds: chars.map((_, i) => (i + 1) / 10) };
    for (const value of [alignment, { audio_base64: '', alignment }, { audio: '', timestamps: alignment }]) {
      const r = readWordTimings(value);
      expect(r.ok).toBe(true);
      if (!r.ok) continue;
      expect(r.value.text).toBe(text);
      // words timed from their first to their last letter; punctuation carries no sound
      expect(r.value.words).toEqual([
        { word: 'Ciao,', start: 0, end: 0.4, textStart: 0, textEnd: 5 },
        { word: 'bella!', start: 0.6, end: 1.1, textStart: 6, textEnd: 12 },
      ]);
    }
  });
  it('ElevenLabs WebSocket character timings (ms starts and durations)', () => {
    const r = readWordTimings({ chars: ['h', 'i', ' ', 'y', 'o'], charStartTimesMs: [0, 100, 200, 250, 300], charDurationsMs: [100, 100, 50, 50, 120] });
    expect(r.ok && r.value.words).toEqual([
      { word: 'hi', start: 0, end: 0.2, textStart: 0, textEnd: 2 },
      { word: 'yo', start: 0.25, end: 0.42, textStart: 3, textEnd: 5 },
    ]);
  });
  it('Inworld character and word alignment, Cartesia word_timestamps', () => {
    const inworld = readWordTimings({ timestampInfo: { characterAlignment: { characters: ['a', 'b'], characterStartTimeSeconds: [0, 0.1], characterEndTimeSeconds: [0.1, 0.2] } } });
    expect(inworld.ok && inworld.value).toMatchObject({ format: 'inworld-characters', text: 'ab', words: [{ word: 'ab', start: 0, end: 0.2 }] });
    const words = readWordTimings({ timestampInfo: { wordAlignment: { words: ['Hello,', 'world!'], wordStartTimeSeconds: [0, 0.51], wordEndTimeSeconds: [0.51, 1.04] } } });
    expect(words.ok && words.value).toMatchObject({ format: 'inworld-words', text: 'Hello, world!', words: [{ word: 'Hello,', start: 0, end: 0.51 }, { word: 'world!' }] });
    const cartesia = readWordTimings({ type: 'timestamps', word_timestamps: { words: ['Hello', 'world'], start: [0, 0.5], end: [0.4, 0.9] } });
    expect(cartesia.ok && cartesia.value).toMatchObject({ format: 'parallel-words', words: [{ word: 'Hello', start: 0, end: 0.4 }, { word: 'world', start: 0.5, end: 0.9 }] });
  });
  it('word lists in seconds and in milliseconds', () => {
    const s = readWordTimings([{ word: 'ciao', start: 0.1, end: 0.4 }, { text: 'bella', start: 0.5, end: 0.9 }]);
    expect(s.ok && s.value).toMatchObject({ format: 'words', text: 'ciao bella', words: [{ word: 'ciao', start: 0.1 }, { word: 'bella', end: 0.9 }] });
    const ms = readWordTimings([{ word: 'ciao', start_ms: 100, end_ms: 400 }]);
    expect(ms.ok && ms.value.words[0]).toEqual({ word: 'ciao', start: 0.1, end: 0.4 });
    const unit = readWordTimings([{ word: 'ciao', start: 100, end: 400 }], { unit: 'ms' });
    expect(unit.ok && unit.value.words[0].end).toBe(0.4);
    const looks = readWordTimings([{ word: 'ciao', start: 1000, end: 1400 }]);
    expect(looks.ok && looks.warnings[0].code).toBe('alignment.unit');
  });
  it('Azure word boundaries: ticks of 100 ns, text offsets checked against the text', () => {
    const events = [
      { audioOffset: 500000, duration: 3000000, text: 'Ciao', textOffset: 0, wordLength: 4, boundaryType: 'WordBoundary' },
      { audioOffset: 3600000, duration: 1000000, text: ',', textOffset: 4, wordLength: 1, boundaryType: 'PunctuationBoundary' },
      { audioOffset: 4000000, duration: 4000000, text: 'bella', textOffset: 6, wordLength: 5, boundaryType: 'WordBoundary' },
    ];
    const r = readWordTimings(events, { text });
    expect(r.ok && r.value.words).toEqual([
      { word: 'Ciao', start: 0.05, end: 0.35, textStart: 0, textEnd: 4 },
      { word: 'bella', start: 0.4, end: 0.8, textStart: 6, textEnd: 11 },
    ]);
    const ssml = readWordTimings(events, { text: 'xx ' + text });
    expect(ssml.ok && ssml.warnings[0].code).toBe('alignment.offsets');
    expect(ssml.ok && ssml.value.words[0].textStart).toBeUndefined();
  });
  it('bad input: an error value naming the field and what is accepted, never a throw', () => {
    for (const value of [null, 3, 'x', {}, [], [1, 2], { characters: ['a'], character_start_times_seconds: [0, 1], character_end_times_seconds: [1] }, [{ word: 'a', start: 'x', end: 1 }], { phonemes: [] }, [{ phone: 'a', start: 0, end: 1 }], { chars: ['a'], charStartTimesMs: [-1], charDurationsMs: [1] }]) {
      const r = readWordTimings(value);
      expect(r.ok, JSON.stringify(value)).toBe(false);
      if (!r.ok) expect(r.errors[0].input).toMatch(/^alignment/);
    }
    const lengths = readWordTimings({ characters: ['a'], character_start_times_seconds: [0, 1], character_end_times_seconds: [1] });
    expect(!lengths.ok && lengths.errors[0]).toMatchObject({ code: 'alignment.length', input: 'alignment.character_start_times_seconds' });
  });
});
