/// The HUD inside the headset: a small panel on the left controller with my role, who holds
/// control, a pending takeover request (A grants it, B denies it) and the connection; in a
/// replay, the recording, where it stands and the session time instead. Drawn
/// on a canvas texture, redrawn only when its text changes.
import * as THREE from 'three';

const WIDTH_PX = 512;
const HEIGHT_PX = 200;
/// The panel's size in frame V [m].
const WIDTH_M = 0.2;

export class XrPanel {
  readonly mesh: THREE.Mesh;
  private readonly canvas = document.createElement('canvas');
  private readonly texture: THREE.CanvasTexture;
  text: string[] = [];

  constructor() {
    this.canvas.width = WIDTH_PX;
    this.canvas.height = HEIGHT_PX;
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.texture.colorSpace = THREE.SRGBColorSpace;
    this.mesh = new THREE.Mesh(
      new THREE.PlaneGeometry(WIDTH_M, (WIDTH_M * HEIGHT_PX) / WIDTH_PX),
      new THREE.MeshBasicMaterial({ map: this.texture, transparent: true, depthTest: false }),
    );
    this.mesh.renderOrder = 20;
    // Above the controller, tilted toward the eyes.
    this.mesh.position.set(0, 0.08, -0.05);
    this.mesh.rotation.x = -0.6;
    this.show(['FlockXR']);
  }

  show(lines: string[]): void {
    if (lines.join('\n') === this.text.join('\n')) return;
    this.text = lines;
    const ctx = this.canvas.getContext('2d')!;
    ctx.clearRect(0, 0, WIDTH_PX, HEIGHT_PX);
    ctx.fillStyle = 'rgba(16, 24, 32, 0.85)';
    ctx.fillRect(0, 0, WIDTH_PX, HEIGHT_PX);
    ctx.textBaseline = 'top';
    lines.forEach((line, i) => {
      const text = line.replace(/^!/, '');
      // A long line (a recording's file name) gets a smaller font rather than being cut off.
      let px = 30;
      ctx.font = `600 ${px}px system-ui, sans-serif`;
      while (px > 16 && ctx.measureText(text).width > WIDTH_PX - 32) ctx.font = `600 ${--px}px system-ui, sans-serif`;
      ctx.fillStyle = i === 0 ? '#ffffff' : line.startsWith('!') ? '#ffcc80' : '#cfd8dc';
      ctx.fillText(text, 16, 12 + i * 38, WIDTH_PX - 32);
    });
    this.texture.needsUpdate = true;
  }
}
