/// What the browser tests and the benchmark read and drive: `window.__flockxr`. A scene
/// summary (with the replay's status and the drones as drawn and as last received), screen
/// positions of scene objects (for real mouse drags), the marker's position in the XR reference
/// space (for an emulated controller), the scene's colours, and the frame-time statistics.
import * as THREE from 'three';
import { decodeServerFrame } from './protocol/wire';
import { heightColor } from './scene/height-colors';
import { MARKER_COLOR, type Markers } from './scene/markers';
import type { Stage } from './scene/stage';
import type { TeamOverlays } from './scene/team-overlays';
import type { ControlSession } from './session/control';
import type { FrameStats } from './ui/frame-stats';

export interface TestHookSources {
  stage: Stage;
  markers: Markers;
  overlays: TeamOverlays;
  session: ControlSession;
  frames: FrameStats;
  controllers: () => number[][];
  summary: () => Record<string, unknown>;
}

export function installTestHooks(s: TestHookSources): void {
  const objects: Record<string, () => THREE.Object3D> = {
    marker: () => s.markers.mine,
    barycenter: () => s.overlays.barycenter,
    goal: () => s.overlays.goal,
  };
  const screenOfWorld = (world: THREE.Vector3): { x: number; y: number } => {
    const ndc = world.project(s.stage.camera);
    const rect = s.stage.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((ndc.x + 1) / 2) * rect.width, y: rect.top + ((1 - ndc.y) / 2) * rect.height };
  };
  (window as unknown as { __flockxr: unknown }).__flockxr = {
    summary: s.summary,
    /// Page coordinates [px] of a named object.
    screenOf: (name: string) => screenOfWorld(objects[name]().getWorldPosition(new THREE.Vector3())),
    /// Page coordinates [px] of a point of frame I [m].
    screenOfInertial: (x: number, y: number, z: number) => screenOfWorld(s.stage.toWorld(new THREE.Vector3(x, y, z))),
    /// A named object's position in frame V (the XR reference space) [m].
    worldOf: (name: string) => objects[name]().getWorldPosition(new THREE.Vector3()).toArray(),
    /// The XR controllers' positions in frame V [m].
    controllers: s.controllers,
    /// Decodes bytes as the connection does: what a bad frame gives (it is skipped, never thrown).
    decodeFrame: (bytes: number[]) => {
      const d = decodeServerFrame(new Uint8Array(bytes));
      return d.ok ? { ok: true, kind: d.event.kind } : { ok: false, reason: d.reason };
    },
    /// The voxels' colours (sRGB hex) at heights zs [m] in the page's colour band (0 to 3 m), and my marker's.
    heightColors: (zs: number[]) => zs.map((z) => `#${heightColor(z, 0, 3, new THREE.Color()).getHexString()}`),
    markerColor: () => `#${new THREE.Color(MARKER_COLOR).getHexString()}`,
    /// My marker's radius on screen [px] (from its centre to its top, projected).
    markerScreenRadius: () => {
      const centre = s.markers.mine.getWorldPosition(new THREE.Vector3());
      const top = s.markers.mine.localToWorld(new THREE.Vector3(0, 0, (s.markers.mine.geometry as THREE.SphereGeometry).parameters.radius));
      const a = screenOfWorld(centre.clone());
      const b = screenOfWorld(top);
      return Math.hypot(a.x - b.x, a.y - b.y);
    },
    take: () => s.session.take(),
    release: () => s.session.release(),
    frameStats: () => s.frames.summary(),
    /// Renders the scene `n` times, each to completion (gl.finish): ms per frame, and what one
    /// frame draws.
    timeRender: (n: number) => {
      const gl = s.stage.renderer.getContext();
      const t0 = performance.now();
      for (let i = 0; i < n; ++i) {
        s.stage.renderer.render(s.stage.scene, s.stage.camera);
        gl.finish();
      }
      const info = s.stage.renderer.info.render;
      return { msPerFrame: (performance.now() - t0) / n, calls: info.calls, triangles: info.triangles };
    },
    resetFrameStats: () => s.frames.reset(),
  };
}
