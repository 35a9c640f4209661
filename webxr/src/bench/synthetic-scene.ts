/// The frame-time benchmark's load (URL `?bench=VOXELS,DRONES`, no server): a deterministic
/// map shaped like the ones the drones build (a floor, then the shells of pillars of random
/// size and place, up to VOXELS occupied voxels at 0.2 m), DRONES drones circling, and a
/// plan, pushed through the same layers the server's frames drive.
import type { DroneView, Vec } from '../protocol/wire';
import type { DroneModels } from '../scene/drone-models';
import type { TeamOverlays } from '../scene/team-overlays';
import type { VoxelLayer } from '../scene/voxel-layer';

const KEY_OFFSET = 32768;

/// A small deterministic generator (mulberry32).
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export function loadSyntheticScene(voxels: VoxelLayer, drones: DroneModels, overlays: TeamOverlays, voxelCount: number, droneCount: number): void {
  const next = random(7);
  const keys = new Uint16Array(voxelCount * 3);
  const seen = new Set<number>();
  let n = 0;
  const put = (x: number, y: number, z: number): void => {
    const packed = x + y * 65536 + z * 4294967296;
    if (n >= voxelCount || seen.has(packed)) return;
    seen.add(packed);
    keys.set([x, y, z], n * 3);
    n++;
  };
  // The floor: a square of side sqrt(0.7 N) voxels around the origin (70 % of the map).
  const side = Math.floor(Math.sqrt(voxelCount * 0.7));
  for (let i = 0; i < side; ++i) for (let j = 0; j < side; ++j) put(KEY_OFFSET - (side >> 1) + i, KEY_OFFSET - (side >> 1) + j, KEY_OFFSET);
  // Pillars: hollow boxes 0.4-1.6 m wide and 3 m tall on the floor, until the count is reached.
  while (n < voxelCount) {
    const w = 2 + Math.floor(next() * 7);
    const x0 = KEY_OFFSET - (side >> 1) + Math.floor(next() * (side - w));
    const y0 = KEY_OFFSET - (side >> 1) + Math.floor(next() * (side - w));
    for (let z = 1; z <= 15; ++z)
      for (let i = 0; i < w; ++i) {
        put(x0 + i, y0, KEY_OFFSET + z);
        put(x0 + i, y0 + w - 1, KEY_OFFSET + z);
        put(x0, y0 + i, KEY_OFFSET + z);
        put(x0 + w - 1, y0 + i, KEY_OFFSET + z);
      }
  }
  voxels.snapshot(1n, 0.2, keys);
  const plan: Vec[] = [];
  for (let i = 0; i <= 40; ++i) plan.push({ x: i * 0.15, y: Math.sin(i / 6), z: 1 });
  overlays.path(plan);
  const move = (tMs: number): void => {
    const list: DroneView[] = [];
    for (let i = 0; i < droneCount; ++i) {
      const a = (i / droneCount) * 2 * Math.PI + tMs / 2000;
      list.push({ id: `drone${i}`, position: { x: 2 * Math.cos(a), y: 2 * Math.sin(a), z: 1 }, velocity: { x: 0, y: 0, z: 0 }, yawRad: a, lost: false });
    }
    drones.update(list);
    overlays.team({ x: 0, y: 0, z: 1 }, { x: 0.2, y: 0, z: 1 }, { x: 1, y: 0.5, z: 0 }, list.map((d) => d.position));
    requestAnimationFrame(move);
  };
  requestAnimationFrame(move);
}
