/// The autopilot panel: an admin arms a drone, switches it to offboard or hold, or disarms it
/// (a second click within a few seconds confirms a disarm); every member sees what the drones'
/// autopilots answered (DroneReport). The server refuses actions from other roles and for drones
/// without an autopilot link; its errors reach the HUD's notes like any other.
import { DroneActionKind } from '../protocol/wire';
import { el } from './dom';

/** How long a first click on Disarm waits for the confirming second one [ms]. */
const DISARM_CONFIRM_MS = 4000;
/** Reports kept on screen (newest first). */
const REPORTS_SHOWN = 6;

export class DronePanel {
  private readonly panel = el('hud-autopilot');
  private readonly select = el<HTMLSelectElement>('drone-select');
  private readonly disarm = el<HTMLButtonElement>('btn-disarm');
  private readonly list = el<HTMLUListElement>('hud-reports');
  private ids: string[] = [];
  private disarmPendingUntilMs = -Infinity;
  /** The reports shown, newest first ("drone0: PX4 armed, mode offboard"). */
  readonly reports: string[] = [];

  /** `send` delivers one action (false: not connected; the caller notes it). */
  constructor(
    private readonly send: (droneId: string, action: DroneActionKind) => boolean,
    private readonly note: (text: string) => void,
  ) {
    el<HTMLButtonElement>('btn-arm').onclick = () => this.act(DroneActionKind.Arm);
    el<HTMLButtonElement>('btn-offboard').onclick = () => this.act(DroneActionKind.Offboard);
    el<HTMLButtonElement>('btn-hold').onclick = () => this.act(DroneActionKind.Hold);
    this.disarm.onclick = () => this.confirmDisarm(performance.now());
  }

  /** Only an admin sees the actions; every member sees the reports. */
  setAdmin(admin: boolean): void {
    this.panel.hidden = !admin;
  }

  /** The team's drone ids, from every TeamState (the selection survives a change). */
  setDrones(ids: readonly string[]): void {
    if (ids.length === this.ids.length && ids.every((id, i) => id === this.ids[i])) return;
    const selected = this.select.value;
    this.ids = [...ids];
    this.select.replaceChildren(...this.ids.map((id) => new Option(id, id, false, id === selected)));
  }

  report(droneId: string, text: string): void {
    this.reports.unshift(`${droneId}: ${text}`);
    this.reports.length = Math.min(this.reports.length, REPORTS_SHOWN);
    this.list.replaceChildren(...this.reports.map((line) => Object.assign(document.createElement('li'), { textContent: line })));
    this.list.hidden = false;
  }

  private act(action: DroneActionKind): void {
    const droneId = this.select.value;
    if (!droneId) {
      this.note('No drone to command yet');
      return;
    }
    if (!this.send(droneId, action)) this.note(`Not connected: ${DroneActionKind[action]} for ${droneId} not sent`);
  }

  private confirmDisarm(nowMs: number): void {
    if (nowMs > this.disarmPendingUntilMs) {
      this.disarmPendingUntilMs = nowMs + DISARM_CONFIRM_MS;
      this.disarm.textContent = 'Disarm? Click again';
      window.setTimeout(() => this.resetDisarm(), DISARM_CONFIRM_MS);
      return;
    }
    this.resetDisarm();
    this.act(DroneActionKind.Disarm);
  }

  private resetDisarm(): void {
    this.disarmPendingUntilMs = -Infinity;
    this.disarm.textContent = 'Disarm';
  }
}
