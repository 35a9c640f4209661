/// The stage: renderer, camera, lights, and the group `inertial` that holds everything in the
/// server's frame I (z up) under T_V^I, with the ground plane and its 1 m grid.
import * as THREE from 'three';
import { applyAlignment, type Alignment } from './alignment';

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera: THREE.PerspectiveCamera;
  /// Everything in frame I lives under this group.
  readonly inertial = new THREE.Group();
  /// The ground z = 0 of frame I, for picking goals and drag planes.
  readonly ground: THREE.Mesh;

  constructor(container: HTMLElement, alignment: Alignment, antialias = true) {
    // The test build keeps the last frame readable (screenshots, pixel checks); production
    // lets the browser discard it, which is cheaper.
    this.renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer: __FLOCKXR_TEST_BUILD__ });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setSize(container.clientWidth || window.innerWidth, container.clientHeight || window.innerHeight);
    this.renderer.xr.enabled = true;
    this.renderer.xr.setReferenceSpaceType('local-floor');
    container.appendChild(this.renderer.domElement);

    this.scene.background = new THREE.Color(0x101820);
    this.camera = new THREE.PerspectiveCamera(60, window.innerWidth / window.innerHeight, 0.05, 200);
    this.camera.position.set(-4, 6, 6);
    this.scene.add(new THREE.HemisphereLight(0xddeeff, 0x202020, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(5, 10, 3);
    this.scene.add(sun);

    applyAlignment(this.inertial, alignment);
    this.scene.add(this.inertial);
    this.ground = new THREE.Mesh(
      new THREE.PlaneGeometry(60, 60),
      new THREE.MeshBasicMaterial({ color: 0x1c2a33 }),
    );
    this.ground.name = 'ground';
    this.inertial.add(this.ground);
    const grid = new THREE.GridHelper(60, 60, 0x4a6572, 0x2e3f47);
    grid.rotation.x = Math.PI / 2;
    grid.position.z = 0.002;
    this.inertial.add(grid);
    const axes = new THREE.AxesHelper(0.5);
    axes.position.z = 0.004;
    this.inertial.add(axes);

    window.addEventListener('resize', () => this.resize());
  }

  setAlignment(alignment: Alignment): void {
    applyAlignment(this.inertial, alignment);
  }

  /// A point of frame V (the world of three.js) in frame I.
  toInertial(world: THREE.Vector3): THREE.Vector3 {
    this.inertial.updateMatrixWorld();
    return this.inertial.worldToLocal(world.clone());
  }

  /// A point of frame I in frame V.
  toWorld(inertial: THREE.Vector3): THREE.Vector3 {
    this.inertial.updateMatrixWorld();
    return this.inertial.localToWorld(inertial.clone());
  }

  private resize(): void {
    if (this.renderer.xr.isPresenting) return;
    this.camera.aspect = window.innerWidth / window.innerHeight;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(window.innerWidth, window.innerHeight);
  }
}
