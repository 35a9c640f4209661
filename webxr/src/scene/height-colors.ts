/// The voxels' colour by height: red (low) -> green -> purple (high), as in the paper's Fig. 2.
import * as THREE from 'three';

const LOW = new THREE.Color(0xe53935);
const MID = new THREE.Color(0x43a047);
const HIGH = new THREE.Color(0x8e24aa);

/// Colour of a voxel at height z [m] in a band [zMin, zMax] [m]; outside, the band's ends.
export function heightColor(z: number, zMin: number, zMax: number, out: THREE.Color): THREE.Color {
  const t = zMax > zMin ? Math.min(1, Math.max(0, (z - zMin) / (zMax - zMin))) : 0.5;
  return t < 0.5 ? out.copy(LOW).lerp(MID, t * 2) : out.copy(MID).lerp(HIGH, (t - 0.5) * 2);
}
