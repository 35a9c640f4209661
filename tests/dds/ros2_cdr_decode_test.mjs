// The link's tapped samples decode outside FlockXR as a recording's reader (Foxglove, the
// MCAP tools) decodes rosbag2's: flockxr_dds_tap_dump (FLOCKXR_TAP_DUMP) runs the link on the
// loopback domain FLOCKXR_DDS_DOMAIN and writes each tapped sample's bytes and the ros2msg
// definition of its type; each definition parses with @foxglove/rosmsg (ROS 2 grammar), each
// sample decodes with @foxglove/rosmsg2-serialization's MessageReader to the values
// tests/dds/tap_fixture.hpp sends, to its last byte but Cyclone's padding, and re-encodes
// with MessageWriter to the same body.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(resolve(here, '../../webxr'), 'package.json'));
const { parse } = require('@foxglove/rosmsg');
const { MessageReader, MessageWriter } = require('@foxglove/rosmsg2-serialization');

/// Runs the dump and returns its samples, each with `bytes`, `definitions` (parsed) and `message`.
function tappedSamples(t) {
  const dump = process.env.FLOCKXR_TAP_DUMP;
  const domain = process.env.FLOCKXR_DDS_DOMAIN;
  assert.ok(dump && domain, 'FLOCKXR_TAP_DUMP and FLOCKXR_DDS_DOMAIN must be set (ctest sets them)');
  const out = mkdtempSync(join(tmpdir(), 'flockxr-tap-'));
  t.after(() => rmSync(out, { recursive: true, force: true }));
  const run = spawnSync(dump, [domain, out], { encoding: 'utf8', timeout: 60000 });
  assert.equal(run.status, 0, `flockxr_dds_tap_dump failed:\n${run.stdout}\n${run.stderr}`);
  const index = JSON.parse(readFileSync(join(out, 'samples.json'), 'utf8'));
  return index.samples.map((s) => {
    const text = readFileSync(join(out, index.definitions[s.type]), 'utf8');
    const definitions = parse(text, { ros2: true });
    const bytes = new Uint8Array(readFileSync(join(out, s.cdr)));
    const reader = new MessageReader(definitions);
    const message = reader.readMessage(bytes);
    return { ...s, text, definitions, bytes, message, decoded: reader.lastReadByteLength() };
  });
}

function one(samples, topic) {
  const found = samples.filter((s) => s.topic === topic);
  assert.equal(found.length, topic === '/drone0/odom' ? 2 : 1, `samples on ${topic}`);
  return found;
}

test('tapped samples decode from their ros2msg definitions with @foxglove/rosmsg2-serialization', (t) => {
  const samples = tappedSamples(t);
  assert.equal(samples.length, 10, 'six samples taken, four written');

  for (const s of samples) {
    // The definition names each dependency it declares, and every complex field resolves.
    const names = new Set(s.definitions.slice(1).map((d) => d.name));
    for (const d of s.definitions)
      for (const f of d.definitions)
        if (f.isComplex) assert.ok(names.has(f.type), `${s.type}: ${f.type} of ${f.name} is defined`);
    // XCDR1 little endian; the reader stops exactly where Cyclone's padding starts.
    assert.deepEqual([...s.bytes.subarray(0, 3)], [0, 1, 0], `${s.topic}: encapsulation`);
    const pad = s.bytes[3];
    assert.equal(s.bytes.length - s.decoded, pad, `${s.topic}: decoded to the end of the sample`);
    assert.ok(s.bytes.subarray(s.decoded).every((b) => b === 0), `${s.topic}: padding is zero`);
    // Foxglove's writer makes the same body from the decoded message.
    const again = new MessageWriter(s.definitions).writeMessage(s.message);
    assert.deepEqual([...again.subarray(4)], [...s.bytes.subarray(4, s.decoded)], `${s.topic}: re-encoded`);
  }

  const [odom, refused] = one(samples, '/drone0/odom');
  assert.equal(odom.type, 'nav_msgs/msg/Odometry');
  assert.equal(odom.outgoing, false);
  assert.equal(odom.drone_id, 'drone0');
  assert.deepEqual(odom.message.pose.pose.position, { x: 1.5, y: -2.25, z: 3.0 });
  assert.equal(odom.message.header.frame_id, 'map');
  assert.equal(odom.message.child_frame_id, 'drone0/base_link');
  assert.equal(odom.message.pose.covariance.length, 36);
  assert.ok(Number.isNaN(refused.message.pose.pose.position.x), 'the refused odometry is recorded as sent');

  const [cloud] = one(samples, '/drone0/cloud');
  assert.equal(cloud.type, 'sensor_msgs/msg/PointCloud2');
  const c = cloud.message;
  assert.equal(c.header.frame_id, 'drone0/base_link');
  assert.deepEqual(c.fields.map((f) => [f.name, f.offset, f.datatype, f.count]), [['x', 0, 7, 1], ['y', 4, 7, 1], ['z', 8, 7, 1]]);
  assert.equal(c.height * c.width, 37);
  assert.equal(c.point_step, 12);
  assert.equal(c.data.length, 37 * 12);
  const view = new DataView(c.data.buffer, c.data.byteOffset, c.data.byteLength);
  const point = (i) => [0, 4, 8].map((o) => view.getFloat32(i * 12 + o, true));
  assert.deepEqual(point(5), [1.25, 1, -0.5]);
  assert.deepEqual(point(36), [9, 1, -0.5]);

  const [cmd] = one(samples, '/drone0/cmd');
  assert.equal(cmd.type, 'trajectory_msgs/msg/MultiDOFJointTrajectory');
  assert.equal(cmd.outgoing, true);
  assert.deepEqual(cmd.message.joint_names, ['drone0']);
  assert.equal(cmd.message.header.frame_id, 'map');
  assert.equal(cmd.message.points.length, 1);
  const p = cmd.message.points[0];
  assert.deepEqual(p.transforms[0].translation, { x: 4, y: 5, z: 6.5 });
  const q = p.transforms[0].rotation;
  assert.ok(Math.abs(q.z - Math.sin(0.25)) < 1e-12 && Math.abs(q.w - Math.cos(0.25)) < 1e-12, 'heading 0.5 rad about z');
  assert.deepEqual(p.velocities[0].linear, { x: 0.25, y: -0.5, z: 0 });

  const [px4odom] = one(samples, '/drone1/fmu/out/vehicle_odometry');
  assert.equal(px4odom.type, 'px4_msgs/msg/VehicleOdometry');
  assert.equal(px4odom.drone_id, 'drone1');
  assert.deepEqual([...px4odom.message.position], [1, 2, -3]);
  assert.equal(px4odom.message.pose_frame, 1);
  const [status] = one(samples, '/drone1/fmu/out/vehicle_status');
  assert.equal(status.message.arming_state, 2);
  assert.equal(status.message.nav_state, 14);
  const [ack] = one(samples, '/drone1/fmu/out/vehicle_command_ack');
  assert.equal(ack.message.command, 400);
  assert.equal(ack.outgoing, false);

  const [setpoint] = one(samples, '/drone1/fmu/in/trajectory_setpoint');
  assert.equal(setpoint.type, 'px4_msgs/msg/TrajectorySetpoint');
  assert.equal(setpoint.outgoing, true);
  assert.deepEqual([...setpoint.message.position], [5, 4, -6.5]);
  const [heartbeat] = one(samples, '/drone1/fmu/in/offboard_control_mode');
  assert.equal(heartbeat.message.position, true);
  const [command] = one(samples, '/drone1/fmu/in/vehicle_command');
  assert.equal(command.type, 'px4_msgs/msg/VehicleCommand');
  assert.equal(command.message.command, 400);
  assert.equal(command.message.param1, 1);
  assert.equal(command.message.target_system, 1);
});
