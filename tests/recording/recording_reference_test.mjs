// Reads a recording of flockxr-server with the reference MCAP readers (npm @mcap/core with
// @mcap/support's decompression) and decodes its flatbuffers channels with TypeScript that
// flatc generates from schema/flockxr.fbs (compiled here to CommonJS), as an outside tool
// would: nothing of the project's C++ is used.
//   node recording_reference_test.mjs --file F.mcap --schema schema/flockxr.fbs --flatc flatc
//        [--torn TORN.mcap] [--expect-commands] [--expect-cdr /drone0/odom,/drone0/cloud,...]
// With --expect-cdr, those topics' CDR is decoded with @foxglove/rosmsg2-serialization from the
// ros2msg definitions the file itself holds.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { open } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]?.startsWith('--') ? true : all[i + 1] ?? true]] : acc), []),
);
let failures = 0;
const check = (ok, what) => {
  if (!ok) {
    failures++;
    console.error(`FAIL: ${what}`);
  } else console.log(`ok: ${what}`);
};

// The wire schema's TypeScript, compiled to CommonJS so that Node loads it without a bundler.
const here = dirname(fileURLToPath(import.meta.url));
const nodeModules = join(here, '../../webxr/node_modules');
const webRequire = createRequire(join(here, '../../webxr/package.json'));
const { McapIndexedReader, McapStreamReader } = webRequire('@mcap/core');
const { FileHandleReadable } = webRequire('@mcap/nodejs');
const { loadDecompressHandlers } = webRequire('@mcap/support');
const { parse: parseMsg } = webRequire('@foxglove/rosmsg');
const { MessageReader } = webRequire('@foxglove/rosmsg2-serialization');
const gen = mkdtempSync(join(tmpdir(), 'flockxr-fbs-'));
execFileSync(args.flatc, ['--ts', '-o', join(gen, 'ts'), args.schema]);
writeFileSync(join(gen, 'package.json'), '{"type": "commonjs"}');
mkdirSync(join(gen, 'node_modules'));
symlinkSync(join(nodeModules, 'flatbuffers'), join(gen, 'node_modules', 'flatbuffers'));  // what the generated code requires
try {
  execFileSync(process.execPath, [join(nodeModules, 'typescript/bin/tsc'), '--module', 'commonjs', '--target', 'es2020',
    '--skipLibCheck', '--noResolve', '--outDir', join(gen, 'js'), ...listTs(join(gen, 'ts'))], { stdio: 'pipe' });
} catch {
  // tsc reports the unresolved 'flatbuffers' types (--noResolve) but emits the JavaScript.
}
function listTs(dir) {
  return execFileSync('find', [dir, '-name', '*.ts'], { encoding: 'utf8' }).trim().split('\n');
}
const flatbuffers = webRequire('flatbuffers');
const wireDir = join(gen, 'js', 'flockxr', 'wire');
const requireGen = createRequire(join(wireDir, 'noop.js'));
const load = (file) => requireGen(join(wireDir, file));
const { Envelope } = load('envelope.js');
const { Message } = load('message.js');
const { TeamState } = load('team-state.js');
const { RecordedCommand } = load('recorded-command.js');

const decompressHandlers = await loadDecompressHandlers();
const handle = await open(args.file, 'r');
const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });

// Schemas and channels.
const schemas = [...reader.schemasById.values()];
const envelopeSchema = schemas.find((s) => s.name === 'flockxr.wire.Envelope');
check(envelopeSchema?.encoding === 'flatbuffer', 'schema flockxr.wire.Envelope with encoding flatbuffer');
const bfbs = execFileSync(args.flatc, ['--schema', '-b', '-o', gen, args.schema]) && readFileSync(join(gen, 'flockxr.bfbs'));
check(envelopeSchema && Buffer.compare(Buffer.from(envelopeSchema.data), bfbs) === 0, 'its data is flatc --schema -b of schema/flockxr.fbs');
check(schemas.some((s) => s.name === 'flockxr.wire.RecordedCommand' && s.encoding === 'flatbuffer'), 'schema flockxr.wire.RecordedCommand');
const channels = [...reader.channelsById.values()];
const byTopic = new Map(channels.map((c) => [c.topic, c]));
for (const topic of ['/flockxr/team_state', '/flockxr/map/snapshot', '/flockxr/map/delta', '/flockxr/plan', '/flockxr/control_status',
  '/flockxr/members', '/flockxr/goal', '/flockxr/commands'])
  check(byTopic.get(topic)?.messageEncoding === 'flatbuffer', `channel ${topic} (flatbuffer)`);

// Statistics, and every message in time order, decoded.
const stats = reader.statistics;
check(stats && stats.messageCount > 100n, `statistics: ${stats?.messageCount} messages`);
check(reader.chunkIndexes.length > 0, `${reader.chunkIndexes.length} chunk indexes (compression ${reader.chunkIndexes[0]?.compression})`);
const counts = new Map();
const expectType = {
  '/flockxr/team_state': Message.TeamState, '/flockxr/map/snapshot': Message.OccupancySnapshot, '/flockxr/map/delta': Message.OccupancyDelta,
  '/flockxr/plan': Message.PlanPath, '/flockxr/control_status': Message.ControlStatus, '/flockxr/members': Message.Members,
  '/flockxr/goal': Message.FinalGoal,
};
let last = 0n, ordered = true, wrongType = 0, badTeam = 0, commands = 0, acceptedTargets = 0;
for await (const m of reader.readMessages()) {
  const topic = reader.channelsById.get(m.channelId).topic;
  counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
  if (m.logTime < last) ordered = false;
  last = m.logTime;
  const bb = new flatbuffers.ByteBuffer(m.data);
  if (topic === '/flockxr/commands') {
    const c = RecordedCommand.getRootAsRecordedCommand(bb);
    commands++;
    const env = c.command(new Envelope());
    if (env && env.messageType() === Message.UserTarget && c.accepted()) acceptedTargets++;
    continue;
  }
  const env = Envelope.getRootAsEnvelope(bb);
  if (expectType[topic] !== undefined && env.messageType() !== expectType[topic]) wrongType++;
  if (topic === '/flockxr/team_state') {
    const t = env.message(new TeamState());
    const p = t.barycenter();
    if (!t || t.dronesLength() === 0 || !Number.isFinite(p.x()) || !Number.isFinite(t.timeS())) badTeam++;
  }
}
check(ordered, 'messages in log-time order');
check(wrongType === 0, `every frame holds its topic's message type (${wrongType} do not)`);
check(badTeam === 0, `team states decode with drones and finite positions (${badTeam} do not)`);
let countsMatch = true;
for (const [id, n] of stats.channelMessageCounts) if ((counts.get(id) ?? 0n) !== n) countsMatch = false;
check(countsMatch, 'counts per channel equal the statistics');
check((counts.get(byTopic.get('/flockxr/team_state').id) ?? 0n) > 50n, `team states: ${counts.get(byTopic.get('/flockxr/team_state').id)}`);
check((counts.get(byTopic.get('/flockxr/map/snapshot').id) ?? 0n) >= 1n, 'at least one map snapshot');
if (args['expect-commands']) check(commands > 10 && acceptedTargets > 10, `commands: ${commands}, accepted user targets: ${acceptedTargets}`);

// The drones' DDS samples: CDR decoded from the file's own ROS 2 definitions, as Foxglove does.
if (args['expect-cdr']) {
  for (const topic of args['expect-cdr'].split(',')) {
    const channel = byTopic.get(topic);
    const schema = channel && reader.schemasById.get(channel.schemaId);
    check(channel?.messageEncoding === 'cdr' && schema?.encoding === 'ros2msg', `channel ${topic}: cdr, schema ${schema?.name} (ros2msg)`);
    if (!schema) continue;
    const messageReader = new MessageReader(parseMsg(new TextDecoder().decode(schema.data), { ros2: true }));
    let decoded = 0, bad = 0;
    for await (const m of reader.readMessages({ topics: [topic] })) {
      try {
        const v = messageReader.readMessage(m.data);
        const ok = schema.name === 'nav_msgs/msg/Odometry' ? Number.isFinite(v.pose.pose.position.x) && v.header.frame_id.length > 0
          : schema.name === 'sensor_msgs/msg/PointCloud2' ? v.fields.length >= 3 && v.data.length === v.row_step * v.height
          : schema.name === 'trajectory_msgs/msg/MultiDOFJointTrajectory' ? v.points.length > 0 && Number.isFinite(v.points[0].transforms[0].translation.x)
          : true;
        if (ok) decoded++; else bad++;
      } catch {
        bad++;
      }
    }
    check(decoded > 5 && bad === 0, `${topic} (${schema.name}): ${decoded} samples decoded, ${bad} not`);
  }
}

// Metadata and the scenario.
const metadata = [];
for await (const m of reader.readMetadata()) metadata.push(m);
const info = metadata.find((m) => m.name === 'flockxr');
check(info?.metadata.get('session')?.length > 0, `metadata flockxr: session '${info?.metadata.get('session')}'`);
const config = metadata.find((m) => m.name === 'server_config');
check(config && [...config.metadata.values()].every((v) => !/secret|tok-/.test(v)), 'server_config metadata holds no token');
const attachments = [];
for await (const a of reader.readAttachments()) attachments.push(a);
const scenario = attachments.find((a) => a.name === 'scenario.yaml');
check(scenario && new TextDecoder().decode(scenario.data).includes('drones'), 'attachment scenario.yaml with the drones');
await handle.close();

// A torn copy: the stream reader reads it up to its last complete record.
if (args.torn) {
  const stream = new McapStreamReader({ decompressHandlers });
  stream.append(readFileSync(args.torn));
  let messages = 0, lastTime = 0n, footer = false;
  for (let r; (r = stream.nextRecord()); ) {
    if (r.type === 'Message') {
      messages++;
      lastTime = r.logTime > lastTime ? r.logTime : lastTime;
    }
    if (r.type === 'Footer') footer = true;
  }
  check(messages > 0 && !footer, `torn file: ${messages} messages read by McapStreamReader, no footer`);
  console.log(`torn_last_log_time_ns=${lastTime}`);
}
rmSync(gen, { recursive: true, force: true });
console.log(failures === 0 ? 'recording reference: passed' : `recording reference: ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
