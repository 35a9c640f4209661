/**
 * The replay's timeline at the bottom of the page (flockxr-server --replay): play/pause, a
 * slider to seek (by dragging: a Seek on release and, throttled, while dragging, so the scene
 * follows the thumb), the speed (0.25x to 4x), where the replay stands (m:ss.s of the
 * duration), the recording's wall-clock time there (local date and hh:mm:ss), the recorded
 * session's clock, and, when the server serves several recordings, a choice among them (it
 * opens the page on the one chosen). Hidden until a ReplayStatus arrives: a live session never
 * shows it.
 *
 * The server's ReplayStatus (on join, on every change, 4 Hz while playing) is the truth; between
 * two of them a playing replay's times advance locally at its speed. While the thumb is dragged,
 * and for a moment after the release until a status confirms the seek, the slider stays where
 * the hand put it instead of jumping back to a status sent before the seek.
 */
import type { ReplayView } from '../protocol/wire';
import { el } from './dom';
import { localDateTime, span, speedLabel, utcOffset } from './replay-format';

/** What the timeline asks of the server; each returns false when it could not be sent. */
export interface ReplayActions {
  play(): boolean;
  pause(): boolean;
  seek(positionS: number): boolean;
  setSpeed(speed: number): boolean;
}

/** While dragging, a Seek at most this often [ms]: each one makes the server send the whole map. */
export const SEEK_WHILE_DRAGGING_MS = 250;
/** After a release, the slider waits this long [ms] for a status at the sought position. */
const SEEK_CONFIRM_MS = 3000;
/** A status this near the sought position [s] confirms the seek. */
const SEEK_MATCH_S = 1.0;
/** Between statuses, the labels of a playing replay are redrawn this often [ms]. */
const REDRAW_MS = 100;
/** The speeds offered (the server accepts 0.25 to 4). */
export const SPEEDS = [0.25, 0.5, 1, 2, 4];

/** What the timeline shows, for the tests and the headset's panel. */
export interface TimelineView {
  shown: boolean;
  playing: boolean;
  /** Where the slider stands [s]. */
  positionS: number;
  durationS: number;
  speed: number;
  /** "2025-03-14 09:26:53 UTC+01:00" */
  wallClock: string;
  /** "session 35.2 s" */
  sessionTime: string;
  /** "0:35.2 / 1:00.0" */
  times: string;
  dragging: boolean;
}

export class ReplayTimeline {
  private readonly bar = el('timeline');
  private readonly play = el<HTMLButtonElement>('tl-play');
  private readonly slider = el<HTMLInputElement>('tl-slider');
  private readonly position = el('tl-position');
  private readonly duration = el('tl-duration');
  private readonly wall = el('tl-wall');
  private readonly session = el('tl-session');
  private readonly speed = el<HTMLSelectElement>('tl-speed');
  private readonly recording = el<HTMLSelectElement>('tl-recording');
  private last: ReplayView | null = null;
  private lastAtMs = 0;
  private dragging = false;
  private lastDragSeekMs = -Infinity;
  /** The last seek sent while dragging [s], so the release does not repeat it. */
  private lastDragSeekS: number | null = null;
  private pendingSeek: { positionS: number; untilMs: number } | null = null;
  private lastDrawMs = -Infinity;
  /** Seeks sent (while dragging and on release), for the tests. */
  seeksSent = 0;

  constructor(
    private readonly actions: ReplayActions,
    private readonly note: (text: string) => void,
  ) {
    this.speed.replaceChildren(...SPEEDS.map((s) => new Option(speedLabel(s), String(s), s === 1, s === 1)));
    this.play.onclick = () => this.togglePlay();
    this.slider.addEventListener('input', () => this.dragged(performance.now()));
    this.slider.addEventListener('change', () => this.released(performance.now()));
    this.speed.onchange = () => {
      if (!this.actions.setSpeed(Number(this.speed.value))) this.note('Not connected: the speed was not changed');
    };
  }

  /** The server's sessions (its recordings) and the one shown: with more than one, a choice
   * that calls `open` with the name picked. */
  setRecordings(names: readonly string[], current: string, open: (name: string) => void): void {
    this.recording.replaceChildren(...names.map((n) => new Option(n, n, n === current, n === current)));
    this.recording.hidden = names.length < 2;
    this.recording.onchange = () => open(this.recording.value);
  }

  get shown(): boolean {
    return !this.bar.hidden;
  }

  /** The server's latest word on the replay: shows the timeline (the first time) and updates it. */
  status(view: ReplayView, nowMs = performance.now()): void {
    this.last = { ...view };
    this.lastAtMs = nowMs;
    this.bar.hidden = false;
    this.slider.max = String(Math.max(view.durationS, 0.001));
    this.duration.textContent = span(view.durationS);
    this.play.textContent = view.playing ? '❚❚' : '▶';
    this.play.title = view.playing ? 'Pause' : 'Play';
    this.play.setAttribute('aria-label', this.play.title);
    this.bar.dataset.playing = String(view.playing);
    const option = String(view.speed);
    if (![...this.speed.options].some((o) => o.value === option)) this.speed.add(new Option(speedLabel(view.speed), option));
    this.speed.value = option;
    if (this.pendingSeek && (Math.abs(view.positionS - this.pendingSeek.positionS) <= SEEK_MATCH_S || nowMs > this.pendingSeek.untilMs)) this.pendingSeek = null;
    this.draw(nowMs, true);
  }

  /** Hides the timeline (the connection went away; a rejoin's status shows it again). */
  hide(): void {
    this.bar.hidden = true;
    this.last = null;
    this.dragging = false;
    this.pendingSeek = null;
  }

  /** Every frame: a playing replay's times advance between statuses (redrawn at 10 Hz). */
  tick(nowMs: number): void {
    if (this.last?.playing && nowMs - this.lastDrawMs >= REDRAW_MS) this.draw(nowMs, false);
  }

  /** Where the replay stands now [s], by the last status and the time since (while playing). */
  estimate(nowMs = performance.now()): { positionS: number; sessionTimeS: number } {
    const v = this.last;
    if (!v) return { positionS: 0, sessionTimeS: 0 };
    const ahead = v.playing ? Math.min(Math.max(0, ((nowMs - this.lastAtMs) / 1000) * v.speed), Math.max(0, v.durationS - v.positionS)) : 0;
    return { positionS: v.positionS + ahead, sessionTimeS: v.sessionTimeS + ahead };
  }

  describe(): TimelineView {
    const v = this.last;
    return {
      shown: this.shown,
      playing: v?.playing ?? false,
      positionS: Number(this.slider.value),
      durationS: v?.durationS ?? 0,
      speed: v?.speed ?? 1,
      wallClock: this.wall.textContent ?? '',
      sessionTime: this.session.textContent ?? '',
      times: `${this.position.textContent} / ${this.duration.textContent}`,
      dragging: this.dragging,
    };
  }

  /** The slider's position when the hand holds it, else the estimate. */
  private shownPosition(nowMs: number): { positionS: number; sessionTimeS: number } {
    const now = this.estimate(nowMs);
    const held = this.dragging ? Number(this.slider.value) : this.pendingSeek?.positionS;
    if (held === undefined) return now;
    // The session's clock runs with the recording's: estimated from the last status until one confirms.
    return { positionS: held, sessionTimeS: now.sessionTimeS + (held - now.positionS) };
  }

  private draw(nowMs: number, fromStatus: boolean): void {
    const v = this.last;
    if (!v) return;
    this.lastDrawMs = nowMs;
    const at = this.shownPosition(nowMs);
    if (!this.dragging && (fromStatus || v.playing)) this.slider.value = String(at.positionS);
    this.position.textContent = span(at.positionS);
    const wallS = v.startUnixS + at.positionS;
    this.wall.textContent = `${localDateTime(wallS)} ${utcOffset(wallS)}`;
    this.wall.title = `the recording's wall-clock time there (local time); it started ${localDateTime(v.startUnixS)}`;
    this.session.textContent = `session ${at.sessionTimeS.toFixed(1)} s`;
  }

  private togglePlay(): void {
    const v = this.last;
    if (!v) return;
    let sent: boolean;
    if (v.playing) sent = this.actions.pause();
    else {
      // At the end, Play starts over.
      const atEnd = this.estimate().positionS >= v.durationS - 0.05;
      sent = (!atEnd || this.seekTo(0, performance.now())) && this.actions.play();
    }
    if (!sent) this.note('Not connected: the replay did not change');
  }

  private dragged(nowMs: number): void {
    this.dragging = true;
    if (nowMs - this.lastDragSeekMs >= SEEK_WHILE_DRAGGING_MS) {
      this.lastDragSeekMs = nowMs;
      this.lastDragSeekS = Number(this.slider.value);
      this.seekTo(this.lastDragSeekS, nowMs);
    }
    this.draw(nowMs, false);
  }

  private released(nowMs: number): void {
    this.dragging = false;
    const at = Number(this.slider.value);
    // A click or a key press gives an input and a change at one value: one seek, not two.
    const repeated = this.lastDragSeekS === at;
    this.lastDragSeekMs = -Infinity;
    this.lastDragSeekS = null;
    if (!repeated && !this.seekTo(at, nowMs)) this.note('Not connected: the seek was not sent');
    this.draw(nowMs, false);
  }

  private seekTo(positionS: number, nowMs: number): boolean {
    this.pendingSeek = { positionS, untilMs: nowMs + SEEK_CONFIRM_MS };
    this.seeksSent++;
    return this.actions.seek(positionS);
  }
}
