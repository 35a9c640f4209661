/// Text that always faces the viewer (a sprite with a canvas texture), for ids and names.
import * as THREE from 'three';

/// A label `heightM` tall [m] in the scene.
export function makeLabel(text: string, color = '#ffffff', heightM = 0.18): THREE.Sprite {
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d')!;
  const fontPx = 48;
  context.font = `600 ${fontPx}px system-ui, sans-serif`;
  const width = Math.ceil(context.measureText(text).width) + 24;
  canvas.width = width;
  canvas.height = fontPx + 20;
  context.font = `600 ${fontPx}px system-ui, sans-serif`;
  context.fillStyle = 'rgba(0, 0, 0, 0.55)';
  context.fillRect(0, 0, canvas.width, canvas.height);
  context.fillStyle = color;
  context.textBaseline = 'middle';
  context.fillText(text, 12, canvas.height / 2);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set((heightM * canvas.width) / canvas.height, heightM, 1);
  sprite.renderOrder = 10;
  return sprite;
}
