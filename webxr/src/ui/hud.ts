/// The heads-up display: connection state (with a banner while reconnecting), my role, who
/// holds control, takeover requests to grant or deny, the ping latency, and short notes. In a
/// replay its title says so ("REPLAY · <recording>") and the controls that command the live
/// team (take control, set goal, the autopilot) are hidden: everyone watches.
import type { ConnectionState } from '../net/connection';
import { Role } from '../protocol/wire';
import type { ControlSession } from '../session/control';
import { el } from './dom';

export interface HudActions {
  take(): void;
  release(): void;
  toggleGoalMode(): boolean;
  grant(): void;
  deny(): void;
}

const roleName = (r: Role): string => (r === Role.Admin ? 'admin' : r === Role.Operator ? 'operator' : 'spectator');

export class Hud {
  private readonly banner = el('banner');
  private readonly title = el('hud-title');
  private readonly help = el('hud-help');
  private readonly helpLive = el('hud-help').textContent ?? '';
  private readonly role = el('hud-role');
  private readonly holder = el('hud-holder');
  private readonly latency = el('hud-latency');
  private readonly team = el('hud-team');
  private readonly notes = el('hud-notes');
  private readonly take = el<HTMLButtonElement>('btn-take');
  private readonly release = el<HTMLButtonElement>('btn-release');
  private readonly goal = el<HTMLButtonElement>('btn-goal');
  private readonly request = el('hud-request');
  private readonly grant = el<HTMLButtonElement>('btn-grant');
  private readonly deny = el<HTMLButtonElement>('btn-deny');
  private noteTimer: number | undefined;
  memberNames = new Map<bigint, string>();
  /** The role the URL asked for; the HUD says so when the server gave another. */
  askedRole: Role | null = null;
  /** The recording shown, or null in a live session. */
  replay: string | null = null;

  constructor(actions: HudActions) {
    this.take.onclick = () => actions.take();
    this.release.onclick = () => actions.release();
    this.goal.onclick = () => this.goal.classList.toggle('active', actions.toggleGoalMode());
    this.grant.onclick = () => actions.grant();
    this.deny.onclick = () => actions.deny();
  }

  connection(state: ConnectionState, reason: string): void {
    this.banner.hidden = state === 'open';
    this.banner.textContent =
      state === 'reconnecting'
        ? `Reconnecting to the server… (${reason})`
        : state === 'closed'
          ? `Disconnected: ${reason}`
          : state === 'refused'
            ? `Not joined: the server refused (${reason})`
            : 'Connecting…';
    document.body.dataset.connection = state;
  }

  /** The page will not connect (its link must be fixed first): the banner says so. */
  stopped(text: string): void {
    this.banner.hidden = false;
    this.banner.textContent = text;
    document.body.dataset.connection = 'closed';
  }

  control(session: ControlSession, name: string): void {
    const me = session.memberId === null ? '' : ` #${session.memberId}`;
    // A replay makes every visitor a spectator: no news there.
    const asked =
      this.replay === null && this.askedRole !== null && session.memberId !== null && this.askedRole !== session.role ? ` (asked for ${roleName(this.askedRole)})` : '';
    this.role.textContent = `${name}${me} · ${roleName(session.role)}${asked}${this.replay !== null ? ' · a replay' : ''}`;
    const holder = session.holder === null ? 'nobody' : session.iHold ? 'you' : session.holderName || `member ${session.holder}`;
    this.holder.textContent = `control: ${holder}`;
    const joined = session.memberId !== null;
    const command = session.canCommand && joined;
    this.take.disabled = !command || session.iHold;
    this.take.textContent = session.holder === null ? 'Take control' : session.role === Role.Admin ? 'Force take' : 'Request takeover';
    this.release.disabled = !command || !session.iHold;
    this.goal.disabled = !command || !session.iHold;
    const requester = session.takeoverRequester;
    this.request.hidden = !(session.iHold && requester !== null);
    if (requester !== null) this.request.firstElementChild!.textContent = `${this.memberNames.get(requester) ?? `member ${requester}`} asks for control`;
    document.body.dataset.role = roleName(session.role);
  }

  /** A replay of `recording` (or live again, null): the title, the help and which controls show. */
  setReplay(recording: string | null): void {
    if (recording === this.replay) return;
    this.replay = recording;
    this.title.textContent = recording === null ? 'FlockXR' : `REPLAY · ${recording || 'recording'}`;
    this.help.textContent = recording === null ? this.helpLive : 'A recording: every visitor watches. Play, pause and drag the timeline below to seek; drag to orbit, right-drag pans, wheel zooms.';
    if (recording === null) delete document.body.dataset.replay;
    else document.body.dataset.replay = 'on';
  }

  latencyMs(rtt: number): void {
    this.latency.textContent = `ping ${rtt.toFixed(0)} ms`;
  }

  teamSummary(drones: number, lost: number, voxels: number, planPoints: number): void {
    this.team.textContent = `${drones} drones${lost ? ` (${lost} lost)` : ''} · ${voxels} voxels · plan ${planPoints} pts`;
  }

  /// A note that fades after a few seconds (errors from the server, hints).
  note(text: string): void {
    this.notes.textContent = text;
    window.clearTimeout(this.noteTimer);
    this.noteTimer = window.setTimeout(() => (this.notes.textContent = ''), 6000);
  }

  /// A note that stays (WebXR availability).
  sticky(text: string): void {
    el('hud-xr').textContent = text;
  }
}
