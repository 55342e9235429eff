// Live plot of the six labial parameters (paper Figs 4b–6) on a canvas: curves, phoneme boundaries and labels, a moving playhead.
import { LABIAL_PRPS, type PrpName } from '../core/prp.js';
import type { TimedPhone } from '../core/phoneme.js';
import type { Tracks } from '../core/tracks.js';
import { niceStep, PRP_TITLES } from '../formats/svg-plot.js';
import { phonemeLabels } from './phoneme-labels.js';

const MARGIN = { left: 56, right: 12, top: 34, bottom: 26 };
const GAP = 8;

export interface PrpPlot {
  /**
   * Draws the tracks (and, faintly, a reference to compare with, e.g. every model switch on). With the timeline the
   * tracks came from, a diphthong the core split into vowels is labelled once (its parts marked by a short tick).
   */
  setTracks(tracks: Tracks | null, reference?: Tracks | null, timeline?: readonly TimedPhone[]): void;
  /** Moves the playhead to `time` s (negative hides it). Allocates nothing. */
  setPlayhead(time: number): void;
  /** The phoneme labels drawn, in order (one per timeline segment; for tests and screen readers). */
  readonly labels: readonly string[];
  /** Re-lays out after a size change. */
  resize(): void;
}

/**
 * The curves are drawn once per utterance; the playhead is a thin element over the canvas moved by a
 * CSS transform (strings precomputed per pixel column), so a frame neither redraws nor allocates.
 */
export function createPrpPlot(canvas: HTMLCanvasElement): PrpPlot {
  const lctx = canvas.getContext('2d')!;
  const host = canvas.parentElement!;
  if (getComputedStyle(host).position === 'static') host.style.position = 'relative';
  const head = document.createElement('div');
  head.className = 'playhead';
  head.style.cssText = 'position:absolute;left:0;top:0;width:2px;background:#e03131;pointer-events:none;display:none;will-change:transform';
  host.append(head);
  let columns: string[] = [];
  let column = -1;
  let tracks: Tracks | null = null;
  let reference: Tracks | null = null;
  let timeline: readonly TimedPhone[] | undefined;
  let labels: string[] = [];
  let playhead = -1;
  let end = 1;
  let dpr = 1;
  let width = 0;
  let height = 0;

  const xOf = (t: number): number => MARGIN.left + (t / end) * (width - MARGIN.left - MARGIN.right);

  const range = (name: PrpName): [number, number] => {
    let lo = 0;
    let hi = 0;
    for (const tr of [tracks, reference]) {
      const v = tr?.prp[name];
      if (!v) continue;
      for (let i = 0; i < v.length; i++) {
        if (v[i] < lo) lo = v[i];
        if (v[i] > hi) hi = v[i];
      }
    }
    if (hi - lo < 0.5) {
      lo -= 0.25;
      hi += 0.25;
    }
    const pad = (hi - lo) * 0.08;
    return [lo - pad, hi + pad];
  };

  const curve = (c: CanvasRenderingContext2D, values: Float32Array, fps: number, y: (v: number) => number): void => {
    c.beginPath();
    for (let i = 0; i < values.length; i++) {
      const px = xOf(i / fps);
      if (i === 0) c.moveTo(px, y(values[i]));
      else c.lineTo(px, y(values[i]));
    }
    c.stroke();
  };

  const drawLayer = (): void => {
    lctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    lctx.fillStyle = '#fff';
    lctx.fillRect(0, 0, width, height);
    lctx.font = '11px system-ui, sans-serif';
    labels = [];
    if (!tracks) {
      lctx.fillStyle = '#666';
      lctx.fillText('Speak, or load real speech, to see the labial parameters.', MARGIN.left, MARGIN.top);
      return;
    }
    const t = tracks;
    end = Math.max(t.duration, (t.frameCount - 1) / t.fps, 1e-3);
    const panel = (height - MARGIN.top - MARGIN.bottom - GAP * (LABIAL_PRPS.length - 1)) / LABIAL_PRPS.length;
    const bottom = MARGIN.top + LABIAL_PRPS.length * panel + GAP * (LABIAL_PRPS.length - 1);

    // Phoneme boundaries and labels (two rows where phonemes are narrow).
    lctx.strokeStyle = '#9aa';
    lctx.setLineDash([3, 2]);
    lctx.lineWidth = 0.8;
    lctx.textAlign = 'center';
    phonemeLabels(t.phonemes, timeline).forEach((p, i) => {
      for (const b of [p.start, p.end]) {
        lctx.beginPath();
        lctx.moveTo(xOf(b), MARGIN.top - 4);
        lctx.lineTo(xOf(b), bottom);
        lctx.stroke();
      }
      const { name, pause } = p;
      labels.push(name);
      const narrow = xOf(p.end) - xOf(p.start) < 7 * Math.max(1, name.length) + 4;
      const row = narrow && i % 2 === 1 ? 1 : 0;
      lctx.fillStyle = pause ? '#888' : '#000';
      lctx.font = `${pause ? 'italic ' : ''}11px system-ui, sans-serif`;
      lctx.fillText(name, xOf((p.start + p.end) / 2), MARGIN.top - 8 - row * 12);
      // Where a split diphthong's vowels meet: a short tick under the label, not a phoneme boundary.
      for (const b of p.inner) {
        lctx.beginPath();
        lctx.moveTo(xOf(b), MARGIN.top - 4);
        lctx.lineTo(xOf(b), MARGIN.top + 4);
        lctx.stroke();
      }
    });
    lctx.setLineDash([]);

    LABIAL_PRPS.forEach((name, k) => {
      const y0 = MARGIN.top + k * (panel + GAP);
      const [lo, hi] = range(name);
      const y = (v: number): number => y0 + panel - ((v - lo) / (hi - lo)) * panel;
      lctx.strokeStyle = '#444';
      lctx.lineWidth = 0.8;
      lctx.strokeRect(MARGIN.left, y0, width - MARGIN.left - MARGIN.right, panel);
      lctx.strokeStyle = '#ccc';
      lctx.beginPath();
      lctx.moveTo(MARGIN.left, y(0));
      lctx.lineTo(width - MARGIN.right, y(0));
      lctx.stroke();
      const step = niceStep(hi - lo, 2);
      lctx.fillStyle = '#444';
      lctx.textAlign = 'right';
      lctx.font = '10px system-ui, sans-serif';
      for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) {
        lctx.fillText((Math.abs(v) < 1e-9 ? 0 : v).toFixed(step < 1 ? 1 : 0), MARGIN.left - 4, y(v) + 3);
      }
      lctx.textAlign = 'left';
      lctx.font = 'bold 11px system-ui, sans-serif';
      lctx.fillStyle = '#000';
      lctx.fillText(`${name}`, MARGIN.left + 4, y0 + 12);
      lctx.font = '11px system-ui, sans-serif';
      lctx.fillStyle = '#555';
      lctx.fillText(`${PRP_TITLES[name]} (mm)`, MARGIN.left + 36, y0 + 12);
      if (reference) {
        lctx.strokeStyle = '#aaa';
        lctx.setLineDash([4, 3]);
        lctx.lineWidth = 1.2;
        curve(lctx, reference.prp[name], reference.fps, y);
        lctx.setLineDash([]);
      }
      lctx.strokeStyle = '#1f5fbf';
      lctx.lineWidth = 1.6;
      curve(lctx, t.prp[name], t.fps, y);
      const target = t.targets?.[name];
      if (target) {
        lctx.fillStyle = '#d9480f';
        for (let i = 0; i < target.times.length; i++) {
          if (target.times[i] < 0 || target.times[i] > end) continue;
          lctx.beginPath();
          lctx.arc(xOf(target.times[i]), y(target.values[i]), 2.2, 0, Math.PI * 2);
          lctx.fill();
        }
      }
    });

    // Time axis.
    lctx.fillStyle = '#444';
    lctx.textAlign = 'center';
    lctx.font = '10px system-ui, sans-serif';
    const tStep = niceStep(end, Math.max(2, Math.round(width / 90)));
    for (let s = 0; s <= end + 1e-9; s += tStep) lctx.fillText(s.toFixed(tStep < 1 ? 1 : 0), xOf(s), bottom + 12);
    lctx.fillText('time (s)', (MARGIN.left + width - MARGIN.right) / 2, bottom + 23);
    if (reference) {
      lctx.textAlign = 'right';
      lctx.fillStyle = '#777';
      lctx.fillText('dashed grey: every model switch on', width - MARGIN.right, bottom + 23);
    }
  };

  /** One transform string per pixel column of the plot, made when the layout changes. */
  const layoutPlayhead = (): void => {
    columns = [];
    for (let px = 0; px <= width; px++) columns.push(`translate(${canvas.offsetLeft + px - 1}px, ${canvas.offsetTop + MARGIN.top - 4}px)`);
    head.style.height = `${Math.max(0, height - MARGIN.top - MARGIN.bottom + 4)}px`;
    column = -1;
  };

  const draw = (): void => {
    if (!tracks || playhead < 0) {
      head.style.display = 'none';
      column = -1;
      return;
    }
    const px = Math.max(0, Math.min(columns.length - 1, Math.round(xOf(Math.min(playhead, end)))));
    if (px === column) return;
    if (column < 0) head.style.display = 'block';
    column = px;
    head.style.transform = columns[px];
  };

  const plot: PrpPlot = {
    get labels() {
      return labels;
    },
    resize() {
      dpr = window.devicePixelRatio || 1;
      width = Math.max(200, canvas.clientWidth);
      height = Math.max(200, canvas.clientHeight);
      canvas.width = Math.round(width * dpr);
      canvas.height = Math.round(height * dpr);
      drawLayer();
      layoutPlayhead();
      draw();
    },
    setTracks(next, ref = null, segments) {
      tracks = next;
      reference = ref;
      timeline = segments;
      playhead = -1;
      drawLayer();
      layoutPlayhead();
      draw();
      canvas.dataset.phonemes = labels.join(' ');
      canvas.setAttribute('aria-label', tracks ? `Labial parameters over time for the phonemes ${labels.join(' ')}` : 'Labial parameters (empty)');
    },
    setPlayhead(time) {
      if (time === playhead) return;
      playhead = time;
      draw();
    },
  };
  plot.resize();
  return plot;
}
