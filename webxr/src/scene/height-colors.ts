/// The voxels' colour by height: red (low) -> green -> purple (high), as in the paper's Fig. 2,
/// with the ground band quieted: near z_min the colour loses most of its saturation and part of
/// its lightness (a dull brown-grey floor), fading to the full colour by GROUND_BAND_M above it.
/// The floor is most of a map's voxels and says least; the obstacles above it, the drones, the
/// plan and the marker are what a viewer looks for.
import * as THREE from 'three';

const LOW = new THREE.Color(0xe53935);
const MID = new THREE.Color(0x43a047);
const HIGH = new THREE.Color(0x8e24aa);

/** Above z_min by this much [m] a voxel has its full colour; below, it is quieted. */
export const GROUND_BAND_M = 0.6;
/** At z_min: the share of saturation and of lightness taken away. */
const GROUND_DESATURATE = 0.85;
const GROUND_DARKEN = 0.45;

const hsl = { h: 0, s: 0, l: 0 };

/// Colour of a voxel at height z [m] in a band [zMin, zMax] [m]; outside, the band's ends.
export function heightColor(z: number, zMin: number, zMax: number, out: THREE.Color): THREE.Color {
  const t = zMax > zMin ? Math.min(1, Math.max(0, (z - zMin) / (zMax - zMin))) : 0.5;
  if (t < 0.5) out.copy(LOW).lerp(MID, t * 2);
  else out.copy(MID).lerp(HIGH, (t - 0.5) * 2);
  const ground = Math.min(1, Math.max(0, 1 - (z - zMin) / GROUND_BAND_M));
  if (ground > 0) {
    // In sRGB, where lightness is closer to what the eye sees than in the linear working space.
    out.getHSL(hsl, THREE.SRGBColorSpace);
    out.setHSL(hsl.h, hsl.s * (1 - GROUND_DESATURATE * ground), hsl.l * (1 - GROUND_DARKEN * ground), THREE.SRGBColorSpace);
  }
  return out;
}
