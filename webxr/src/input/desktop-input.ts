/// Desktop mode: an orbit camera; drag the red marker with the mouse (on the horizontal plane
/// through it; with Shift held, up and down on a vertical plane facing the camera); in goal
/// mode a click on the ground sets the final goal at the team's flight height.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { ControlSession } from '../session/control';
import type { Stage } from '../scene/stage';
import type { Vec } from '../protocol/wire';
import { MarkerDrag } from './marker-drag';

/// A click that moves the pointer less than this is a click, not a drag [px].
const CLICK_SLOP_PX = 5;

export interface DesktopHooks {
  /// The marker's handle (in frame I under the stage's inertial group).
  handle: THREE.Object3D;
  barycenter: () => Vec;
  note: (text: string) => void;
}

export class DesktopInput {
  readonly orbit: OrbitControls;
  readonly drag = new MarkerDrag();
  goalMode = false;
  private readonly raycaster = new THREE.Raycaster();
  private readonly plane = new THREE.Plane();
  private down: { x: number; y: number } | null = null;

  constructor(
    private readonly stage: Stage,
    private readonly session: ControlSession,
    private readonly hooks: DesktopHooks,
  ) {
    const canvas = stage.renderer.domElement;
    this.orbit = new OrbitControls(stage.camera, canvas);
    this.orbit.target.set(2.5, 1, 0);
    this.orbit.enableDamping = true;
    this.orbit.update();
    canvas.addEventListener('pointerdown', (e) => this.pointerDown(e), { capture: true });
    canvas.addEventListener('pointermove', (e) => this.pointerMove(e));
    canvas.addEventListener('pointerup', (e) => this.pointerUp(e));
  }

  update(): void {
    this.orbit.update();
  }

  private ray(e: PointerEvent): THREE.Ray {
    const rect = this.stage.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.stage.camera);
    return this.raycaster.ray;
  }

  private pointerDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    this.down = { x: e.clientX, y: e.clientY };
    this.ray(e);
    // A hidden marker (a replay has none) is never grabbed: the raycaster does not skip hidden objects.
    if (this.goalMode || !this.hooks.handle.visible || this.raycaster.intersectObject(this.hooks.handle, false).length === 0) return;
    if (!this.session.canCommand) return this.hooks.note('Spectators watch: the marker moves for operators and admins.');
    if (!this.session.iHold) return this.hooks.note('Take control first: the marker moves the team only for the holder.');
    const handleWorld = this.hooks.handle.getWorldPosition(new THREE.Vector3());
    const normal = e.shiftKey
      ? this.stage.camera.getWorldDirection(new THREE.Vector3()).setY(0).normalize().negate()
      : new THREE.Vector3(0, 1, 0);
    this.plane.setFromNormalAndCoplanarPoint(normal, handleWorld);
    this.orbit.enabled = false;
    this.stage.renderer.domElement.setPointerCapture(e.pointerId);
    const p = this.stage.toInertial(handleWorld);
    this.drag.begin({ x: p.x, y: p.y, z: p.z }, performance.now());
  }

  private pointerMove(e: PointerEvent): void {
    if (!this.drag.active) return;
    const hit = this.ray(e).intersectPlane(this.plane, new THREE.Vector3());
    if (!hit) return;
    const p = this.stage.toInertial(hit);
    const now = performance.now();
    const sent = this.drag.move({ x: p.x, y: p.y, z: p.z }, now);
    this.session.moveMarker(sent, this.drag.velocity, now);
  }

  private pointerUp(e: PointerEvent): void {
    const wasClick = this.down !== null && Math.hypot(e.clientX - this.down.x, e.clientY - this.down.y) < CLICK_SLOP_PX;
    this.down = null;
    if (this.drag.active) {
      this.drag.end();
      this.orbit.enabled = true;
      this.session.dropMarker(performance.now());
      return;
    }
    if (this.goalMode && wasClick) this.pickGoal(e);
  }

  private pickGoal(e: PointerEvent): void {
    const hits = this.ray(e) && this.raycaster.intersectObject(this.stage.ground, false);
    if (hits.length === 0) return this.hooks.note('Click on the ground to set the goal.');
    const p = this.stage.toInertial(hits[0].point);
    const z = Math.max(0.5, this.hooks.barycenter().z);
    if (this.session.setGoal({ x: p.x, y: p.y, z })) {
      this.goalMode = false;
      this.hooks.note(`Goal set at (${p.x.toFixed(1)}, ${p.y.toFixed(1)}, ${z.toFixed(1)}) m.`);
    } else this.hooks.note('Take control first: only the holder sets the goal.');
  }
}
