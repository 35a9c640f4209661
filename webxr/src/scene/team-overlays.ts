/// What the team's state shows besides the drones: the planned path as a pink stroke, the
/// barycentre p_bar, the migration point p_c, the commanded positions p_c,i, the final goal G
/// and the user force F_usr as an arrow from the barycentre. All in frame I [m].
import * as THREE from 'three';
import type { Vec } from '../protocol/wire';

const PLAN_COLOR = 0xff4fa3;
/// Arrow length per newton of user force [m/N].
const FORCE_SCALE_M_PER_N = 0.12;

const v3 = (v: Vec): THREE.Vector3 => new THREE.Vector3(v.x, v.y, v.z);

export class TeamOverlays {
  readonly group = new THREE.Group();
  readonly barycenter: THREE.Mesh;
  readonly migrationPoint: THREE.Mesh;
  readonly goal: THREE.Group;
  private plan: THREE.Mesh | null = null;
  private readonly planMaterial = new THREE.MeshBasicMaterial({ color: PLAN_COLOR });
  private readonly commanded: THREE.InstancedMesh;
  private readonly force: THREE.ArrowHelper;
  planPoints = 0;
  forceN = 0;

  constructor() {
    this.barycenter = new THREE.Mesh(new THREE.SphereGeometry(0.06, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    this.barycenter.name = 'barycenter';
    this.migrationPoint = new THREE.Mesh(
      new THREE.TorusGeometry(0.12, 0.015, 8, 32),
      new THREE.MeshBasicMaterial({ color: 0x00e5ff }),
    );
    this.migrationPoint.name = 'migration-point';
    this.commanded = new THREE.InstancedMesh(new THREE.SphereGeometry(0.03, 8, 6), new THREE.MeshBasicMaterial({ color: 0x80deea }), 64);
    this.commanded.count = 0;
    this.commanded.frustumCulled = false;
    this.force = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.001, 0xffeb3b, 0.08, 0.05);
    this.force.visible = false;
    this.goal = new THREE.Group();
    const pole = new THREE.Mesh(new THREE.CylinderGeometry(0.015, 0.015, 1, 8), new THREE.MeshBasicMaterial({ color: 0x66bb6a }));
    pole.rotation.x = Math.PI / 2;
    pole.position.z = -0.5;
    const flag = new THREE.Mesh(new THREE.SphereGeometry(0.1, 16, 12), new THREE.MeshBasicMaterial({ color: 0x66bb6a }));
    this.goal.add(pole, flag);
    this.goal.visible = false;
    this.goal.name = 'goal';
    this.group.add(this.barycenter, this.migrationPoint, this.commanded, this.force, this.goal);
  }

  team(barycenter: Vec, migrationPoint: Vec, userForce: Vec, commanded: Vec[]): void {
    this.barycenter.visible = this.migrationPoint.visible = true;
    this.barycenter.position.set(barycenter.x, barycenter.y, barycenter.z);
    this.migrationPoint.position.set(migrationPoint.x, migrationPoint.y, migrationPoint.z);
    const matrix = new THREE.Matrix4();
    this.commanded.count = Math.min(commanded.length, 64);
    for (let i = 0; i < this.commanded.count; ++i) this.commanded.setMatrixAt(i, matrix.makeTranslation(commanded[i].x, commanded[i].y, commanded[i].z));
    this.commanded.instanceMatrix.needsUpdate = true;
    const f = v3(userForce);
    this.forceN = f.length();
    this.force.visible = this.forceN > 0.05;
    if (this.force.visible) {
      this.force.position.copy(this.barycenter.position);
      this.force.setDirection(f.clone().normalize());
      this.force.setLength(Math.max(0.1, this.forceN * FORCE_SCALE_M_PER_N), 0.08, 0.05);
    }
  }

  /// The plan as a tube through its samples (rebuilt per plan: plans arrive every ~2 s).
  path(points: Vec[]): void {
    if (this.plan) {
      this.group.remove(this.plan);
      this.plan.geometry.dispose();
      this.plan = null;
    }
    this.planPoints = points.length;
    if (points.length < 2) return;
    const curve = new THREE.CatmullRomCurve3(points.map(v3));
    this.plan = new THREE.Mesh(new THREE.TubeGeometry(curve, Math.min(400, points.length * 4), 0.025, 6, false), this.planMaterial);
    this.plan.name = 'plan';
    this.group.add(this.plan);
  }

  /// No team state to show (a replay sought to before its first TeamState): hidden until the next.
  clearTeam(): void {
    this.barycenter.visible = this.migrationPoint.visible = this.force.visible = false;
    this.commanded.count = 0;
    this.forceN = 0;
  }

  /// No goal to show (a replay sought to before its first FinalGoal).
  clearGoal(): void {
    this.goal.visible = false;
  }

  finalGoal(position: Vec): void {
    this.goal.visible = true;
    this.goal.position.set(position.x, position.y, position.z);
  }
}
