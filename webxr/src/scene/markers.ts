/// The user marker p_u (mine, red: the handle I drag) and the other members' markers and head
/// poses (orange), from the Members frames. Frame I [m].
import * as THREE from 'three';
import type { MemberView, Vec } from '../protocol/wire';
import { makeLabel } from './labels';

export const MARKER_RADIUS_M = 0.12;

interface Ghost {
  root: THREE.Group;
  marker: THREE.Mesh;
  head: THREE.Mesh;
}

export class Markers {
  readonly group = new THREE.Group();
  readonly mine: THREE.Mesh;
  private readonly ghosts = new Map<bigint, Ghost>();
  private readonly ghostMarker = new THREE.MeshBasicMaterial({ color: 0xff9800, transparent: true, opacity: 0.6 });
  private readonly ghostHead = new THREE.MeshStandardMaterial({ color: 0xffcc80 });

  constructor() {
    this.mine = new THREE.Mesh(new THREE.SphereGeometry(MARKER_RADIUS_M, 24, 16), new THREE.MeshStandardMaterial({ color: 0xff1744, emissive: 0x550000 }));
    this.mine.name = 'user-marker';
    this.group.add(this.mine);
  }

  /// Shows my marker at p [m], or at the barycentre (waiting to be grabbed) when null.
  place(marker: Vec | null, barycenter: Vec): void {
    const p = marker ?? barycenter;
    this.mine.position.set(p.x, p.y, p.z);
    (this.mine.material as THREE.MeshStandardMaterial).opacity = marker ? 1 : 0.55;
    (this.mine.material as THREE.MeshStandardMaterial).transparent = !marker;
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
