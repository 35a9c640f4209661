/// A drag of the marker, whatever drives it (mouse or controller): the marker's position in
/// frame I [m] and its velocity [m/s] from successive samples, smoothed.
import type { Vec } from '../protocol/wire';

/// Weight of the newest sample in the velocity estimate (exponential smoothing).
const VELOCITY_SMOOTHING = 0.5;
/// The marker is held inside the geofence band of the server (it refuses outside) [m].
export const MIN_MARKER_Z_M = 0.2;

export class MarkerDrag {
  private last: { p: Vec; tMs: number } | null = null;
  velocity: Vec = { x: 0, y: 0, z: 0 };

  begin(p: Vec, tMs: number): void {
    this.last = { p: { ...p }, tMs };
    this.velocity = { x: 0, y: 0, z: 0 };
  }

  /// The next sample; returns the position to send (z kept above the floor band).
  move(p: Vec, tMs: number): Vec {
    const clamped = { x: p.x, y: p.y, z: Math.max(MIN_MARKER_Z_M, p.z) };
    if (this.last && tMs > this.last.tMs) {
      const dt = (tMs - this.last.tMs) / 1000;
      const k = VELOCITY_SMOOTHING;
      this.velocity = {
        x: (1 - k) * this.velocity.x + (k * (clamped.x - this.last.p.x)) / dt,
        y: (1 - k) * this.velocity.y + (k * (clamped.y - this.last.p.y)) / dt,
        z: (1 - k) * this.velocity.z + (k * (clamped.z - this.last.p.z)) / dt,
      };
    }
    this.last = { p: clamped, tMs };
    return clamped;
  }

  end(): void {
    this.last = null;
    this.velocity = { x: 0, y: 0, z: 0 };
  }

  get active(): boolean {
    return this.last !== null;
  }
}
