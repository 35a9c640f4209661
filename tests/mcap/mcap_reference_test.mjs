// The reference MCAP readers (npm @mcap/core with @mcap/nodejs and @mcap/support, from
// webxr/node_modules) read the files that mcap_sample_writer writes with flockxr_mcap:
// McapIndexedReader for the closed zstd, lz4 and uncompressed files and for the recovered one,
// McapStreamReader for the torn one. FLOCKXR_MCAP_SAMPLE_WRITER: the program; FLOCKXR_MCAP_WORK_DIR:
// where its files go.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { open } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { crc32 } from 'node:zlib';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(join(resolve(here, '../../webxr'), 'package.json'));
const { McapIndexedReader, McapStreamReader } = require('@mcap/core');
const { FileHandleReadable } = require('@mcap/nodejs');
const { loadDecompressHandlers } = require('@mcap/support');

const writer = process.env.FLOCKXR_MCAP_SAMPLE_WRITER;
const work = process.env.FLOCKXR_MCAP_WORK_DIR ?? join(tmpdir(), `flockxr-mcap-reference-${process.pid}`);
let expected;
let decompressHandlers;

const hex = (bytes) => Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength).toString('hex');
const key = (channel, sequence) => `${channel}:${sequence}`;

before(async () => {
  assert.ok(writer, 'FLOCKXR_MCAP_SAMPLE_WRITER (the mcap_sample_writer program) is not set');
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  execFileSync(writer, [work], { stdio: ['ignore', 'inherit', 'inherit'] });
  expected = JSON.parse(readFileSync(join(work, 'expected.json'), 'utf8'));
  decompressHandlers = await loadDecompressHandlers();
});

/// Opens `name` with McapIndexedReader; calls `body(reader, bytes)` and closes it.
async function withIndexed(name, body) {
  const handle = await open(join(work, name), 'r');
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    await body(reader, readFileSync(join(work, name)));
  } finally {
    await handle.close();
  }
}

function checkSchemasAndChannels(reader) {
  assert.equal(reader.header.library, expected.library);
  assert.equal(reader.header.profile, expected.profile);
  assert.equal(reader.schemasById.size, expected.schemas.length);
  for (const s of expected.schemas) {
    const got = reader.schemasById.get(s.id);
    assert.ok(got, `schema ${s.id} missing`);
    assert.equal(got.name, s.name);
    assert.equal(got.encoding, s.encoding);
    assert.equal(hex(got.data), s.data);
  }
  assert.equal(reader.channelsById.size, expected.channels.length);
  for (const c of expected.channels) {
    const got = reader.channelsById.get(c.id);
    assert.ok(got, `channel ${c.id} missing`);
    assert.equal(got.topic, c.topic);
    assert.equal(got.schemaId, c.schema_id);
    assert.equal(got.messageEncoding, c.message_encoding);
    assert.deepEqual(Object.fromEntries(got.metadata), c.metadata);
  }
}

/// Every message in log-time order; checks the order and returns them by (channel, sequence).
async function readAllInOrder(reader) {
  const got = new Map();
  let previous = -1n;
  for await (const m of reader.readMessages()) {
    assert.ok(m.logTime >= previous, `log time ${m.logTime} after ${previous}`);
    previous = m.logTime;
    const k = key(m.channelId, m.sequence);
    assert.ok(!got.has(k), `message ${k} read twice`);
    got.set(k, m);
  }
  return got;
}

function checkMessage(m, e) {
  assert.equal(m.logTime, BigInt(e.log_time));
  assert.equal(m.publishTime, BigInt(e.publish_time));
  assert.equal(hex(m.data), e.data);
}

function countsPerChannel(messages) {
  const counts = {};
  for (const e of messages) counts[e.channel] = (counts[e.channel] ?? 0) + 1;
  return counts;
}

for (const compression of ['zstd', 'lz4', 'none']) {
  test(`McapIndexedReader reads the ${compression} file: schemas, channels, every message in order, attachments, metadata, statistics`, async () => {
    await withIndexed(`${compression}.mcap`, async (reader, bytes) => {
      checkSchemasAndChannels(reader);
      assert.equal(reader.chunkIndexes.length, expected.chunks[compression]);
      for (const ci of reader.chunkIndexes) assert.equal(ci.compression, compression === 'none' ? '' : compression);

      // Statistics.
      const st = reader.statistics;
      assert.ok(st, 'no Statistics record');
      assert.equal(st.messageCount, BigInt(expected.messages.length));
      assert.equal(st.schemaCount, expected.schemas.length);
      assert.equal(st.channelCount, expected.channels.length);
      assert.equal(st.attachmentCount, expected.attachments.length);
      assert.equal(st.metadataCount, expected.metadata.length);
      assert.equal(st.chunkCount, reader.chunkIndexes.length);
      const times = expected.messages.map((e) => BigInt(e.log_time));
      assert.equal(st.messageStartTime, times.reduce((a, b) => (a < b ? a : b)));
      assert.equal(st.messageEndTime, times.reduce((a, b) => (a > b ? a : b)));
      const counts = countsPerChannel(expected.messages);
      for (const c of expected.channels) assert.equal(st.channelMessageCounts.get(c.id), BigInt(counts[c.id] ?? 0));

      // The summary offsets and both CRCs (the summary's is checked by Initialize).
      for (const op of [0x03, 0x04, 0x08, 0x0a, 0x0b, 0x0d]) assert.ok(reader.summaryOffsetsByOpcode.has(op), `no summary offset for ${op}`);
      assert.ok(reader.footer.summaryCrc !== 0, 'summary CRC not written');
      assert.ok(reader.dataSectionCrc !== undefined, 'data section CRC not written');
      assert.equal(reader.dataSectionCrc, crc32(bytes.subarray(0, Number(reader.dataEndOffset))));

      // Every message, payload bytes and times, read in log-time order.
      const got = await readAllInOrder(reader);
      assert.equal(got.size, expected.messages.length);
      for (const e of expected.messages) {
        const m = got.get(key(e.channel, e.sequence));
        assert.ok(m, `message ${key(e.channel, e.sequence)} missing`);
        checkMessage(m, e);
      }

      // By topic and time range (the index path, both ends inclusive in this reader).
      const position = expected.channels.find((c) => c.topic === '/drone/0/position');
      const some = expected.messages.filter((e) => e.channel === position.id).slice(100, 200);
      const start = BigInt(some[0].log_time);
      const end = BigInt(some[some.length - 1].log_time);
      const inRange = expected.messages.filter(
        (e) => e.channel === position.id && BigInt(e.log_time) >= start && BigInt(e.log_time) <= end,
      );
      let n = 0;
      for await (const m of reader.readMessages({ topics: ['/drone/0/position'], startTime: start, endTime: end })) {
        assert.equal(m.channelId, position.id);
        n += 1;
      }
      assert.equal(n, inRange.length);

      // Attachments (CRC checked by the reader) and metadata.
      const attachments = [];
      for await (const a of reader.readAttachments()) attachments.push(a);
      assert.deepEqual(attachments.map((a) => a.name), expected.attachments.map((a) => a.name));
      for (let i = 0; i < attachments.length; i += 1) assert.equal(hex(attachments[i].data), expected.attachments[i].data);
      assert.equal(attachments[0].mediaType, 'application/yaml');
      const metadata = [];
      for await (const m of reader.readMetadata()) metadata.push(m);
      assert.deepEqual(
        metadata.map((m) => ({ name: m.name, entries: Object.fromEntries(m.metadata) })),
        expected.metadata,
      );
    });
  });
}

test('McapIndexedReader refuses the torn file; McapStreamReader reads it up to its last complete chunk', async () => {
  const handle = await open(join(work, 'torn.mcap'), 'r');
  try {
    await assert.rejects(McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers }));
  } finally {
    await handle.close();
  }

  const bytes = readFileSync(join(work, 'torn.mcap'));
  const stream = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  // Fed in pieces, as a live tail would be.
  for (let at = 0; at < bytes.length; at += 4096) stream.append(bytes.subarray(at, Math.min(bytes.length, at + 4096)));
  const seen = { Schema: 0, Channel: 0, Chunk: 0, Message: 0, Attachment: 0, Metadata: 0 };
  const counts = {};
  const byKey = new Map(expected.messages.map((e) => [key(e.channel, e.sequence), e]));
  for (let record; (record = stream.nextRecord()); ) {
    if (record.type in seen) seen[record.type] += 1;
    if (record.type === 'Message') {
      counts[record.channelId] = (counts[record.channelId] ?? 0) + 1;
      checkMessage(record, byKey.get(key(record.channelId, record.sequence)));
    }
    assert.notEqual(record.type, 'DataEnd');
    assert.notEqual(record.type, 'Footer');
  }
  assert.equal(stream.done(), false, 'a torn file is not complete');
  assert.ok(stream.bytesRemaining() > 0, 'the cut chunk is left unparsed');
  assert.equal(seen.Schema, expected.schemas.length);
  assert.equal(seen.Channel, expected.channels.length);
  assert.equal(seen.Chunk, expected.torn.complete_chunks);
  assert.equal(seen.Attachment, expected.attachments.length);
  assert.equal(seen.Metadata, expected.metadata.length);
  for (const [channel, n] of Object.entries(expected.torn.messages_per_channel)) assert.equal(counts[channel] ?? 0, n, `channel ${channel}`);
});

test('McapIndexedReader reads the recovered file: the torn file complete chunks, indexed, with attachments and metadata', async () => {
  await withIndexed('recovered.mcap', async (reader, bytes) => {
    checkSchemasAndChannels(reader);
    assert.equal(reader.chunkIndexes.length, expected.torn.complete_chunks);
    assert.equal(expected.torn.recovered_chunks, expected.torn.complete_chunks);
    const total = Object.values(expected.torn.messages_per_channel).reduce((a, b) => a + b, 0);
    assert.equal(reader.statistics.messageCount, BigInt(total));
    assert.equal(expected.torn.recovered_messages, total);
    for (const [channel, n] of Object.entries(expected.torn.messages_per_channel)) {
      assert.equal(reader.statistics.channelMessageCounts.get(Number(channel)), BigInt(n));
    }
    assert.equal(reader.dataSectionCrc, crc32(bytes.subarray(0, Number(reader.dataEndOffset))));
    const got = await readAllInOrder(reader);
    assert.equal(got.size, total);
    const byKey = new Map(expected.messages.map((e) => [key(e.channel, e.sequence), e]));
    for (const [k, m] of got) checkMessage(m, byKey.get(k));
    let attachments = 0;
    for await (const a of reader.readAttachments()) attachments += a.data.byteLength > 0 ? 1 : 0;
    assert.equal(attachments, expected.attachments.length);
    let metadata = 0;
    for await (const m of reader.readMetadata()) metadata += m.name.length > 0 ? 1 : 0;
    assert.equal(metadata, expected.metadata.length);
  });
});
