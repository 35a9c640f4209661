/// The user marker p_u (mine, red: the handle I drag) and the other members' markers and head
/// poses (orange), from the Members frames. Frame I [m].
///
/// Mine must be found at a glance over any map: a saturated, self-lit red (the voxels' reds
/// near the ground are quieted, see height-colors.ts), a white ring with a dark rim around it
/// that always faces the viewer and is drawn over everything (no voxel is white, and it shows
/// through walls), pulsing slowly, and a thin line down to the ground ending in a ring, which
/// tells its height and where it stands.
import * as THREE from 'three';
import type { MemberView, Vec } from '../protocol/wire';
import { makeLabel } from './labels';

export const MARKER_RADIUS_M = 0.12;
/** My marker's colour (sRGB). */
export const MARKER_COLOR = 0xff1744;
/** The halo's diameter over the marker's. */
const HALO_SCALE = 2.6;
/** The halo's pulse period [ms] and depth (share of its size). */
const PULSE_MS = 1400;
const PULSE_DEPTH = 0.12;

interface Ghost {
  root: THREE.Group;
  marker: THREE.Mesh;
  head: THREE.Mesh;
}

/** A white ring with a dark rim on a transparent square: readable over light and dark alike. */
function haloTexture(): THREE.CanvasTexture {
  const size = 128;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const ctx = canvas.getContext('2d')!;
  const c = size / 2;
  ctx.lineWidth = 14;
  ctx.strokeStyle = 'rgba(0, 0, 0, 0.55)';
  ctx.beginPath();
  ctx.arc(c, c, c - 10, 0, Math.PI * 2);
  ctx.stroke();
  ctx.lineWidth = 7;
  ctx.strokeStyle = '#ffffff';
  ctx.beginPath();
  ctx.arc(c, c, c - 10, 0, Math.PI * 2);
  ctx.stroke();
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  return texture;
}

export class Markers {
  readonly group = new THREE.Group();
  readonly mine: THREE.Mesh;
  /** The ring around my marker (a sprite: it faces the viewer). */
  readonly halo: THREE.Sprite;
  private readonly drop: THREE.Mesh;
  private readonly foot: THREE.Mesh;
  private readonly mineMaterial: THREE.MeshStandardMaterial;
  private readonly ghosts = new Map<bigint, Ghost>();
  private readonly ghostMarker = new THREE.MeshBasicMaterial({ color: 0xff9800, transparent: true, opacity: 0.6 });
  private readonly ghostHead = new THREE.MeshStandardMaterial({ color: 0xffcc80 });

  constructor() {
    this.mineMaterial = new THREE.MeshStandardMaterial({ color: MARKER_COLOR, emissive: MARKER_COLOR, emissiveIntensity: 0.55, roughness: 0.35 });
    this.mine = new THREE.Mesh(new THREE.SphereGeometry(MARKER_RADIUS_M, 24, 16), this.mineMaterial);
    this.mine.name = 'user-marker';
    this.halo = new THREE.Sprite(new THREE.SpriteMaterial({ map: haloTexture(), depthTest: false, depthWrite: false, transparent: true }));
    this.halo.name = 'user-marker-halo';
    this.halo.renderOrder = 9;
    this.halo.scale.setScalar(MARKER_RADIUS_M * 2 * HALO_SCALE);
    // The line to the ground: a unit cylinder along -z from the marker, stretched to its height.
    const dropGeometry = new THREE.CylinderGeometry(0.008, 0.008, 1, 6);
    dropGeometry.rotateX(Math.PI / 2);
    dropGeometry.translate(0, 0, -0.5);
    this.drop = new THREE.Mesh(dropGeometry, new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.7, depthWrite: false }));
    this.foot = new THREE.Mesh(
      new THREE.RingGeometry(MARKER_RADIUS_M * 0.8, MARKER_RADIUS_M * 1.15, 32),
      new THREE.MeshBasicMaterial({ color: MARKER_COLOR, transparent: true, opacity: 0.9, depthWrite: false, side: THREE.DoubleSide }),
    );
    this.mine.add(this.halo, this.drop, this.foot);
    this.group.add(this.mine);
  }

  /// Shows my marker at p [m], or at the barycentre (waiting to be grabbed) when null.
  place(marker: Vec | null, barycenter: Vec): void {
    const p = marker ?? barycenter;
    this.mine.position.set(p.x, p.y, p.z);
    this.mineMaterial.opacity = marker ? 1 : 0.55;
    this.mineMaterial.transparent = !marker;
    // Down to the ground (z = 0 of frame I), just above it; none below it.
    const height = Math.max(0, p.z - MARKER_RADIUS_M);
    this.drop.visible = this.foot.visible = p.z > MARKER_RADIUS_M;
    this.drop.position.z = -MARKER_RADIUS_M;
    this.drop.scale.set(1, 1, Math.max(height, 1e-3));
    this.foot.position.z = 0.01 - p.z;
  }

  /// The halo's slow pulse; called every frame with the frame's time [ms].
  animate(timeMs: number): void {
    const pulse = 1 + PULSE_DEPTH * Math.sin((timeMs / PULSE_MS) * Math.PI * 2);
    this.halo.scale.setScalar(MARKER_RADIUS_M * 2 * HALO_SCALE * pulse);
  }

  /// My marker shown or not (a replay has no marker of mine).
  set mineShown(shown: boolean) {
    this.mine.visible = shown;
  }

  get mineShown(): boolean {
    return this.mine.visible;
  }

  /// How many other members' markers are shown.
  visibleMarkers(): number {
    let n = 0;
    for (const g of this.ghosts.values()) if (g.marker.visible) n++;
    return n;
  }

  /// The other members (never me).
  members(members: MemberView[], me: bigint | null): number {
    const seen = new Set<bigint>();
    for (const m of members) {
      if (m.memberId === me) continue;
      seen.add(m.memberId);
      const ghost = this.ghosts.get(m.memberId) ?? this.createGhost(m);
      ghost.marker.visible = m.marker !== null;
      if (m.marker) ghost.marker.position.set(m.marker.x, m.marker.y, m.marker.z);
      ghost.head.visible = m.head !== null;
      if (m.head) {
        ghost.head.position.set(m.head.position.x, m.head.position.y, m.head.position.z);
        ghost.head.quaternion.set(m.head.orientation.x, m.head.orientation.y, m.head.orientation.z, m.head.orientation.w);
      }
    }
    for (const [id, ghost] of this.ghosts)
      if (!seen.has(id)) {
        this.group.remove(ghost.root);
        this.ghosts.delete(id);
      }
    return this.ghosts.size;
  }

  private createGhost(m: MemberView): Ghost {
    const root = new THREE.Group();
    const marker = new THREE.Mesh(new THREE.SphereGeometry(MARKER_RADIUS_M * 0.8, 16, 12), this.ghostMarker);
    const label = makeLabel(m.name || `member ${m.memberId}`, '#ffcc80', 0.12);
    label.position.set(0, 0, 0.2);
    marker.add(label);
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.08, 0.2, 12), this.ghostHead);
    root.add(marker, head);
    this.group.add(root);
    const ghost = { root, marker, head };
    this.ghosts.set(m.memberId, ghost);
    return ghost;
  }
}
