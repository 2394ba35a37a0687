// Reads an MCAP file written by `uavsim export --mcap` with the MCAP
// project's own TypeScript reader (@mcap/core) and checks it against the
// SQLite run record it came from (read with python3's sqlite3 module):
// channels and schema names, message counts, log time = simulated time,
// one agent's position bit for bit, the CRCs, and the JSON of every message.
// Usage: node mcap_export_test.cjs FILE.mcap RECORD.db RUN_ID
'use strict';
const assert = require('node:assert/strict');
const fs = require('node:fs');
const { execFileSync } = require('node:child_process');
const { McapIndexedReader, McapStreamReader } = require('@mcap/core');
const { crc32 } = require('@foxglove/crc');

const [mcapPath, dbPath, runArg] = process.argv.slice(2);
if (!mcapPath || !dbPath || !runArg) {
  console.error('usage: node mcap_export_test.cjs FILE.mcap RECORD.db RUN_ID');
  process.exit(2);
}
const runId = Number(runArg);

// Every query in one python3 run (starting python is the slow part).
function sqlAll(queries) {
  const py = 'import json,sqlite3,sys\n' +
    'c=sqlite3.connect("file:"+sys.argv[1]+"?mode=ro",uri=True)\n' +
    'print(json.dumps([c.execute(q).fetchall() for q in json.loads(sys.argv[2])]))';
  return JSON.parse(execFileSync('python3', ['-c', py, dbPath, JSON.stringify(queries)], { encoding: 'utf8' }));
}

async function main() {
  const buf = fs.readFileSync(mcapPath);
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, length) => buf.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });  // checks the summary CRC

  // The step in the middle of agent 1's recorded states, and what the record says of it.
  const mid = `(SELECT step FROM states WHERE run_id = ${runId} AND agent = 1 ORDER BY step LIMIT 1 OFFSET ` +
              `(SELECT count(*) / 2 FROM states WHERE run_id = ${runId} AND agent = 1))`;
  const [[[agents, dt]], [[steps]], [[events]], [[x, y, z, status, midStep]], [[lastStep]], [[decisionRows]]] = sqlAll([
    `SELECT agent_count, dt_s FROM runs WHERE run_id = ${runId}`,
    `SELECT count(DISTINCT step) FROM states WHERE run_id = ${runId}`,
    `SELECT count(*) FROM events WHERE run_id = ${runId}`,
    `SELECT pos_x_m, pos_y_m, pos_z_m, status, step FROM states WHERE run_id = ${runId} AND agent = 1 AND step = ${mid}`,
    `SELECT max(step) FROM states WHERE run_id = ${runId}`,
    `SELECT count(*) FROM decisions WHERE run_id = ${runId} AND agent = 1 AND step = ${mid}`,
  ]);

  // Channels and schemas.
  const want = new Map([
    ['/scene/uavs', 'foxglove.SceneUpdate'], ['/scene/markers', 'foxglove.SceneUpdate'],
    ['/tf', 'foxglove.FrameTransforms'], ['/events', 'foxglove.Log'], ['/uavsim/frame', 'uavsim.Frame'],
  ]);
  for (let i = 0; i < agents; ++i) want.set(`/agent/${i}`, 'uavsim.AgentStep');
  const topics = new Map();
  for (const ch of reader.channelsById.values()) {
    const schema = reader.schemasById.get(ch.schemaId);
    assert.ok(schema, `channel ${ch.topic} has schema ${ch.schemaId}`);
    assert.equal(schema.encoding, 'jsonschema', ch.topic);
    assert.equal(ch.messageEncoding, 'json', ch.topic);
    JSON.parse(new TextDecoder().decode(schema.data));  // a valid JSON Schema document
    topics.set(ch.topic, { id: ch.id, schema: schema.name });
  }
  assert.deepEqual([...topics.keys()].sort(), [...want.keys()].sort(), 'channel topics');
  for (const [topic, schema] of want) assert.equal(topics.get(topic).schema, schema, `schema of ${topic}`);

  // Statistics and counts, against the messages actually read.
  const stats = reader.statistics;
  assert.ok(stats, 'statistics record');
  assert.ok(reader.chunkIndexes.length >= 1, 'chunk indexes');
  const counts = new Map();
  let total = 0;
  const byStep = new Map();  // /agent/1 messages by step
  let maxLog = 0n;
  for await (const m of reader.readMessages()) {
    ++total;
    counts.set(m.channelId, (counts.get(m.channelId) ?? 0) + 1);
    const msg = JSON.parse(new TextDecoder().decode(m.data));
    if (m.logTime > maxLog) maxLog = m.logTime;
    if (m.channelId === topics.get('/agent/1').id) byStep.set(msg.step, { msg, logTime: m.logTime });
  }
  assert.equal(BigInt(total), stats.messageCount, 'statistics message count');
  for (const [id, n] of stats.channelMessageCounts) assert.equal(BigInt(counts.get(id) ?? 0), n, `count ${id}`);
  const count = (topic) => counts.get(topics.get(topic).id) ?? 0;
  assert.equal(count('/scene/uavs'), steps, 'one scene per recorded step');
  assert.equal(count('/tf'), steps, 'one transform set per step');
  assert.equal(count('/uavsim/frame'), steps, 'one frame per step');
  for (let i = 0; i < agents; ++i) assert.equal(count(`/agent/${i}`), steps, `/agent/${i}`);
  assert.equal(count('/events'), events, 'one log message per recorded event');
  assert.ok(count('/scene/markers') >= 1, 'markers');

  // One position, bit for bit, at a step in the middle; its log time is
  // simulated time.
  const got = byStep.get(midStep);
  assert.ok(got, `/agent/1 has step ${midStep}`);
  assert.deepEqual(got.msg.position_enu_m, { x, y, z }, `position of agent 1 at step ${midStep}`);
  assert.equal(got.msg.status, status);
  assert.equal(got.logTime, BigInt(Math.round(midStep * dt * 1e9)), 'log time = simulated time');
  assert.ok(maxLog >= BigInt(Math.round(lastStep * dt * 1e9)), 'the last step is in the file');

  // Decisions (distributed and in-process records carry them): tau and r_res.
  assert.equal((got.msg.decision?.obstacles ?? []).length, decisionRows, 'obstacle decisions at the step');

  // Data section CRC, recomputed here from the bytes.
  assert.ok(reader.dataSectionCrc !== undefined, 'the data end record has a CRC');
  const dataEnd = buf.length - 8 - (1 + 8 + 20);  // before the footer
  const footerView = new DataView(buf.buffer, buf.byteOffset + dataEnd + 9, 20);
  const summaryStart = Number(footerView.getBigUint64(0, true));
  assert.equal(buf[summaryStart - 13], 0x0f, 'data end record precedes the summary');
  assert.equal(crc32(buf.subarray(0, summaryStart - 13)), reader.dataSectionCrc, 'data section CRC');

  // A streaming reader (no index) reads the same messages, checking chunk CRCs.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(buf);
  let streamed = 0;
  for (let r; (r = stream.nextRecord());) if (r.type === 'Message') ++streamed;
  assert.ok(stream.done(), 'stream reader reached the footer');
  assert.equal(streamed, total, 'streamed messages');

  console.log(`mcap ok: ${total} messages on ${topics.size} channels, ${steps} steps, ${events} events; ` +
              `agent 1 at step ${midStep}: (${x}, ${y}, ${z})`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
