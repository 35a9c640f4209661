/// The wire protocol (schema/flockxr.fbs) as plain TypeScript values: `decodeServerFrame` turns
/// one binary WebSocket frame into a ServerEvent (or says why it could not), the `encode*`
/// functions build the client's frames. Positions are in the inertial frame I [m], z up.
import * as flatbuffers from 'flatbuffers';
import { ControlAction } from '../generated/flockxr/wire/control-action';
import { ControlStatus } from '../generated/flockxr/wire/control-status';
import { DroneAction } from '../generated/flockxr/wire/drone-action';
import { DroneActionKind } from '../generated/flockxr/wire/drone-action-kind';
import { DroneReport } from '../generated/flockxr/wire/drone-report';
import { Envelope } from '../generated/flockxr/wire/envelope';
import { Error as WireError } from '../generated/flockxr/wire/error';
import { ErrorCode } from '../generated/flockxr/wire/error-code';
import { FinalGoal } from '../generated/flockxr/wire/final-goal';
import { Hello } from '../generated/flockxr/wire/hello';
import { MemberPose } from '../generated/flockxr/wire/member-pose';
import { Members } from '../generated/flockxr/wire/members';
import { Message } from '../generated/flockxr/wire/message';
import { OccupancyDelta } from '../generated/flockxr/wire/occupancy-delta';
import { OccupancySnapshot } from '../generated/flockxr/wire/occupancy-snapshot';
import { Ping } from '../generated/flockxr/wire/ping';
import { PlanPath } from '../generated/flockxr/wire/plan-path';
import { Pong } from '../generated/flockxr/wire/pong';
import { Quat } from '../generated/flockxr/wire/quat';
import { ReplayAction } from '../generated/flockxr/wire/replay-action';
import { ReplayControl } from '../generated/flockxr/wire/replay-control';
import { ReplayStatus } from '../generated/flockxr/wire/replay-status';
import { Role } from '../generated/flockxr/wire/role';
import { TakeControl } from '../generated/flockxr/wire/take-control';
import { TeamState } from '../generated/flockxr/wire/team-state';
import { UserTarget } from '../generated/flockxr/wire/user-target';
import { Vec3 } from '../generated/flockxr/wire/vec3';
import { Welcome } from '../generated/flockxr/wire/welcome';

export { ControlAction, DroneActionKind, ErrorCode, ReplayAction, Role };

/// The protocol version this client speaks (Envelope.protocol_version).
export const PROTOCOL_VERSION = 1;

/// A point or vector in the frame I [m] (or [m/s], [N]).
export interface Vec {
  x: number;
  y: number;
  z: number;
}

/// A unit quaternion in the frame I.
export interface Quaternion {
  x: number;
  y: number;
  z: number;
  w: number;
}

export interface DroneView {
  id: string;
  position: Vec;
  velocity: Vec;
  yawRad: number;
  lost: boolean;
}

export interface MemberView {
  memberId: bigint;
  name: string;
  role: Role;
  head: { position: Vec; orientation: Quaternion } | null;
  marker: Vec | null;
}

/// Voxel keys as (x, y, z) triples of OctoMap depth-16 keys.
export type VoxelKeys = Uint16Array;

/** Where a replay stands (flockxr-server --replay): sent on join, on every change and at 4 Hz
 * while it plays; never in a live session. Times in seconds. */
export interface ReplayView {
  /** The recording's file name. */
  recording: string;
  /** Wall-clock time of the recording's first message [s since 1970, UTC]. */
  startUnixS: number;
  /** From the first message to the last [s]. */
  durationS: number;
  /** Where the replay stands [s from the first message]. */
  positionS: number;
  /** The recorded session's clock there (TeamState.time_s) [s]. */
  sessionTimeS: number;
  playing: boolean;
  /** Playback speed, 0.25 to 4. */
  speed: number;
}

export type ServerEvent =
  | { kind: 'welcome'; session: string; role: Role; memberId: bigint; serverTimeS: number }
  | {
      kind: 'team';
      timeS: number;
      stampS: number;
      barycenter: Vec;
      migrationPoint: Vec;
      userForce: Vec;
      drones: DroneView[];
      commanded: Vec[];
    }
  | { kind: 'snapshot'; version: bigint; resolutionM: number; keys: VoxelKeys }
  | { kind: 'delta'; fromVersion: bigint; toVersion: bigint; resolutionM: number; added: VoxelKeys; removed: VoxelKeys }
  | { kind: 'goal'; epoch: bigint; position: Vec }
  | { kind: 'plan'; version: bigint; timeS: number; points: Vec[]; status: string }
  | {
      kind: 'control';
      holder: bigint | null;
      holderName: string;
      epoch: bigint;
      takeoverRequester: bigint | null;
    }
  | { kind: 'error'; code: ErrorCode; codeName: string; reason: string }
  | { kind: 'pong'; nonce: bigint; clientTimeS: number; serverTimeS: number }
  | { kind: 'members'; members: MemberView[] }
  /** What a drone's autopilot answered or reported (PX4's acks and state), to every member. */
  | { kind: 'droneReport'; droneId: string; timeS: number; text: string }
  /** Where a replay stands (only a replay's server sends it). */
  | ({ kind: 'replay' } & ReplayView);

export type Decoded = { ok: true; event: ServerEvent } | { ok: false; reason: string };

const vec = (v: Vec3 | null): Vec => (v ? { x: v.x(), y: v.y(), z: v.z() } : { x: 0, y: 0, z: 0 });
const optVec = (v: Vec3 | null): Vec | null => (v ? vec(v) : null);
const quat = (q: Quat): Quaternion => ({ x: q.x(), y: q.y(), z: q.z(), w: q.w() });

/// Reads a vector of VoxelKey structs (6 bytes each) straight from the buffer: no object per voxel.
function readKeys(bb: flatbuffers.ByteBuffer, tablePos: number, vtableOffset: number): VoxelKeys {
  const offset = bb.__offset(tablePos, vtableOffset);
  if (!offset) return new Uint16Array(0);
  const start = bb.__vector(tablePos + offset);
  const count = bb.__vector_len(tablePos + offset);
  const keys = new Uint16Array(count * 3);
  for (let i = 0; i < count * 3; ++i) keys[i] = bb.readUint16(start + i * 2);
  return keys;
}

function decodeMessage(envelope: Envelope): ServerEvent | string {
  switch (envelope.messageType()) {
    case Message.Welcome: {
      const m = envelope.message(new Welcome()) as Welcome;
      return { kind: 'welcome', session: m.session() ?? '', role: m.role(), memberId: m.memberId(), serverTimeS: m.serverTimeS() };
    }
    case Message.TeamState: {
      const m = envelope.message(new TeamState()) as TeamState;
      const drones: DroneView[] = [];
      for (let i = 0; i < m.dronesLength(); ++i) {
        const d = m.drones(i)!;
        drones.push({ id: d.droneId() ?? `drone${i}`, position: vec(d.position()), velocity: vec(d.velocity()), yawRad: d.yawRad(), lost: d.lost() });
      }
      const commanded: Vec[] = [];
      for (let i = 0; i < m.commandedLength(); ++i) commanded.push(vec(m.commanded(i)));
      return {
        kind: 'team',
        timeS: m.timeS(),
        stampS: m.stampS(),
        barycenter: vec(m.barycenter()),
        migrationPoint: vec(m.migrationPoint()),
        userForce: vec(m.userForce()),
        drones,
        commanded,
      };
    }
    case Message.OccupancySnapshot: {
      const m = envelope.message(new OccupancySnapshot()) as OccupancySnapshot;
      return { kind: 'snapshot', version: m.version(), resolutionM: m.resolutionM(), keys: readKeys(m.bb!, m.bb_pos, 8) };
    }
    case Message.OccupancyDelta: {
      const m = envelope.message(new OccupancyDelta()) as OccupancyDelta;
      return {
        kind: 'delta',
        fromVersion: m.fromVersion(),
        toVersion: m.toVersion(),
        resolutionM: m.resolutionM(),
        added: readKeys(m.bb!, m.bb_pos, 10),
        removed: readKeys(m.bb!, m.bb_pos, 12),
      };
    }
    case Message.FinalGoal: {
      const m = envelope.message(new FinalGoal()) as FinalGoal;
      return { kind: 'goal', epoch: m.epoch(), position: vec(m.position()) };
    }
    case Message.PlanPath: {
      const m = envelope.message(new PlanPath()) as PlanPath;
      const points: Vec[] = [];
      for (let i = 0; i < m.pointsLength(); ++i) points.push(vec(m.points(i)));
      return { kind: 'plan', version: m.version(), timeS: m.timeS(), points, status: m.status() ?? '' };
    }
    case Message.ControlStatus: {
      const m = envelope.message(new ControlStatus()) as ControlStatus;
      return {
        kind: 'control',
        holder: m.hasHolder() ? m.holder() : null,
        holderName: m.holderName() ?? '',
        epoch: m.epoch(),
        takeoverRequester: m.hasRequest() ? m.takeoverRequester() : null,
      };
    }
    case Message.Error: {
      const m = envelope.message(new WireError()) as WireError;
      return { kind: 'error', code: m.code(), codeName: ErrorCode[m.code()] ?? `code ${m.code()}`, reason: m.reason() ?? '' };
    }
    case Message.Pong: {
      const m = envelope.message(new Pong()) as Pong;
      return { kind: 'pong', nonce: m.nonce(), clientTimeS: m.clientTimeS(), serverTimeS: m.serverTimeS() };
    }
    case Message.Members: {
      const m = envelope.message(new Members()) as Members;
      const members: MemberView[] = [];
      for (let i = 0; i < m.membersLength(); ++i) {
        const info = m.members(i)!;
        const headPosition = info.headPosition();
        const headOrientation = info.headOrientation();
        members.push({
          memberId: info.memberId(),
          name: info.name() ?? '',
          role: info.role(),
          head: headPosition && headOrientation ? { position: vec(headPosition), orientation: quat(headOrientation) } : null,
          marker: optVec(info.marker()),
        });
      }
      return { kind: 'members', members };
    }
    case Message.DroneReport: {
      const m = envelope.message(new DroneReport()) as DroneReport;
      return { kind: 'droneReport', droneId: m.droneId() ?? '', timeS: m.timeS(), text: m.text() ?? '' };
    }
    case Message.ReplayStatus: {
      const m = envelope.message(new ReplayStatus()) as ReplayStatus;
      return {
        kind: 'replay',
        recording: m.recording() ?? '',
        startUnixS: m.startUnixS(),
        durationS: m.durationS(),
        positionS: m.positionS(),
        sessionTimeS: m.sessionTimeS(),
        playing: m.playing(),
        speed: m.speed(),
      };
    }
    default:
      return `message type ${envelope.messageType()} is not one the server sends`;
  }
}

/// Decodes one binary frame from the server. Never throws: a bad frame gives the reason.
export function decodeServerFrame(bytes: Uint8Array): Decoded {
  if (bytes.length < 8) return { ok: false, reason: `frame of ${bytes.length} bytes is too short for an envelope` };
  const bb = new flatbuffers.ByteBuffer(bytes);
  if (!Envelope.bufferHasIdentifier(bb)) return { ok: false, reason: 'frame lacks the FXR1 identifier' };
  try {
    const envelope = Envelope.getRootAsEnvelope(bb);
    if (envelope.protocolVersion() !== PROTOCOL_VERSION)
      return { ok: false, reason: `protocol version ${envelope.protocolVersion()}, this client speaks ${PROTOCOL_VERSION}` };
    const event = decodeMessage(envelope);
    return typeof event === 'string' ? { ok: false, reason: event } : { ok: true, event };
  } catch (err) {
    return { ok: false, reason: `corrupt frame: ${(err as Error).message}` };
  }
}

function finish(builder: flatbuffers.Builder, type: Message, offset: flatbuffers.Offset): Uint8Array {
  builder.finish(Envelope.createEnvelope(builder, PROTOCOL_VERSION, type, offset), 'FXR1');
  return builder.asUint8Array();
}

export function encodeHello(session: string, role: Role, token: string, name: string): Uint8Array {
  const b = new flatbuffers.Builder(128);
  const s = b.createString(session);
  const t = b.createString(token);
  const n = b.createString(name);
  Hello.startHello(b);
  Hello.addProtocolVersion(b, PROTOCOL_VERSION);
  Hello.addSession(b, s);
  Hello.addRole(b, role);
  Hello.addToken(b, t);
  Hello.addName(b, n);
  return finish(b, Message.Hello, Hello.endHello(b));
}

export function encodeTakeControl(action: ControlAction, epoch: bigint, targetMember: bigint = 0n): Uint8Array {
  const b = new flatbuffers.Builder(64);
  return finish(b, Message.TakeControl, TakeControl.createTakeControl(b, action, epoch, targetMember));
}

export function encodeUserTarget(epoch: bigint, position: Vec, velocity: Vec): Uint8Array {
  const b = new flatbuffers.Builder(64);
  UserTarget.startUserTarget(b);
  UserTarget.addEpoch(b, epoch);
  UserTarget.addPosition(b, Vec3.createVec3(b, position.x, position.y, position.z));
  UserTarget.addVelocity(b, Vec3.createVec3(b, velocity.x, velocity.y, velocity.z));
  return finish(b, Message.UserTarget, UserTarget.endUserTarget(b));
}

export function encodeFinalGoal(epoch: bigint, position: Vec): Uint8Array {
  const b = new flatbuffers.Builder(64);
  FinalGoal.startFinalGoal(b);
  FinalGoal.addEpoch(b, epoch);
  FinalGoal.addPosition(b, Vec3.createVec3(b, position.x, position.y, position.z));
  return finish(b, Message.FinalGoal, FinalGoal.endFinalGoal(b));
}

export function encodePing(nonce: bigint, clientTimeS: number): Uint8Array {
  const b = new flatbuffers.Builder(32);
  return finish(b, Message.Ping, Ping.createPing(b, nonce, clientTimeS));
}

/// My head pose and marker for the other members (null: not shown).
export function encodeMemberPose(head: { position: Vec; orientation: Quaternion } | null, marker: Vec | null): Uint8Array {
  const b = new flatbuffers.Builder(64);
  MemberPose.startMemberPose(b);
  if (head) {
    MemberPose.addHeadPosition(b, Vec3.createVec3(b, head.position.x, head.position.y, head.position.z));
    const q = head.orientation;
    MemberPose.addHeadOrientation(b, Quat.createQuat(b, q.x, q.y, q.z, q.w));
  }
  if (marker) MemberPose.addMarker(b, Vec3.createVec3(b, marker.x, marker.y, marker.z));
  return finish(b, Message.MemberPose, MemberPose.endMemberPose(b));
}

/** An admin's order to a drone's autopilot (arm, disarm, offboard, hold); the server refuses it
 * for other roles and for drones without an autopilot link. */
export function encodeDroneAction(droneId: string, action: DroneActionKind): Uint8Array {
  const b = new flatbuffers.Builder(64);
  const id = b.createString(droneId);
  return finish(b, Message.DroneAction, DroneAction.createDroneAction(b, id, action));
}

/** A replay viewer's request (any role; a live session refuses it with UnknownType): play,
 * pause, seek to `positionS` [s from the recording's start] or set the speed (0.25 to 4; the
 * server refuses others). The fields an action does not use are sent as 0. */
export function encodeReplayControl(action: ReplayAction, positionS = 0, speed = 0): Uint8Array {
  const b = new flatbuffers.Builder(48);
  return finish(b, Message.ReplayControl, ReplayControl.createReplayControl(b, action, positionS, speed));
}
