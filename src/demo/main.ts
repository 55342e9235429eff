// The demo page (issue 3): type a sentence, hear it, watch the lips; live PRP plots, model switches, real speech, exports.
/// <reference types="vite/client" />
// First: eSpeak NG's worker starts loading the page's language before the rest of the page is evaluated (issue 13, first sound).
import './first-voice.js';
import headUrl from '../../models/head.glb?url';
import type { ComputeOptions } from '../core/compute-tracks.js';
import type { Timeline } from '../core/phoneme.js';
import { formatIssue, type LabbraIssue } from '../core/result.js';
import type { Tracks } from '../core/tracks.js';
import { createPlayer } from '../playback/player.js';
import { pcmToAudioBuffer, decodeAudio, tracksForAudio } from '../playback/speech-item.js';
import type { FapTarget } from '../playback/render-loop.js';
import type { SpeakerEvent } from '../playback/speaker.js';
import { demoVoices } from './demo-voices.js';
import { download, exportText, type ExportFormat } from './downloads.js';
import type { FaceView } from '../widget/face-view.js';
import type { FaceSource } from '../widget/load-face.js';
import { mouthRect } from './mouth-rect.js';
import { createPrpPlot } from './prp-plot.js';
import { readRealSpeech } from './real-speech.js';
import { readFapPlayback } from './fap-player.js';
import { preloadVoice, readyVoice } from './voice-loading.js';
import { followTextLanguage } from './voice-from-text.js';
import { fillVariants } from './variant-menu.js';
import type { SpeechItem } from '../playback/speaker.js';
import { IT_VCV_PACK } from '../lipdata/it-vcv.js';
import { followPieces, isLongText, speakStreamed, type StreamedSpeech } from './streamed-speech.js';
import { createAgentMode } from './agent-mode.js';

const el = <T extends HTMLElement>(id: string): T => {
  const e = document.getElementById(id);
  if (!e) throw new Error(`demo page: #${id} is missing from index.html`);
  return e as T;
};

const text = el<HTMLTextAreaElement>('text');
const voiceSelect = el<HTMLSelectElement>('voice');
const variantSelect = el<HTMLSelectElement>('variant');
const rate = el<HTMLInputElement>('rate');
const pitch = el<HTMLInputElement>('pitch');
const queueBox = el<HTMLInputElement>('queue');
const status = el<HTMLParagraphElement>('status');
const errorList = el<HTMLUListElement>('errors');
const progress = el<HTMLDivElement>('progress');
const enableSound = el<HTMLButtonElement>('enable-sound');
const switches = { coarticulation: el<HTMLInputElement>('coarticulation'), correlation: el<HTMLInputElement>('correlation'), reduction: el<HTMLInputElement>('reduction') };
const exportButtons = { json: el<HTMLButtonElement>('export-json'), csv: el<HTMLButtonElement>('export-csv'), fap: el<HTMLButtonElement>('export-fap') };

/** What was said last: its audio and timeline, so the model switches and Replay need no new synthesis. */
interface Speech {
  audio: AudioBuffer;
  timeline: Timeline;
  phoneSet: string;
  name: string;
}

let face: FaceView | null = null;
const faceTarget: FapTarget = { applyFaps: (frame, moment) => face?.applyFaps(frame, moment) };
// speakAudio and streams compute with the model switches as they are; eSpeak NG is their voice (loaded on first use).
const player = createPlayer({ face: faceTarget, compute: () => modelOptions(), voice: () => voices.pieceVoice(), language: 'it' });
const plot = createPrpPlot(el<HTMLCanvasElement>('plot'));
// The Festival voice server is reached through the dev server's /festival proxy; a static build asks only when told (?festival=URL).
const voices = demoVoices;
let last: Speech | null = null;
/** The last MPEG-4 .fap file played (Replay plays it again; the model switches do not apply to it). */
let lastFap: SpeechItem<AudioBuffer> | null = null;
let currentTracks: Tracks | null = null;
/** A long text being spoken sentence by sentence (issue 15.10), or null. */
let streamed: StreamedSpeech | null = null;
let currentId = -1;
let synthesis: AbortController | null = null;
/** What the last synthesis was asked for (the test hook shows it). */
let lastSpoken: { voiceId: string; variant: string; text: string } | null = null;
const events: Array<{ type: string; id: number; at: number; reason?: string; phone?: string; contextTime?: number }> = [];

// ── messages ──────────────────────────────────────────────────────────────
function showErrors(issues: readonly LabbraIssue[], warnings: readonly LabbraIssue[] = []): void {
  errorList.replaceChildren(
    ...issues.map((i) => Object.assign(document.createElement('li'), { textContent: formatIssue(i) })),
    ...warnings.map((i) => Object.assign(document.createElement('li'), { textContent: `warning: ${formatIssue(i)}`, className: 'warning' })),
  );
}
const say = (message: string): void => void (status.textContent = message);

// ── the face: the MPEG-4 head, or an avatar file from disk (ARKit / Oculus morph targets, or a VRM) ──
// three.js, the head and the avatar code load as their own chunks, so this script runs (and a Speak, or ?speak=1,
// starts the voice) without waiting for them (issue 13, first sound).
const faceModules = () => Promise.all([import('../widget/face-view.js'), import('../widget/load-face.js')]);
const faceInfo = el<HTMLParagraphElement>('face-info');
const faceError = el<HTMLParagraphElement>('face-error');
/** One line on what the face is: the head, or an avatar's conventions, method and eyes. */
function describeFace(view: FaceView, name: string): string {
  const a = view.avatar;
  if (!a) return 'Labbra’s MPEG-4 head (FAPs to morph targets).';
  const r = a.report;
  const eyes = r.eyes.blink.length || r.eyes.look.length ? `eyes: ${r.eyes.blink.length ? 'blink' : 'no blink'}, ${r.eyes.look.length ? 'gaze' : 'no gaze'}` : 'eyes: not driven';
  const warn = r.warnings.length ? ` — ${r.warnings.map(formatIssue).join('; ')}` : '';
  return `${name}: ${r.mouth} mouth, ${r.controls.length} shapes ${r.method === 'measured' ? 'measured on its lips' : 'from the fixed table'}; ${eyes}${warn}`;
}
async function showFace(source: FaceSource, name: string): Promise<boolean> {
  const fail = (issues: readonly LabbraIssue[]): false => {
    faceError.hidden = false;
    faceError.textContent = issues.map(formatIssue).join('\n');
    return false;
  };
  const [{ createFaceView }, { loadFace }] = await faceModules();
  // a file from disk may be a VRM: three-vrm's loader (labbra/avatar/vrm) comes with the first one
  if (typeof source !== 'string') await import('../avatar/vrm.js');
  // a file that does not load leaves the face shown as it is
  const loaded = await loadFace(source);
  if (!loaded.ok) return fail(loaded.errors);
  // one renderer on the canvas at a time: the old view goes before the new one starts
  face?.dispose();
  face = null;
  const r = await createFaceView(el<HTMLCanvasElement>('face'), loaded.value);
  if (!r.ok) return fail(r.errors);
  faceError.hidden = true;
  face = r.value;
  faceInfo.textContent = describeFace(face, name);
  return true;
}
/** When the first face was shown and had drawn a frame, and when the first synthesis was ready (the test hook shows them; issue 13, first sound). */
const firstSound = { synthesized: -1, faceShown: -1, played: -1 };
/** A frame drawn by the render loop (the face, once it is there, is drawn in it). */
const nextFrame = (): Promise<void> => new Promise((done) => { const off = player.loop.onFrame(() => { off(); done(); }); });
/**
 * Settles once the head is shown and has drawn a frame (true), or could not be shown (false: the page speaks without it).
 * Speech waits for it: no sound is heard before the face can move with it (issue 13, first sound).
 */
const faceSettled: Promise<boolean> = showFace(headUrl, 'models/head.glb').then(async (shown) => {
  if (shown) {
    await nextFrame();
    firstSound.faceShown = performance.now();
  }
  return shown;
}, () => false);
window.addEventListener('resize', () => face?.resize());
el<HTMLInputElement>('face-file').addEventListener('change', async (e) => {
  const file = (e.target as HTMLInputElement).files?.[0];
  if (file) await showFace({ name: file.name, bytes: await file.arrayBuffer() }, file.name);
});
el('face-default').addEventListener('click', () => void showFace(headUrl, 'models/head.glb'));
el('close-up').addEventListener('click', () => face?.closeUp());
el('whole-face').addEventListener('click', () => face?.wholeFace());
window.addEventListener('resize', () => plot.resize());

// ── voices ────────────────────────────────────────────────────────────────
function fillVoices(): void {
  const chosen = voiceSelect.value || 'espeak:it';
  const groups = new Map<string, HTMLOptGroupElement>();
  for (const c of voices.choices) {
    const name = c.engine === 'espeak' ? 'eSpeak NG' : 'Festival (voice server)';
    let g = groups.get(name);
    if (!g) groups.set(name, (g = Object.assign(document.createElement('optgroup'), { label: name })));
    g.append(new Option(c.label, c.id, false, c.id === chosen));
  }
  voiceSelect.replaceChildren(...groups.values());
  if (!voiceSelect.value) voiceSelect.value = 'espeak:it';
  fillVariants(variantSelect, voices.variants);
  variantSelect.disabled = !voices.espeakLoaded || !voiceSelect.value.startsWith('espeak:');
  // More languages may be listed now: the text may name one of them.
  voiceFromText?.update();
}
// The voice follows the text's language until one is chosen by hand (issue 13).
let voiceFromText: ReturnType<typeof followTextLanguage> | null = null;
fillVoices();
voiceFromText = followTextLanguage({
  text,
  voice: voiceSelect,
  auto: el<HTMLInputElement>('voice-auto'),
  note: el<HTMLParagraphElement>('voice-note'),
  onVoiceChosen: (id) => face && preloadVoice(voices, id, () => undefined),
});
voiceFromText.update();
// ?text=…: the linked text is in the box before its language is known (the voice follows it).
const params = new URLSearchParams(location.search);
const linkedText = params.get('text');
if (linkedText !== null) {
  text.value = linkedText;
  voiceFromText.update();
}
// The voice of the page's language starts loading now, alongside three.js and the head (its worker and data are
// off the main thread), so that it is ready when the head is (issue 13, first sound).
preloadVoice(voices, voiceSelect.value, fillVoices);
/** Festival voices the voice server offered: null until its answer (or its absence) has been handled. */
let festivalFound: number | null = null;
void voices.findFestival().then((found) => {
  festivalFound = found.length;
  if (found.length) {
    fillVoices();
    say(`Ready. Festival voice server found (${found.length} voices).`);
  }
});
voiceSelect.addEventListener('change', () => void (variantSelect.disabled = !voiceSelect.value.startsWith('espeak:') || !voices.espeakLoaded));

const showRate = (): void => void (el('rate-value').textContent = `${Number(rate.value).toFixed(2)}×`);
const showPitch = (): void => void (el('pitch-value').textContent = pitch.value);
rate.addEventListener('input', showRate);
pitch.addEventListener('input', showPitch);
showRate();
showPitch();

// ── tracks from the model switches ────────────────────────────────────────
function modelOptions(all = false): Omit<ComputeOptions, 'rate' | 'phones'> {
  const o: Omit<ComputeOptions, 'rate' | 'phones'> = { pack: IT_VCV_PACK, fps: 60, unknownPhones: 'warn' };
  // an avatar retargets from the PRPs of the default face; the head has its own measures
  if (face?.head) o.face = face.head.measures;
  if (!all) {
    o.coarticulation = switches.coarticulation.checked;
    o.correlation = switches.correlation.checked;
    o.reduction = switches.reduction.checked;
  }
  return o;
}
const allOn = (): boolean => switches.coarticulation.checked && switches.correlation.checked && switches.reduction.checked;

/** Tracks for the speech under the current switches (and the all-on reference for the plot when one is off). */
function computeFor(speech: Speech): Tracks | null {
  const tracks = tracksForAudio(speech.timeline, speech.phoneSet, modelOptions());
  if (!tracks.ok) {
    showErrors(tracks.errors, tracks.warnings);
    return null;
  }
  const reference = allOn() ? null : tracksForAudio(speech.timeline, speech.phoneSet, modelOptions(true));
  plot.setTracks(tracks.value, reference && reference.ok ? reference.value : null, speech.timeline);
  showErrors([], tracks.warnings);
  currentTracks = tracks.value;
  for (const b of Object.values(exportButtons)) b.disabled = false;
  return tracks.value;
}

function play(speech: Speech): void {
  const tracks = computeFor(speech);
  if (!tracks) return;
  last = speech;
  lastFap = null;
  el<HTMLButtonElement>('replay').disabled = false;
  currentId = player.speaker.speak({ audio: speech.audio, tracks, text: speech.name }, { mode: queueBox.checked ? 'queue' : 'interrupt' });
}

for (const box of Object.values(switches)) {
  box.addEventListener('change', () => {
    if (!last) return;
    const tracks = computeFor(last);
    // The face follows at once when this utterance is playing (same audio, same position).
    if (tracks) player.speaker.replaceTracks(currentId, tracks);
  });
}

// ── speaking ──────────────────────────────────────────────────────────────
async function speak(): Promise<void> {
  void player.unlock(); // inside the click: lifts the autoplay suspension
  const words = text.value;
  showErrors([]);
  if (!words.trim()) {
    showErrors([{ code: 'text.empty', input: 'text', message: 'there is nothing to say', expected: 'a sentence in the text box' }]);
    return;
  }
  synthesis?.abort();
  const abort = (synthesis = new AbortController());
  const voiceId = voiceSelect.value;
  const wasLoaded = voices.espeakLoaded;
  const long = voiceId.startsWith('espeak:') && isLongText(words);
  const loading = readyVoice(voices, voiceId, progress);
  // One sentence: its synthesis is asked for at once, behind the voice's loading (issue 13, first sound).
  const synthesizing = long
    ? null
    : voices.synthesize(voiceId, words, { rate: Number(rate.value), pitch: Number(pitch.value), variant: variantSelect.value, signal: abort.signal });
  const loaded = await loading;
  if (!loaded.ok) {
    showErrors(loaded.errors, loaded.warnings);
    return;
  }
  if (!wasLoaded && voices.espeakLoaded) fillVoices();
  if (!synthesizing) {
    // The face first: no sound before it can move with it.
    await faceSettled;
    if (abort.signal.aborted) return;
    // More than one sentence: each is synthesised in the worker while the one before plays (no long task).
    last = null;
    lastFap = null;
    say('Speaking sentence by sentence…');
    lastSpoken = { voiceId, variant: variantSelect.value, text: words };
    streamed = speakStreamed(
      player,
      words,
      { lang: voiceId.slice('espeak:'.length), rate: Number(rate.value), pitch: Number(pitch.value), variant: variantSelect.value, mode: queueBox.checked ? 'queue' : 'interrupt' },
      streamIssues,
    );
    currentId = streamed.stream.id;
    return;
  }
  streamed = null;
  say('Synthesizing…');
  const utterance = await synthesizing;
  if (abort.signal.aborted) return;
  if (!utterance.ok) {
    showErrors(utterance.errors, utterance.warnings);
    say('Not spoken: see the error below.');
    return;
  }
  const u = utterance.value;
  lastSpoken = { voiceId, variant: voiceId.startsWith('espeak:') ? variantSelect.value : '', text: words };
  const audio = u.pcm ? pcmToAudioBuffer(player.context, u.pcm, u.sampleRate) : await decodeAudio(player.context, u.wav!, 'synthesized audio');
  if (!audio.ok) {
    showErrors(audio.errors);
    return;
  }
  if (firstSound.synthesized < 0) firstSound.synthesized = performance.now();
  // The face first: no sound before it can move with it (its measures also shape the tracks).
  await faceSettled;
  if (abort.signal.aborted) return;
  if (firstSound.played < 0) firstSound.played = performance.now();
  play({ audio: audio.value, timeline: u.timeline, phoneSet: u.phoneSet, name: 'labbra' });
}

/** A streamed piece's problems under the text box (a piece that cannot be spoken is skipped). */
function streamIssues(errors: string[], warnings: string[]): void {
  if (errors.length) showErrors(errors.map((message) => ({ code: 'stream.piece', message })), warnings.map((message) => ({ code: 'stream.piece', message })));
}

el('speak').addEventListener('click', () => void speak());
text.addEventListener('keydown', (e) => {
  if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) void speak();
});
el('stop').addEventListener('click', () => {
  synthesis?.abort();
  player.speaker.stop();
});
el('pause').addEventListener('click', () => {
  if (player.speaker.state === 'paused') player.speaker.resume();
  else player.speaker.pause();
});
el('replay').addEventListener('click', () => {
  void player.unlock();
  if (last) play(last);
  else if (lastFap) playFap(lastFap);
});
enableSound.addEventListener('click', () => {
  void player.unlock().then(() => (enableSound.hidden = true));
});

player.speaker.on((e: SpeakerEvent<AudioBuffer>) => {
  const at = player.context.currentTime;
  if (e.type === 'phoneme') {
    events.push({ type: 'phoneme', id: e.id, at, phone: e.phoneme.phone });
    return;
  }
  events.push({ type: e.type, id: e.id, at, reason: e.type === 'end' ? e.reason : undefined, contextTime: e.type === 'start' ? e.contextTime : undefined });
  if (e.type === 'blocked') {
    enableSound.hidden = false;
    say('The browser is holding the sound back until you click: press the button on the face.');
    console.info('labbra: the AudioContext is suspended (autoplay policy); waiting for a click on "enable sound"');
  } else if (e.type === 'start') {
    enableSound.hidden = true;
    el('pause').textContent = 'Pause';
    say(e.item && e.item === lastFap ? `Playing ${e.item.text}.fap (${e.item.tracks.fps} fps)…` : 'Speaking…');
  } else if (e.type === 'pause') {
    el('pause').textContent = 'Resume';
    say('Paused.');
  } else if (e.type === 'resume') {
    el('pause').textContent = 'Pause';
    say('Speaking…');
  } else if (e.type === 'end') {
    el('pause').textContent = 'Pause';
    if (player.speaker.state === 'idle') {
      say(e.reason === 'done' ? 'Done.' : 'Stopped.');
      plot.setPlayhead(-1);
    }
  }
});
player.loop.onFrame((info) => {
  if (info.position < 0) return;
  const piece = streamed && player.speaker.current?.id === streamed.stream.id ? streamed.pieceAt(info.position) : null;
  if (!piece) return plot.setPlayhead(info.position);
  // A stream: the plot shows the piece being heard (its joined computation).
  if (piece.tracks !== currentTracks) {
    currentTracks = piece.tracks;
    plot.setTracks(piece.tracks, null, piece.timeline);
    for (const b of Object.values(exportButtons)) b.disabled = false;
  }
  plot.setPlayhead(piece.time);
});
const agent = createAgentMode(
  player,
  el<HTMLElement>('controls'),
  () => ({ lang: voiceSelect.value.startsWith('espeak:') ? voiceSelect.value.slice(7) : 'it', rate: Number(rate.value), pitch: Number(pitch.value), variant: variantSelect.value }),
  (stream) => {
    last = null;
    lastFap = null;
    showErrors([]);
    streamed = followPieces(stream, streamIssues);
  },
);

// ── real speech ───────────────────────────────────────────────────────────
el('real-play').addEventListener('click', async () => {
  void player.unlock();
  showErrors([]);
  const audioFile = el<HTMLInputElement>('real-audio').files?.[0];
  const alignment = el<HTMLInputElement>('real-alignment').files?.[0];
  const read = await readRealSpeech(player.context, audioFile, alignment);
  if (!read.ok) {
    showErrors(read.errors, read.warnings);
    say('Real speech not played: see the error below.');
    return;
  }
  play({ audio: read.value.audio, timeline: read.value.timeline, phoneSet: 'auto', name: read.value.name });
  if (read.warnings.length) showErrors([], read.warnings);
});

// ── an MPEG-4 .fap file: its own frame rate, its own FAPs (eyes, brows too), on the audio clock ──
function playFap(item: SpeechItem<AudioBuffer>): void {
  synthesis?.abort();
  last = null;
  lastFap = item;
  currentTracks = item.tracks;
  plot.setTracks(item.tracks, null);
  for (const b of Object.values(exportButtons)) b.disabled = false;
  el<HTMLButtonElement>('replay').disabled = false;
  currentId = player.speaker.speak(item, { mode: queueBox.checked ? 'queue' : 'interrupt' });
}

/** Reads the chosen .fap file (and audio); shows its summary, or its errors with file:line:column. */
async function readFapInputs(): Promise<Awaited<ReturnType<typeof readFapPlayback>>> {
  const fapFile = el<HTMLInputElement>('fap-file').files?.[0];
  const audioFile = el<HTMLInputElement>('fap-audio').files?.[0];
  const read = await readFapPlayback(player.context, fapFile, audioFile);
  if (!read.ok) {
    showErrors(read.errors, read.warnings);
    say('The .fap file is not played: see the error below.');
  } else {
    showErrors([], read.warnings);
    say(read.value.summary);
  }
  return read;
}
el('fap-file').addEventListener('change', () => void readFapInputs());
el('fap-play').addEventListener('click', async () => {
  void player.unlock();
  const read = await readFapInputs();
  if (read.ok) playFap({ audio: read.value.audio, tracks: read.value.tracks, text: read.value.name });
});

// ── export ────────────────────────────────────────────────────────────────
for (const [format, button] of Object.entries(exportButtons) as Array<[ExportFormat, HTMLButtonElement]>) {
  button.addEventListener('click', () => {
    if (!currentTracks) return;
    const out = exportText(currentTracks, format, last?.name ?? lastFap?.text ?? 'labbra');
    download(out.fileName, out.text, out.type);
  });
}

// ── ?speak=1 (with ?text=… above): a link that speaks on load (the browser may first ask for a click) ──
if (params.get('speak') === '1') void speak();

// ── a debug hook for the browser tests (read-only views of the state) ─────
declare global {
  interface Window {
    __labbra?: unknown;
  }
}
window.__labbra = {
  player,
  /** The avatar shown, when it is one (its report, lipState, weights). */
  get avatar() {
    return face?.avatar ?? null;
  },
  agent,
  get streamed() {
    return streamed;
  },
  events,
  get faceReady() {
    return face !== null;
  },
  /** performance.now() when the first synthesis was ready, the head had drawn its first frame, the first speech was played (-1: not yet). */
  firstSound: () => ({ ...firstSound }),
  mouthRect: () => (face ? mouthRect(face, el<HTMLCanvasElement>('face')) : null),
  /** Draws the face again, so a canvas read in the same task sees it. */
  renderFace: () => face?.render(),
  faceTiming: () => (face ? { ...face.timing } : null),
  /** The mouth region of the face canvas as 48×32 RGBA bytes (what a screenshot of the mouth shows). */
  mouthPixels: (): number[] | null => {
    if (!face) return null;
    const canvas = el<HTMLCanvasElement>('face');
    const r = mouthRect(face, canvas);
    const sx = canvas.width / canvas.clientWidth;
    const sy = canvas.height / canvas.clientHeight;
    face.render(); // the drawing buffer is not preserved: draw and read in one task
    const small = document.createElement('canvas');
    small.width = 48;
    small.height = 32;
    const g = small.getContext('2d')!;
    g.drawImage(canvas, r.x * sx, r.y * sy, r.width * sx, r.height * sy, 0, 0, 48, 32);
    return Array.from(g.getImageData(0, 0, 48, 32).data);
  },
  plotLabels: () => [...plot.labels],
  get tracks() {
    return currentTracks;
  },
  get espeakLoaded() {
    return voices.espeakLoaded;
  },
  get lastSpoken() {
    return lastSpoken;
  },
  get detectedLanguage() {
    return voiceFromText?.detected ?? null;
  },
  /** Voices the Festival voice server offered, once its answer has been handled (null before). */
  get festivalFound() {
    return festivalFound;
  },
  clockMethod: () => player.output.clock.method,
  level: () => player.level(),
  state: () => player.speaker.state,
};
