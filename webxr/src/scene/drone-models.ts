/// The drones: a small quadrotor model per drone id with its id above it, placed from each
/// TeamState (position, yaw); a lost drone is drawn grey and see-through.
import * as THREE from 'three';
import type { DroneView } from '../protocol/wire';
import { makeLabel } from './labels';

const ARM_M = 0.17;
const ROTOR_M = 0.08;

function makeQuadrotor(): { model: THREE.Group; paint: THREE.MeshStandardMaterial[] } {
  const body = new THREE.MeshStandardMaterial({ color: 0x263238, metalness: 0.3, roughness: 0.6 });
  const rotor = new THREE.MeshStandardMaterial({ color: 0x4fc3f7, transparent: true, opacity: 0.8 });
  const front = new THREE.MeshStandardMaterial({ color: 0xffb300 });
  const model = new THREE.Group();
  model.add(new THREE.Mesh(new THREE.BoxGeometry(0.12, 0.08, 0.05), body));
  for (let i = 0; i < 4; ++i) {
    const angle = Math.PI / 4 + (i * Math.PI) / 2;
    const arm = new THREE.Mesh(new THREE.BoxGeometry(ARM_M * 2, 0.018, 0.012), body);
    arm.rotation.z = angle;
    model.add(arm);
    const disc = new THREE.Mesh(new THREE.CylinderGeometry(ROTOR_M, ROTOR_M, 0.006, 20), rotor);
    disc.rotation.x = Math.PI / 2;
    disc.position.set(Math.cos(angle) * ARM_M * 1.4, Math.sin(angle) * ARM_M * 1.4, 0.03);
    model.add(disc);
  }
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.025, 0.07, 12), front);
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = 0.09;
  model.add(nose);
  return { model, paint: [body, rotor, front] };
}

interface DroneModel {
  root: THREE.Group;
  paint: THREE.MeshStandardMaterial[];
  lost: boolean;
}

export class DroneModels {
  readonly group = new THREE.Group();
  private readonly models = new Map<string, DroneModel>();

  get ids(): string[] {
    return [...this.models.keys()];
  }

  /// Places every drone of one TeamState; drones no longer in it are removed.
  update(drones: DroneView[]): void {
    const seen = new Set<string>();
    for (const d of drones) {
      seen.add(d.id);
      const model = this.models.get(d.id) ?? this.create(d.id);
      model.root.position.set(d.position.x, d.position.y, d.position.z);
      model.root.rotation.set(0, 0, d.yawRad);
      if (model.lost !== d.lost) this.paintLost(model, d.lost);
    }
    for (const [id, model] of this.models)
      if (!seen.has(id)) {
        this.group.remove(model.root);
        this.models.delete(id);
      }
  }

  /// Where each drone is drawn [m, frame I], in id order (the tests compare it with TeamState).
  positions(): { id: string; x: number; y: number; z: number }[] {
    return [...this.models.entries()]
      .sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0))
      .map(([id, m]) => ({ id, x: m.root.position.x, y: m.root.position.y, z: m.root.position.z }));
  }

  lostCount(): number {
    let n = 0;
    for (const m of this.models.values()) if (m.lost) n++;
    return n;
  }

  private create(id: string): DroneModel {
    const { model, paint } = makeQuadrotor();
    const root = new THREE.Group();
    root.name = `drone:${id}`;
    root.add(model);
    const label = makeLabel(id);
    label.position.set(0, 0, 0.25);
    root.add(label);
    this.group.add(root);
    const entry = { root, paint, lost: false };
    this.models.set(id, entry);
    return entry;
  }

  private paintLost(model: DroneModel, lost: boolean): void {
    model.lost = lost;
    for (const m of model.paint) {
      m.transparent = true;
      m.opacity = lost ? 0.3 : 1;
      m.emissive.set(lost ? 0x444444 : 0x000000);
      m.needsUpdate = true;
    }
  }
}
