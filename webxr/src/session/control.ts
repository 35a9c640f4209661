/// My side of the control lease: who I am, who holds control, the epoch every command must
/// carry, and the operations of take_control. Knows nothing of the scene; sends through `send`.
import {
  ControlAction,
  encodeFinalGoal,
  encodeTakeControl,
  encodeUserTarget,
  Role,
  type ServerEvent,
  type Vec,
} from '../protocol/wire';

type Send = (frame: Uint8Array) => boolean;
type ControlEvent = Extract<ServerEvent, { kind: 'control' }>;

/// Keep-alive period while I hold control [ms]; the server's lease goes stale after 2 s.
const KEEP_ALIVE_MS = 500;
/// A standing marker is re-sent this often while I hold control [ms].
const MARKER_REFRESH_MS = 200;
/// While dragging, user_target frames go out at most this often [ms] (30 Hz).
const DRAG_SEND_MS = 33;

export class ControlSession {
  memberId: bigint | null = null;
  role: Role;
  holder: bigint | null = null;
  holderName = '';
  epoch = 0n;
  takeoverRequester: bigint | null = null;
  /// Where my marker stands [m, frame I], null while I show none.
  marker: Vec | null = null;
  private markerVelocity: Vec = { x: 0, y: 0, z: 0 };
  private lastTargetSentMs = -Infinity;
  private lastKeepAliveMs = -Infinity;
  private timer: number | undefined;
  /// Commands that could not be sent (not connected, not holding): shown, never silently lost.
  refusedLocally = 0;

  constructor(
    role: Role,
    private readonly send: Send,
    private readonly onChange: () => void,
  ) {
    this.role = role;
  }

  get canCommand(): boolean {
    return this.role !== Role.Spectator;
  }

  get iHold(): boolean {
    return this.memberId !== null && this.holder === this.memberId;
  }

  welcome(memberId: bigint, role: Role): void {
    this.memberId = memberId;
    this.role = role;
    this.onChange();
  }

  /// After a reconnect the server knows me under a new id: forget the old lease.
  disconnected(): void {
    this.memberId = null;
    this.holder = null;
    this.takeoverRequester = null;
    this.stopTimer();
    this.onChange();
  }

  status(event: ControlEvent): void {
    const wasHolding = this.iHold;
    this.holder = event.holder;
    this.holderName = event.holderName;
    this.epoch = event.epoch;
    this.takeoverRequester = event.takeoverRequester;
    if (this.iHold && !wasHolding) this.startTimer();
    if (!this.iHold && wasHolding) this.stopTimer();
    this.onChange();
  }

  take(): boolean {
    if (this.holder === null) return this.control(ControlAction.Acquire);
    if (this.role === Role.Admin) return this.control(ControlAction.ForceTake);
    return this.control(ControlAction.RequestTakeover);
  }

  release(): boolean {
    return this.control(ControlAction.Release);
  }

  grant(): boolean {
    if (this.takeoverRequester === null) return false;
    return this.control(ControlAction.GrantTakeover, this.takeoverRequester);
  }

  deny(): boolean {
    return this.control(ControlAction.DenyTakeover);
  }

  /// Moves my marker [m, frame I]; while holding, the team feels the pull (rate limited).
  moveMarker(position: Vec, velocity: Vec, nowMs: number): void {
    this.marker = { ...position };
    this.markerVelocity = { ...velocity };
    if (this.iHold && nowMs - this.lastTargetSentMs >= DRAG_SEND_MS) this.sendTarget(nowMs);
  }

  /// The drag ended: the marker stays where it is and stops moving.
  dropMarker(nowMs: number): void {
    this.markerVelocity = { x: 0, y: 0, z: 0 };
    if (this.iHold) this.sendTarget(nowMs);
  }

  setGoal(position: Vec): boolean {
    if (!this.iHold) {
      this.refusedLocally++;
      return false;
    }
    return this.send(encodeFinalGoal(this.epoch, position));
  }

  private sendTarget(nowMs: number): void {
    if (!this.marker) return;
    this.lastTargetSentMs = nowMs;
    this.send(encodeUserTarget(this.epoch, this.marker, this.markerVelocity));
  }

  private control(action: ControlAction, target: bigint = 0n): boolean {
    if (!this.canCommand || this.memberId === null) {
      this.refusedLocally++;
      return false;
    }
    return this.send(encodeTakeControl(action, this.epoch, target));
  }

  /// Keep-alives and the standing marker's refresh, by elapsed time: called from the render
  /// loop (XR frames are never throttled) and from a timer (a hidden tab renders nothing, and
  /// its timers may run only once a second).
  tick(nowMs: number): void {
    if (!this.iHold) return;
    if (nowMs - this.lastKeepAliveMs >= KEEP_ALIVE_MS) {
      this.lastKeepAliveMs = nowMs;
      this.send(encodeTakeControl(ControlAction.KeepAlive, this.epoch));
    }
    if (this.marker && nowMs - this.lastTargetSentMs >= MARKER_REFRESH_MS) this.sendTarget(nowMs);
  }

  private startTimer(): void {
    this.stopTimer();
    this.lastKeepAliveMs = performance.now();
    this.timer = window.setInterval(() => this.tick(performance.now()), MARKER_REFRESH_MS);
  }

  private stopTimer(): void {
    window.clearInterval(this.timer);
    this.timer = undefined;
  }
}
