/// The FlockXR browser client: composes the connection, my control session, the scene layers,
/// the desktop and immersive inputs, the HUD and a replay's timeline. URL parameters (checked
/// in url-params.ts before anything joins; the page says what is wrong and does not join):
/// session, role (operator|spectator|admin), token, name, ws (the WebSocket URL), align (T_V^I:
/// tx,ty,tz,yawDeg,scale), antialias (0: off, for software rendering), bench (a synthetic load
/// for the frame-time benchmark, no server).
import * as THREE from 'three';
import { VRButton } from 'three/addons/webxr/VRButton.js';
import { DesktopInput } from './input/desktop-input';
import { XrInput } from './input/xr-input';
import { Connection, type ConnectionState, type Refusal } from './net/connection';
import {
  ErrorCode,
  ReplayAction,
  Role,
  encodeDroneAction,
  encodeMemberPose,
  encodeReplayControl,
  type ReplayView,
  type ServerEvent,
  type Vec,
} from './protocol/wire';
import { identityAlignment, inFrontOf } from './scene/alignment';
import { DroneModels } from './scene/drone-models';
import { Markers } from './scene/markers';
import { Stage } from './scene/stage';
import { TeamOverlays } from './scene/team-overlays';
import { VoxelLayer } from './scene/voxel-layer';
import { ControlSession } from './session/control';
import { SeekReplies, type SeekStateKind } from './session/replay-seek';
import { DronePanel } from './ui/drone-panel';
import { FrameStats } from './ui/frame-stats';
import { Hud } from './ui/hud';
import { ProblemPanel, type ProblemItem } from './ui/problems';
import { span, speedLabel } from './ui/replay-format';
import { ReplayTimeline } from './ui/replay-timeline';
import { XrPanel } from './ui/xr-panel';
import { checkSession, parsePageParams, ROLES, withParam, type ParamProblem } from './url-params';
import { installTestHooks } from './test-hooks';
import { loadSyntheticScene } from './bench/synthetic-scene';

const { params: page, problems: paramProblems } = parsePageParams(location.search, location);
const { role, roleName: roleParam, name, wsUrl } = page;
const alignment = page.alignment ?? identityAlignment();
const stage = new Stage(document.getElementById('app')!, alignment, page.antialias);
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
/** The session joined (or asked for), once known. */
let sessionName: string | null = page.session;
/** Why the server refused the hello, if it did. */
let refusal: Refusal | null = null;
/** The replay as the page last heard of it (null: a live session), and how many statuses came. */
let replay: ReplayView | null = null;
let replayStatuses = 0;
/** The drones of the last TeamState as received (for the tests: what the page drew it from). */
let lastTeam: { timeS: number; drones: { id: string; x: number; y: number; z: number }[] } | null = null;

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
const problems = new ProblemPanel();
const seekReplies = new SeekReplies();
const replayCommand = (action: ReplayAction, positionS = 0, speed = 0): boolean => send(encodeReplayControl(action, positionS, speed));
const timeline = new ReplayTimeline(
  {
    play: () => replayCommand(ReplayAction.Play),
    pause: () => replayCommand(ReplayAction.Pause),
    seek: (positionS) => {
      seekReplies.sent(positionS);
      return replayCommand(ReplayAction.Seek, positionS);
    },
    setSpeed: (speed) => replayCommand(ReplayAction.SetSpeed, 0, speed),
  },
  note,
);
const xrPanel = new XrPanel();
const xr = new XrInput(stage, session, markers.mine, note, xrPanel, (button) => {
  if (session.takeoverRequester === null || !session.iHold) return;
  if (button === 'primary') session.grant();
  else session.deny();
});
hud.askedRole = role;
// In the headset, without an `align` parameter, the team starts 1.5 m in front of the viewer;
// the desktop view keeps frame I as it is.
if (page.alignment === null) {
  stage.renderer.xr.addEventListener('sessionstart', () => stage.setAlignment(inFrontOf(barycenter)));
  stage.renderer.xr.addEventListener('sessionend', () => stage.setAlignment(alignment));
}

/** The newest team state not drawn yet (null: the scene shows the newest). */
let pendingTeam: Extract<ServerEvent, { kind: 'team' }> | null = null;

/** Draws the newest team state received since the last frame, if any. */
function drawPendingTeam(): void {
  const event = pendingTeam;
  if (event === null) return;
  pendingTeam = null;
  lastTeam = { timeS: event.timeS, drones: event.drones.map((d) => ({ id: d.id, ...d.position })).sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0)) };
  drones.update(event.drones);
  autopilot.setDrones(drones.ids);
  overlays.team(event.barycenter, event.migrationPoint, event.userForce, event.commanded);
  hud.teamSummary(event.drones.length, drones.lostCount(), voxels.size, overlays.planPoints);
}

function onEvent(event: ServerEvent): void {
  if (hud.replay !== null) seekReplies.frame(event.kind);
  switch (event.kind) {
    case 'welcome':
      sessionName = event.session;
      session.welcome(event.memberId, event.role);
      autopilot.setAdmin(event.role === Role.Admin);
      // Never silently as something else: the HUD's role line says it too.
      if (event.role !== role) note(`The server made you ${roleWord(event.role)}, not ${roleParam}.`);
      break;
    case 'team':
      teamUpdates++;
      barycenter = event.barycenter;
      // Drawn once per frame, the newest only: a replay at 4x brings 200 team states a second.
      pendingTeam = event;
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
    case 'replay': {
      const { kind: _kind, ...view } = event;
      replay = view;
      replayStatuses++;
      if (hud.replay === null) enterReplay(view.recording);
      for (const kind of seekReplies.status(view.positionS)) clearState(kind);
      timeline.status(view);
      break;
    }
    case 'pong':
      break;
  }
}

const roleWord = (r: Role): string => Object.keys(ROLES).find((k) => ROLES[k] === r) ?? `role ${r}`;

/** The server's sessions as the page last listed them (null: not listed). */
let sessionList: string[] | null = null;

/** A replay (its first ReplayStatus): the HUD says so, the live controls and my marker go. */
function enterReplay(recording: string): void {
  hud.setReplay(recording);
  if (sessionList && sessionName) timeline.setRecordings(sessionList, sessionName, (picked) => location.assign(withParam(location.href, 'session', picked)));
  markers.mineShown = false;
  desktop.goalMode = false;
  hud.control(session, name);
  note(`A replay of ${recording || 'a recording'}: every visitor watches.`);
}

/** A replay sought to a moment before the recording's first message of `kind`: none is shown. */
function clearState(kind: SeekStateKind): void {
  switch (kind) {
    case 'snapshot':
      voxels.snapshot(0n, 0, new Uint16Array(0));
      break;
    case 'goal':
      overlays.clearGoal();
      break;
    case 'control':
      session.status({ kind: 'control', holder: null, holderName: '', epoch: 0n, takeoverRequester: null });
      break;
    case 'members':
      hud.memberNames = new Map();
      membersSeen = markers.members([], session.memberId);
      break;
    case 'plan':
      overlays.path([]);
      break;
    case 'team':
      pendingTeam = null;
      drones.update([]);
      overlays.clearTeam();
      lastTeam = null;
      hud.teamSummary(0, 0, voxels.size, overlays.planPoints);
      break;
  }
}

/** The connection went away: no timeline until a (re)join's status says it is a replay again. */
function leaveReplay(): void {
  if (hud.replay === null) return;
  timeline.hide();
  hud.setReplay(null);
  markers.mineShown = true;
  replay = null;
  hud.control(session, name);
}

/** The sessions of the server the page joins (GET /api/sessions); null when that server is not
 * this page's (another origin's list is not ours to fetch) or did not answer with a list. */
async function listSessions(): Promise<string[] | null> {
  if (page.wsGiven && new URL(wsUrl).host !== location.host) return null;
  try {
    const response = await fetch('/api/sessions');
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const list = (await response.json()) as { sessions?: unknown };
    if (!Array.isArray(list.sessions) || !list.sessions.every((s) => typeof s === 'string')) throw new Error('no list of sessions');
    return list.sessions as string[];
  } catch (err) {
    console.warn(`flockxr: /api/sessions: ${(err as Error).message}`);
    return null;
  }
}

/** Links that fix a parameter: its suggested values, else the page without it. */
function fixLinks(param: string, suggestions: string[]): ProblemItem['links'] {
  if (suggestions.length > 0) return suggestions.map((value) => ({ label: `${param}=${value}`, href: withParam(location.href, param, value) }));
  return [{ label: `without ${param}`, href: withParam(location.href, param, null) }];
}

/** The URL cannot join as given: the panel says what and why, and nothing connects. */
function refuseParams(list: ParamProblem[]): void {
  problems.show(
    list.length === 1 ? 'This link cannot join: one parameter to fix' : `This link cannot join: ${list.length} parameters to fix`,
    list.map((p) => ({ text: p.text, valid: p.valid, links: p.param ? fixLinks(p.param, p.suggestions) : [] })),
  );
  connectionState = 'closed';
  hud.stopped('Not joined: fix the link (see the middle of the page)');
}

/** The server refused the hello: its reason, prominently, with what would work instead. */
async function showRefusal(r: Refusal): Promise<void> {
  refusal = r;
  const item: ProblemItem = { text: `${r.codeName}: ${r.reason}`, valid: '', links: [] };
  const otherRoles = Object.keys(ROLES).filter((k) => k !== roleParam);
  if (r.code === ErrorCode.VersionMismatch) {
    item.valid = 'the page and the server must speak the same protocol version: reload the page to get the server\'s own client';
  } else if (/no session named/.test(r.reason)) {
    const sessions = await listSessions();
    item.valid = sessions === null ? 'a session of that server' : sessions.length === 0 ? 'that server has no session' : `a session of this server: ${sessions.join(', ')}`;
    item.links = fixLinks('session', sessions ?? []);
  } else if (/token/.test(r.reason)) {
    item.valid = `the ${roleParam} role's token in the link (&token=…; the session's host knows it), or a role the session opens without one`;
    item.links = fixLinks('role', otherRoles);
  } else if (/closed/.test(r.reason)) {
    item.valid = 'a role this session opens';
    item.links = fixLinks('role', otherRoles);
  }
  problems.show(`The server refused to let this page join session "${sessionName ?? '?'}" as ${roleParam}`, [item]);
}

/** Joins the session: the URL's (checked against the server's list), else the server's first. */
async function join(): Promise<void> {
  const sessions = await listSessions();
  sessionList = sessions;
  let chosen = page.session;
  if (chosen !== null && sessions !== null) {
    const problem = checkSession(chosen, sessions);
    if (problem) return refuseParams([problem]);
  }
  if (chosen === null) {
    if (sessions !== null && sessions.length === 0)
      return refuseParams([{ param: '', text: 'this server has no session to join', valid: 'a server with a session (its configuration\'s sessions:)', suggestions: [] }]);
    chosen = sessions?.[0] ?? 'paper';
    if (sessions === null) console.warn(`flockxr: no session list from the server; joining '${chosen}'`);
  }
  sessionName = chosen;
  connection = new Connection(
    { url: wsUrl, session: chosen, role, token: page.token, name },
    {
      onEvent,
      onState: (state, reason) => {
        connectionState = state;
        if (state !== 'open') {
          session.disconnected();
          leaveReplay();
        }
        hud.connection(state, reason);
      },
      onLatency: (rtt) => hud.latencyMs(rtt),
      onRefused: (r) => void showRefusal(r),
    },
  );
  connection.start();
  window.setInterval(sendMemberPose, 100);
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
  // Only once joined (the server refuses it before the Welcome), and not in a replay: its
  // visitors watch a recording, they are not part of it.
  if (!changed || !connection?.joined || hud.replay !== null) return;
  if (send(encodeMemberPose({ position, orientation: { x: q.x, y: q.y, z: q.z, w: q.w } }, session.marker)))
    lastPose = { p: position, q, marker, atMs: now };
}

/// What the headset's panel says (the page HUD's essentials).
function xrPanelLines(): string[] {
  if (hud.replay !== null && replay) {
    const at = timeline.estimate();
    return [
      `REPLAY · ${replay.recording}`,
      `${replay.playing ? '▶' : '❚❚'} ${span(at.positionS)} / ${span(replay.durationS)} · ${speedLabel(replay.speed)}`,
      `session ${at.sessionTimeS.toFixed(1)} s`,
      connectionState === 'open' ? `connected · ${drones.ids.length} drones` : `!${connectionState}…`,
    ];
  }
  if (refusal) return ['FlockXR', `!refused: ${refusal.codeName}`, refusal.reason.slice(0, 40)];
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
  drawPendingTeam();
  const now = performance.now();
  session.tick(now);
  if (stage.renderer.xr.isPresenting) {
    xr.update(now);
    xrPanel.show(xrPanelLines());
  }
  else desktop.update();
  timeline.tick(now);
  markers.place(session.marker, barycenter);
  markers.animate(timeMs);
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
      joinedRole: session.memberId === null ? null : roleWord(session.role),
      session: sessionName,
      problems: [...problems.shown],
      problemsShown: problems.visible,
      refusal: refusal ? `${refusal.codeName}: ${refusal.reason}` : null,
      replay,
      replayStatuses,
      replayMode: hud.replay !== null,
      timeline: timeline.describe(),
      seeksSent: timeline.seeksSent,
      lastTeam,
      dronesDrawn: drones.positions(),
      markerShown: markers.mineShown,
      takeShown: document.getElementById('btn-take')!.offsetParent !== null,
      goalShown: document.getElementById('btn-goal')!.offsetParent !== null,
      hudTitle: document.getElementById('hud-title')!.textContent,
      banner: document.getElementById('banner')!.hidden ? null : document.getElementById('banner')!.textContent,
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
      xrPanelPreview: xrPanelLines(),
      autopilotShown: !document.getElementById('hud-autopilot')!.hidden,
      droneReports: [...autopilot.reports],
    }),
  });
}

if (paramProblems.length > 0) {
  refuseParams(paramProblems);
} else if (page.bench) {
  loadSyntheticScene(voxels, drones, overlays, page.bench[0], page.bench[1]);
  connectionState = 'closed';
  hud.connection('closed', 'benchmark mode: synthetic scene, no server');
} else {
  void describeXr();
  void join();
}
