/// The occupancy map as one InstancedMesh. Voxels live in dense slots [0, count): adding
/// takes the next slot, removing moves the last slot into the hole, so an update costs
/// O(changed voxels) and uploads only the touched slots. Capacity doubles when full (amortised
/// O(1) per voxel); a snapshot replaces everything.
import * as THREE from 'three';
import type { VoxelKeys } from '../protocol/wire';
import { heightColor } from './height-colors';

/// OctoMap's key offset at depth 16.
const KEY_OFFSET = 32768;
/// Above this many touched slots one upload range covers them all.
const MAX_UPLOAD_RANGES = 64;

const packKey = (x: number, y: number, z: number): number => x + y * 65536 + z * 4294967296;

export interface VoxelLayerOptions {
  /// The colour band [m].
  zMin: number;
  zMax: number;
  initialCapacity: number;
}

export class VoxelLayer {
  readonly group = new THREE.Group();
  private mesh: THREE.InstancedMesh;
  private readonly slotOf = new Map<number, number>();
  private slotKeys: Float64Array;
  private count = 0;
  private resolutionM = 0.2;
  private readonly touched = new Set<number>();
  private readonly matrix = new THREE.Matrix4();
  private readonly color = new THREE.Color();
  /// The map version shown; deltas that do not start from it are counted as gaps.
  version = 0n;
  versionGaps = 0;

  constructor(private readonly options: VoxelLayerOptions = { zMin: 0, zMax: 3, initialCapacity: 4096 }) {
    this.slotKeys = new Float64Array(options.initialCapacity);
    this.mesh = this.makeMesh(options.initialCapacity, this.resolutionM);
    this.group.add(this.mesh);
  }

  get size(): number {
    return this.count;
  }

  get capacity(): number {
    return this.slotKeys.length;
  }

  snapshot(version: bigint, resolutionM: number, keys: VoxelKeys): void {
    this.slotOf.clear();
    this.count = 0;
    if (resolutionM > 0 && resolutionM !== this.resolutionM) {
      this.resolutionM = resolutionM;
      this.replaceMesh(Math.max(this.capacity, keys.length / 3));
    }
    this.ensureCapacity(keys.length / 3);
    for (let i = 0; i < keys.length; i += 3) this.add(keys[i], keys[i + 1], keys[i + 2]);
    this.version = version;
    this.flush(true);
  }

  delta(fromVersion: bigint, toVersion: bigint, added: VoxelKeys, removed: VoxelKeys): void {
    if (toVersion <= this.version) return;
    if (fromVersion !== this.version) {
      this.versionGaps++;
      console.warn(`flockxr: map delta ${fromVersion}->${toVersion} does not follow version ${this.version}`);
    }
    for (let i = 0; i < removed.length; i += 3) this.remove(removed[i], removed[i + 1], removed[i + 2]);
    this.ensureCapacity(this.count + added.length / 3);
    for (let i = 0; i < added.length; i += 3) this.add(added[i], added[i + 1], added[i + 2]);
    this.version = toVersion;
    this.flush(false);
  }

  /// The centre of a voxel [m, frame I].
  center(x: number, y: number, z: number, out: THREE.Vector3): THREE.Vector3 {
    const r = this.resolutionM;
    return out.set((x - KEY_OFFSET + 0.5) * r, (y - KEY_OFFSET + 0.5) * r, (z - KEY_OFFSET + 0.5) * r);
  }

  private add(x: number, y: number, z: number): void {
    const key = packKey(x, y, z);
    if (this.slotOf.has(key)) return;
    const slot = this.count++;
    this.slotOf.set(key, slot);
    this.slotKeys[slot] = key;
    const c = this.center(x, y, z, new THREE.Vector3());
    this.matrix.makeTranslation(c.x, c.y, c.z);
    this.mesh.setMatrixAt(slot, this.matrix);
    this.mesh.setColorAt(slot, heightColor(c.z, this.options.zMin, this.options.zMax, this.color));
    this.touched.add(slot);
  }

  private remove(x: number, y: number, z: number): void {
    const key = packKey(x, y, z);
    const slot = this.slotOf.get(key);
    if (slot === undefined) return;
    this.slotOf.delete(key);
    const last = --this.count;
    if (slot !== last) {
      const movedKey = this.slotKeys[last];
      this.slotKeys[slot] = movedKey;
      this.slotOf.set(movedKey, slot);
      this.mesh.getMatrixAt(last, this.matrix);
      this.mesh.setMatrixAt(slot, this.matrix);
      this.mesh.getColorAt(last, this.color);
      this.mesh.setColorAt(slot, this.color);
      this.touched.add(slot);
    }
    this.touched.delete(last);
  }

  private flush(everything: boolean): void {
    this.mesh.count = this.count;
    const matrices = this.mesh.instanceMatrix;
    const colors = this.mesh.instanceColor!;
    matrices.clearUpdateRanges();
    colors.clearUpdateRanges();
    if (!everything && this.touched.size <= MAX_UPLOAD_RANGES) {
      for (const slot of this.touched) {
        matrices.addUpdateRange(slot * 16, 16);
        colors.addUpdateRange(slot * 3, 3);
      }
    } else if (this.touched.size > 0) {
      let lo = Infinity;
      let hi = -Infinity;
      for (const slot of this.touched) {
        lo = Math.min(lo, slot);
        hi = Math.max(hi, slot);
      }
      matrices.addUpdateRange(lo * 16, (hi - lo + 1) * 16);
      colors.addUpdateRange(lo * 3, (hi - lo + 1) * 3);
    }
    if (this.touched.size > 0) {
      matrices.needsUpdate = true;
      colors.needsUpdate = true;
    }
    this.touched.clear();
  }

  private ensureCapacity(needed: number): void {
    if (needed <= this.capacity) return;
    let capacity = this.capacity;
    while (capacity < needed) capacity *= 2;
    this.replaceMesh(capacity);
  }

  /// A larger (or re-sized) mesh holding the current slots: the only full copy, on growth.
  private replaceMesh(capacity: number): void {
    const old = this.mesh;
    const keys = new Float64Array(capacity);
    keys.set(this.slotKeys.subarray(0, this.count));
    this.slotKeys = keys;
    this.mesh = this.makeMesh(capacity, this.resolutionM);
    this.mesh.instanceMatrix.array.set(old.instanceMatrix.array.subarray(0, this.count * 16));
    this.mesh.instanceColor!.array.set(old.instanceColor!.array.subarray(0, this.count * 3));
    for (let slot = 0; slot < this.count; ++slot) this.touched.add(slot);
    this.group.remove(old);
    old.geometry.dispose();
    (old.material as THREE.Material).dispose();
    old.dispose();
    this.group.add(this.mesh);
  }

  private makeMesh(capacity: number, resolutionM: number): THREE.InstancedMesh {
    const size = resolutionM * 0.96;
    const mesh = new THREE.InstancedMesh(new THREE.BoxGeometry(size, size, size), new THREE.MeshLambertMaterial(), capacity);
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    mesh.setColorAt(0, this.color.set(0xffffff));
    mesh.instanceColor!.setUsage(THREE.DynamicDrawUsage);
    mesh.count = 0;
    mesh.frustumCulled = false;
    mesh.name = 'voxels';
    return mesh;
  }
}
