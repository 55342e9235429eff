// Issue 14 / 15.10: the splitter of streamed text into pieces to synthesise (sentences, clauses of long sentences), chunking-invariant and linear.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSentenceSplitter, type TextPiece } from '../src/tts/sentence-splitter.js';

const all = (chunks: string[], options = {}): TextPiece[] => {
  const s = createSentenceSplitter(options);
  return [...chunks.flatMap((c) => s.push(c)), ...s.flush()];
};

describe('sentence splitter', () => {
  it('cuts at sentence ends followed by space, keeps abbreviations, decimals and initials together', () => {
    const text = 'Il dott. Rossi è qui. Costa 3.50 euro! Davvero? Sì… J. R. R. Tolkien scrisse, e.g. questo. Fine';
    expect(all([text]).map((p) => p.text)).toEqual(['Il dott. Rossi è qui.', 'Costa 3.50 euro!', 'Davvero?', 'Sì…', 'J. R. R. Tolkien scrisse, e.g. questo.', 'Fine']);
  });

  it('a sentence is complete as soon as its end arrives (no waiting for the next chunk), unless it may go on', () => {
    const s = createSentenceSplitter();
    expect(s.push('Ciao, come')).toEqual([]);
    expect(s.push(' stai?').map((p) => p.text)).toEqual(['Ciao, come stai?']);
    expect(s.push(' Io bene.').map((p) => p.text)).toEqual(['Io bene.']);
    expect(s.push(' Costa 3.')).toEqual([]); // 3.14? wait
    expect(s.push('14 euro. Il dott.')).toMatchObject([{ text: 'Costa 3.14 euro.' }]);
    expect(s.push(' Rossi')).toEqual([]);
    expect(s.flush().map((p) => p.text)).toEqual(['Il dott. Rossi']);
  });

  it('long sentences are cut at clauses, and text without punctuation at its last space before maxChars', () => {
    const clause = 'Questa è una frase piuttosto lunga che continua a lungo, e poi ancora e ancora, e infine finisce qui.';
    expect(all([clause], { clauseChars: 40 }).map((p) => p.text)).toEqual(['Questa è una frase piuttosto lunga che continua a lungo,', 'e poi ancora e ancora, e infine finisce qui.']);
    const run = Array.from({ length: 60 }, (_, i) => `parola${i}`).join(' ');
    const pieces = all([run], { maxChars: 100 });
    expect(pieces.length).toBeGreaterThan(4);
    for (const p of pieces) expect(p.text.length).toBeLessThanOrEqual(100);
    expect(pieces.map((p) => p.text).join(' ')).toBe(run);
  });

  it('pieces can be pulled one at a time (work in proportion to the piece); a long soundless run does not stall what follows', () => {
    const s = createSentenceSplitter({ maxChars: 50 });
    s.append('Uno. Due. Tre');
    expect(s.pending).toBe('Uno. Due. Tre');
    expect(s.next()).toMatchObject({ text: 'Uno.' });
    expect(s.pending).toBe(' Due. Tre');
    expect(s.next()).toMatchObject({ text: 'Due.' });
    expect(s.next()).toBeNull();
    s.finish();
    expect(s.next()).toMatchObject({ text: 'Tre' });
    expect(s.next()).toBeNull();
    const t = createSentenceSplitter({ maxChars: 50 });
    expect(t.push('!'.repeat(120) + ' Ciao bella. ').map((p) => p.text)).toEqual(['Ciao bella.']);
  });

  it('a blank line ends a piece; punctuation without sound joins the next piece', () => {
    expect(all(['Titolo\n\nUna frase. ', '— ', 'E un’altra.']).map((p) => p.text)).toEqual(['Titolo', 'Una frase.', '— E un’altra.']);
  });

  it('property: the pieces cover the text in order (offsets into everything written), nothing with a letter is lost, any chunking gives the same pieces (up to the soundless marks at their edges)', () => {
    const word = fc.constantFrom('Mamma', 'guarda', 'la', 'barca', 'è', 'dott.', '3.14', 'già', 'Palermo', 'e.g.', 'ciao', 'J.', '42', 'perché', '«sì»', 'l’acqua');
    const end = fc.constantFrom(' ', ' ', ' ', ', ', '. ', '! ', '? ', '… ', ': ', '\n\n', '." ', '; ');
    fc.assert(
      fc.property(fc.array(fc.tuple(word, end), { minLength: 1, maxLength: 60 }), fc.array(fc.integer({ min: 1, max: 12 }), { minLength: 1, maxLength: 30 }), (parts, sizes) => {
        const text = parts.map(([w, e]) => w + e).join('');
        const whole = all([text], { clauseChars: 30 });
        const chunks: string[] = [];
        for (let at = 0, k = 0; at < text.length; k++) {
          const n = sizes[k % sizes.length];
          chunks.push(text.slice(at, at + n));
          at += n;
        }
        // A sentence end is taken when it arrives, so a closing quote in the next chunk starts the next piece.
        const core = (pieces: TextPiece[]) => pieces.map((p) => p.text.replace(/^[^\p{L}\p{N}]+|[^\p{L}\p{N}]+$/gu, ''));
        expect(core(all(chunks, { clauseChars: 30 }))).toEqual(core(whole));
        let covered = 0;
        for (const p of whole) {
          expect(text.slice(p.start, p.end)).toBe(p.text);
          expect(p.start).toBeGreaterThanOrEqual(covered);
          expect(/[\p{L}\p{N}]/u.test(text.slice(covered, p.start))).toBe(false);
          covered = p.end;
        }
        expect(/[\p{L}\p{N}]/u.test(text.slice(covered))).toBe(false);
        return true;
      }),
      { seed: 2024, numRuns: 300 },
    );
  });
});
