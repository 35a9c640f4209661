/// T_V^I: where the server's inertial frame I (metres, z up) sits in the viewer's frame V
/// (three.js and WebXR: metres, y up). Every object of the scene lives under one group whose
/// matrix is this transform, so the scene code speaks I and only this file knows V.
import * as THREE from 'three';

export interface Alignment {
  /// I's origin in V [m].
  translation: THREE.Vector3;
  /// Rotation of I about V's vertical axis [rad].
  yawRad: number;
  /// Scale from I to V (1: life size; 0.1: a table-top team in VR).
  scale: number;
}

export const identityAlignment = (): Alignment => ({ translation: new THREE.Vector3(), yawRad: 0, scale: 1 });

/// Reads `align=tx,ty,tz,yawDeg,scale` (V metres, degrees); a malformed value is refused with
/// the reason and the default kept.
export function parseAlignment(text: string | null, fallback: Alignment): { alignment: Alignment; error: string | null } {
  if (!text) return { alignment: fallback, error: null };
  const parts = text.split(',').map(Number);
  if (parts.length !== 5 || parts.some((v) => !Number.isFinite(v)))
    return { alignment: fallback, error: `align="${text}" is not tx,ty,tz,yawDeg,scale (5 numbers)` };
  if (parts[4] <= 0 || parts[4] > 100) return { alignment: fallback, error: `align scale ${parts[4]} is outside (0, 100]` };
  return {
    alignment: { translation: new THREE.Vector3(parts[0], parts[1], parts[2]), yawRad: (parts[3] * Math.PI) / 180, scale: parts[4] },
    error: null,
  };
}

/// The matrix of T_V^I: V <- I, z-up turned y-up, then yaw, scale and translation.
export function alignmentMatrix(a: Alignment): THREE.Matrix4 {
  const zUpToYUp = new THREE.Matrix4().makeRotationX(-Math.PI / 2);
  const yaw = new THREE.Matrix4().makeRotationY(a.yawRad);
  const scale = new THREE.Matrix4().makeScale(a.scale, a.scale, a.scale);
  const translate = new THREE.Matrix4().makeTranslation(a.translation.x, a.translation.y, a.translation.z);
  return translate.multiply(scale).multiply(yaw).multiply(zUpToYUp);
}

/// Applies T_V^I to the group that holds the scene in frame I.
export function applyAlignment(group: THREE.Object3D, a: Alignment): void {
  group.matrixAutoUpdate = false;
  group.matrix.copy(alignmentMatrix(a));
  group.matrixWorldNeedsUpdate = true;
}

/// The immersive default when no `align` is given: life size, the team's barycentre `p_bar`
/// [m, frame I] `aheadM` in front of the viewer (V's -z) at its own height, I's x pointing right.
export function inFrontOf(p_bar: { x: number; y: number }, aheadM = 1.5): Alignment {
  // V = (x_I + t_x, z_I, -y_I + t_z): p_bar lands at (0, z, -aheadM).
  return { translation: new THREE.Vector3(-p_bar.x, 0, p_bar.y - aheadM), yawRad: 0, scale: 1 };
}
