/// The FlockXR browser client: composes the connection, my control session, the scene layers,
/// the desktop and immersive inputs and the HUD. URL parameters: session, role
/// (operator|spectator|admin), token, name, ws (the WebSocket URL), align (T_V^I:
/// tx,ty,tz,yawDeg,scale), antialias (0: off, for software rendering), bench (a synthetic load
/// for the frame-time benchmark, no server).
import * as THREE from 'three';
import { VRButton } from 'three/addons/webxr/VRButton.js';
import { DesktopInput } from './input/desktop-input';
import { XrInput } from './input/xr-input';
import { Connection, type ConnectionState } from './net/connection';
import { Role, encodeDroneAction, encodeMemberPose, type ServerEvent, type Vec } from './protocol/wire';
import { identityAlignment, inFrontOf, parseAlignment } from './scene/alignment';
import { DroneModels } from './scene/drone-models';
import { Markers } from './scene/markers';
import { Stage } from './scene/stage';
import { TeamOverlays } from './scene/team-overlays';
import { VoxelLayer } from './scene/voxel-layer';
import { ControlSession } from './session/control';
import { DronePanel } from './ui/drone-panel';
import { FrameStats } from './ui/frame-stats';
import { Hud } from './ui/hud';
import { XrPanel } from './ui/xr-panel';
import { installTestHooks } from './test-hooks';
import { loadSyntheticScene } from './bench/synthetic-scene';

const params = new URLSearchParams(location.search);
const roles: Record<string, Role> = { operator: Role.Operator, spectator: Role.Spectator, admin: Role.Admin };
const roleParam = params.get('role') ?? 'operator';
const role = roles[roleParam] ?? Role.Spectator;
const name = params.get('name') ?? `${roleParam}-${Math.floor(Math.random() * 1000)}`;
const wsUrl = params.get('ws') ?? `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
const bench = params.has('bench');

const { alignment, error: alignError } = parseAlignment(params.get('align'), identityAlignment());
const antialias = params.get('antialias') !== '0';
const stage = new Stage(document.getElementById('app')!, alignment, antialias);
const voxels = new VoxelLayer();
const drones = new DroneModels();
const overlays = new TeamOverlays();
const markers = new Markers();
stage.inertial.add(voxels.group, drones.group, overlays.group, markers.group);

let barycenter: Vec = { x: 0, y: 0, z: 1 };
let teamUpdates = 0;
let membersSeen = 0;
let lastError: ServerEvent | null = null;
let connectionState: ConnectionState = 'connecting';

let connection: Connection | null = null;
const send = (frame: Uint8Array): boolean => connection?.send(frame) ?? false;
const hud = new Hud({
  take: () => session.take(),
  release: () => session.release(),
  toggleGoalMode: () => (desktop.goalMode = !desktop.goalMode),
  grant: () => session.grant(),
  deny: () => session.deny(),
});
const session: ControlSession = new ControlSession(role, send, () => hud.control(session, name));
const note = (text: string): void => hud.note(text);
const autopilot = new DronePanel((droneId, action) => send(encodeDroneAction(droneId, action)), note);
const desktop = new DesktopInput(stage, session, { handle: markers.mine, barycenter: () => barycenter, note });
const xrPanel = new XrPanel();
const xr = new XrInput(stage, session, markers.mine, note, xrPanel, (button) => {
  if (session.takeoverRequester === null || !session.iHold) return;
  if (button === 'primary') session.grant();
  else session.deny();
});
if (alignError) note(alignError);
// In the headset, without an `align` parameter, the team starts 1.5 m in front of the viewer;
// the desktop view keeps frame I as it is.
if (!params.get('align')) {
  stage.renderer.xr.addEventListener('sessionstart', () => stage.setAlignment(inFrontOf(barycenter)));
  stage.renderer.xr.addEventListener('sessionend', () => stage.setAlignment(alignment));
}

function onEvent(event: ServerEvent): void {
  switch (event.kind) {
    case 'welcome':
      session.welcome(event.memberId, event.role);
      autopilot.setAdmin(event.role === Role.Admin);
      break;
    case 'team':
      teamUpdates++;
      barycenter = event.barycenter;
      drones.update(event.drones);
      autopilot.setDrones(drones.ids);
      overlays.team(event.barycenter, event.migrationPoint, event.userForce, event.commanded);
      hud.teamSummary(event.drones.length, drones.lostCount(), voxels.size, overlays.planPoints);
      break;
    case 'snapshot':
      voxels.snapshot(event.version, event.resolutionM, event.keys);
      break;
    case 'delta':
      voxels.delta(event.fromVersion, event.toVersion, event.added, event.removed);
      break;
    case 'plan':
      overlays.path(event.points);
      break;
    case 'goal':
      overlays.finalGoal(event.position);
      break;
    case 'control':
      session.status(event);
      break;
    case 'members':
      hud.memberNames = new Map(event.members.map((m) => [m.memberId, m.name]));
      membersSeen = markers.members(event.members, session.memberId);
      break;
    case 'error':
      lastError = event;
      note(`Server: ${event.codeName}: ${event.reason}`);
      break;
    case 'droneReport':
      autopilot.report(event.droneId, event.text);
      break;
    case 'pong':
      break;
  }
}

async function defaultSession(): Promise<string> {
  const named = params.get('session');
  if (named) return named;
  try {
    const response = await fetch('/api/sessions');
    const list = (await response.json()) as { sessions: string[] };
    if (list.sessions.length > 0) return list.sessions[0];
  } catch (err) {
    console.warn(`flockxr: /api/sessions: ${(err as Error).message}; joining 'paper'`);
  }
  return 'paper';
}

async function describeXr(): Promise<void> {
  if (!window.isSecureContext) {
    hud.sticky('WebXR needs a secure origin (HTTPS): start the server with --tls-self-signed. Desktop mode meanwhile.');
    return;
  }
  if (!('xr' in navigator) || !navigator.xr) {
    hud.sticky('This browser has no WebXR: desktop mode.');
    return;
  }
  const vr = await navigator.xr.isSessionSupported('immersive-vr').catch(() => false);
  if (!vr) {
    hud.sticky('No VR headset found: desktop mode.');
    return;
  }
  document.body.appendChild(VRButton.createButton(stage.renderer));
  hud.sticky('Headset found: press ENTER VR, then squeeze near the red marker to drag it.');
}

/// My head (headset or camera) and marker for the other members: checked at 10 Hz, sent when
/// the head moved more than 1 cm or turned more than about 1 degree, when the marker changed,
/// or once a second (a still desktop page costs the session one frame a second, not ten).
let lastPose: { p: THREE.Vector3; q: THREE.Quaternion; marker: string; atMs: number } | null = null;
function sendMemberPose(): void {
  const camera = stage.renderer.xr.isPresenting ? stage.renderer.xr.getCamera() : stage.camera;
  const position = stage.toInertial(camera.getWorldPosition(new THREE.Vector3()));
  const inertialRotation = stage.inertial.getWorldQuaternion(new THREE.Quaternion());
  const q = inertialRotation.invert().multiply(camera.getWorldQuaternion(new THREE.Quaternion()));
  const marker = JSON.stringify(session.marker);
  const now = performance.now();
  const changed =
    !lastPose ||
    lastPose.p.distanceTo(position) > 0.01 ||
    lastPose.q.angleTo(q) > 0.017 ||
    lastPose.marker !== marker ||
    now - lastPose.atMs >= 1000;
  if (!changed) return;
  if (send(encodeMemberPose({ position, orientation: { x: q.x, y: q.y, z: q.z, w: q.w } }, session.marker)))
    lastPose = { p: position, q, marker, atMs: now };
}

/// What the headset's panel says (the page HUD's essentials).
function xrPanelLines(): string[] {
  const holder = session.holder === null ? 'nobody' : session.iHold ? 'you' : session.holderName || `member ${session.holder}`;
  const lines = [`FlockXR · ${name} (${roleParam})`, `control: ${holder}`];
  if (session.iHold && session.takeoverRequester !== null)
    lines.push(`!${hud.memberNames.get(session.takeoverRequester) ?? 'someone'} asks: A grants, B denies`);
  else if (!session.iHold && session.canCommand) lines.push('squeeze the red marker to take it');
  lines.push(connectionState === 'open' ? `connected · ${drones.ids.length} drones` : `!${connectionState}…`);
  return lines;
}

const frames = new FrameStats();
stage.renderer.setAnimationLoop((timeMs: number) => {
  frames.tick(timeMs);
  const now = performance.now();
  session.tick(now);
  if (stage.renderer.xr.isPresenting) {
    xr.update(now);
    xrPanel.show(xrPanelLines());
  }
  else desktop.update();
  markers.place(session.marker, barycenter);
  overlays.migrationPoint.rotation.z += 0.02;
  stage.renderer.render(stage.scene, stage.camera);
});

// Only the test build carries the hooks (the production bundle drops them).
if (__FLOCKXR_TEST_BUILD__) {
  installTestHooks({
    stage,
    markers,
    overlays,
    session,
    frames,
    controllers: () => xr.controllerPositions(),
    summary: () => ({
      connection: connectionState,
      memberId: session.memberId === null ? null : Number(session.memberId),
      role: roleParam,
      holder: session.holder === null ? null : Number(session.holder),
      iHold: session.iHold,
      epoch: Number(session.epoch),
      takeoverRequester: session.takeoverRequester === null ? null : Number(session.takeoverRequester),
      drones: drones.ids.length,
      droneIds: drones.ids,
      lostDrones: drones.lostCount(),
      voxels: voxels.size,
      mapVersion: Number(voxels.version),
      mapVersionGaps: voxels.versionGaps,
      planPoints: overlays.planPoints,
      goalVisible: overlays.goal.visible,
      goal: { x: overlays.goal.position.x, y: overlays.goal.position.y, z: overlays.goal.position.z },
      barycenter,
      marker: session.marker,
      forceN: overlays.forceN,
      teamUpdates,
      otherMembers: membersSeen,
      otherMarkers: markers.visibleMarkers(),
      badFrames: connection?.badFrames ?? 0,
      lastError: lastError && lastError.kind === 'error' ? `${lastError.codeName}: ${lastError.reason}` : null,
      xrPresenting: stage.renderer.xr.isPresenting,
      xrGrabs: xr.grabs,
      xrControllers: xr.connected,
      xrPanel: xrPanel.text,
      autopilotShown: !document.getElementById('hud-autopilot')!.hidden,
      droneReports: [...autopilot.reports],
    }),
  });
}

if (bench) {
  const counts = params.get('bench')!.split(',').map(Number);
  const count = (i: number, fallback: number): number => (Number.isFinite(counts[i]) && counts[i] >= 0 ? counts[i] : fallback);
  loadSyntheticScene(voxels, drones, overlays, count(0, 50000), count(1, 10));
  connectionState = 'closed';
  hud.connection('closed', 'benchmark mode: synthetic scene, no server');
} else {
  void describeXr();
  void defaultSession().then((sessionName) => {
    connection = new Connection(
      { url: wsUrl, session: sessionName, role, token: params.get('token') ?? '', name },
      {
        onEvent,
        onState: (state, reason) => {
          connectionState = state;
          if (state !== 'open') session.disconnected();
          hud.connection(state, reason);
        },
        onLatency: (rtt) => hud.latencyMs(rtt),
      },
    );
    connection.start();
    window.setInterval(sendMemberPose, 100);
  });
}
