/// Immersive mode (as three.js's webxr_xr_dragging): a controller's squeeze or trigger near the
/// marker grabs it and drags it with the controller; letting go leaves it there. Grabbing
/// without holding control asks for it (acquire when free, a takeover request otherwise), so
/// control can be taken without leaving VR.
import * as THREE from 'three';
import type { ControlSession } from '../session/control';
import type { Stage } from '../scene/stage';
import type { XrPanel } from '../ui/xr-panel';
import { MarkerDrag } from './marker-drag';

/// xr-standard gamepad buttons of a Quest controller: A/X and B/Y.
const BUTTON_PRIMARY = 4;
const BUTTON_SECONDARY = 5;

/// How near the controller must be to the marker to grab it [m, frame V].
const GRAB_RADIUS_M = 0.35;

export class XrInput {
  readonly drag = new MarkerDrag();
  grabs = 0;
  /// Controllers the session reports connected.
  connected = 0;
  private holder: THREE.Object3D | null = null;
  /// Marker minus controller at grab time [m, frame V].
  private readonly offset = new THREE.Vector3();
  private readonly controllers: THREE.Object3D[] = [];
  private readonly pressed = new Map<Gamepad, boolean[]>();

  constructor(
    private readonly stage: Stage,
    private readonly session: ControlSession,
    private readonly handle: THREE.Object3D,
    private readonly note: (text: string) => void,
    panel: XrPanel,
    /// A press of A/X ('primary') or B/Y ('secondary') on any controller.
    private readonly onButton: (button: 'primary' | 'secondary') => void,
  ) {
    for (let i = 0; i < 2; ++i) {
      const controller = stage.renderer.xr.getController(i);
      controller.add(this.makeRay());
      controller.addEventListener('connected', (event) => {
        this.connected++;
        // The panel rides on the left hand (or on the first controller when none is left).
        const left = (event as unknown as { data?: XRInputSource }).data?.handedness === 'left';
        if (left || !panel.mesh.parent) controller.add(panel.mesh);
      });
      controller.addEventListener('disconnected', () => (this.connected = Math.max(0, this.connected - 1)));
      for (const start of ['squeezestart', 'selectstart'] as const) controller.addEventListener(start, () => this.grab(controller));
      for (const end of ['squeezeend', 'selectend'] as const) controller.addEventListener(end, () => this.release(controller));
      stage.scene.add(controller);
      this.controllers.push(controller);
    }
  }

  /// Where the controllers are [m, frame V] (for the tests and the HUD).
  controllerPositions(): number[][] {
    return this.controllers.map((c) => c.getWorldPosition(new THREE.Vector3()).toArray());
  }

  /// Each XR frame: buttons, and the grabbed marker follows its controller.
  update(nowMs: number): void {
    this.pollButtons();
    if (!this.holder) return;
    const world = this.holder.getWorldPosition(new THREE.Vector3()).add(this.offset);
    const p = this.stage.toInertial(world);
    const sent = this.drag.move({ x: p.x, y: p.y, z: p.z }, nowMs);
    this.session.moveMarker(sent, this.drag.velocity, nowMs);
  }

  private grab(controller: THREE.Object3D): void {
    // A hidden marker (a replay has none) is never grabbed.
    if (this.holder || !this.handle.visible) return;
    const at = controller.getWorldPosition(new THREE.Vector3());
    const marker = this.handle.getWorldPosition(new THREE.Vector3());
    if (at.distanceTo(marker) > GRAB_RADIUS_M) return;
    if (!this.session.canCommand) return this.note('Spectators watch: the marker moves for operators and admins.');
    if (!this.session.iHold) {
      this.session.take();
      return this.note('Asked for control: grab the marker again once you hold it.');
    }
    this.holder = controller;
    this.offset.copy(marker).sub(at);
    const p = this.stage.toInertial(marker);
    this.drag.begin({ x: p.x, y: p.y, z: p.z }, performance.now());
    this.grabs++;
  }

  private release(controller: THREE.Object3D): void {
    if (this.holder !== controller) return;
    this.holder = null;
    this.drag.end();
    this.session.dropMarker(performance.now());
  }

  private pollButtons(): void {
    const sources = this.stage.renderer.xr.getSession()?.inputSources ?? [];
    for (const source of sources) {
      const pad = source.gamepad;
      if (!pad) continue;
      const before = this.pressed.get(pad) ?? [];
      const now = pad.buttons.map((b) => b.pressed);
      if (now[BUTTON_PRIMARY] && !before[BUTTON_PRIMARY]) this.onButton('primary');
      if (now[BUTTON_SECONDARY] && !before[BUTTON_SECONDARY]) this.onButton('secondary');
      this.pressed.set(pad, now);
    }
  }

  private makeRay(): THREE.Line {
    const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -0.3)]);
    return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0xffffff }));
  }
}
