// The live server as Foxglove sees it: during a real distributed run
// (`uavsim run --live PORT`), a foxglove.websocket.v1 client (npm `ws`)
// gets serverInfo and the advertised channels with Foxglove's schema names,
// subscribes to /uavsim/frame, /scene/uavs and /agent/0, decodes binary
// message-data frames (subscription id, simulated time) and their JSON,
// sees time advance, and gets nothing more after unsubscribing. A client
// without the subprotocol is refused, and the page is served over HTTP.
// Meanwhile a second client (stalled_client.py, with a small fixed receive
// buffer) subscribes to every channel and never reads:
// the run must still end with the state hash of the same scenario run in
// process, and the monitor must report frames dropped for that client.
// Usage: node live_ws_test.cjs UAVSIM SCENARIO PORT DOMAIN
'use strict';
const assert = require('node:assert/strict');
const http = require('node:http');
const path = require('node:path');
const { spawn } = require('node:child_process');
const WebSocket = require('ws');
const { sleep, waitForPort, startRun, deadline } = require('./harness.cjs');

const [uavsim, scenario, portArg, domainArg] = process.argv.slice(2);
const inProcess = require('node:child_process').execFileSync(uavsim, ['run', '--in-process', scenario],
  { encoding: 'utf8' });
const goldenHash = /state hash:? ([0-9a-f]{16})/.exec(inProcess)[1];
const port = Number(portArg);
deadline(120000, 'live WebSocket test');

function get(path) {
  return new Promise((resolve, reject) => {
    http.get({ host: '127.0.0.1', port, path }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode, type: res.headers['content-type'], body }));
    }).on('error', reject);
  });
}

async function main() {
  const run = startRun({ uavsim, scenario, port, domain: domainArg, extra: ['--realtime', '--speed', '4'] });
  try {
    await waitForPort(port, 30000);

    const page = await get('/');
    assert.equal(page.status, 200);
    assert.match(page.body, /uavsim live/);
    assert.equal((await get('/three/three.module.js')).status, 200, 'three.js served from web/node_modules');
    assert.equal((await get('/package.json')).status, 404, 'only page files are served');

    // Without the subprotocol: refused.
    const refused = await new Promise((resolve) => {
      const bad = new WebSocket(`ws://127.0.0.1:${port}/`);
      bad.on('unexpected-response', (req, res) => resolve(res.statusCode));
      bad.on('open', () => { bad.close(); resolve('open'); });
      bad.on('error', () => resolve('error'));
    });
    assert.equal(refused, 400, 'a client without foxglove.websocket.v1 is refused');

    const ws = new WebSocket(`ws://127.0.0.1:${port}/`, ['foxglove.websocket.v1']);
    const texts = [];
    const binaries = [];
    ws.on('message', (data, isBinary) => {
      if (isBinary) binaries.push(Buffer.from(data));
      else texts.push(JSON.parse(data.toString()));
    });
    await new Promise((resolve, reject) => { ws.once('open', resolve); ws.once('error', reject); });
    assert.equal(ws.protocol, 'foxglove.websocket.v1', 'negotiated subprotocol');

    const waitFor = async (pred, ms, what) => {
      const until = Date.now() + ms;
      while (Date.now() < until) {
        const v = pred();
        if (v) return v;
        await sleep(50);
      }
      throw new Error(`${what}: not within ${ms} ms\n${run.log()}`);
    };
    const info = await waitFor(() => texts.find((t) => t.op === 'serverInfo'), 5000, 'serverInfo');
    assert.ok(info.capabilities.includes('time'));
    assert.equal(texts[0].op, 'serverInfo', 'serverInfo comes first');
    // Channels: advertised once the run is assigned (maybe after we connect).
    const channels = new Map();
    await waitFor(() => {
      for (const t of texts) if (t.op === 'advertise') for (const c of t.channels) channels.set(c.topic, c);
      return channels.has('/uavsim/frame');
    }, 30000, 'advertise of /uavsim/frame');
    assert.equal(channels.get('/scene/uavs').schemaName, 'foxglove.SceneUpdate');
    assert.equal(channels.get('/scene/markers').schemaName, 'foxglove.SceneUpdate');
    assert.equal(channels.get('/tf').schemaName, 'foxglove.FrameTransforms');
    assert.equal(channels.get('/events').schemaName, 'foxglove.Log');
    assert.equal(channels.get('/agent/0').schemaName, 'uavsim.AgentStep');
    for (const c of channels.values()) {
      assert.equal(c.encoding, 'json');
      assert.equal(c.schemaEncoding, 'jsonschema');
      JSON.parse(c.schema);
    }

    // The stalled client: subscribes to everything, then stops reading, with
    // a small fixed receive buffer (stalled_client.py) so that it falls
    // behind whatever the kernel's buffer autotuning would allow.
    const stalled = spawn('python3', [path.join(__dirname, 'stalled_client.py'), String(port),
      [...channels.values()].map((c) => c.id).join(',')], { stdio: ['ignore', 'pipe', 'inherit'] });
    process.on('exit', () => { try { stalled.kill('SIGKILL'); } catch (e) { /* gone */ } });
    await new Promise((resolve, reject) => {
      stalled.stdout.once('data', resolve);
      stalled.once('exit', (code) => reject(new Error(`stalled_client.py exited ${code} before subscribing`)));
    });

    const subs = { frame: 7, scene: 8, agent: 9 };
    ws.send(JSON.stringify({ op: 'subscribe', subscriptions: [
      { id: subs.frame, channelId: channels.get('/uavsim/frame').id },
      { id: subs.scene, channelId: channels.get('/scene/uavs').id },
      { id: subs.agent, channelId: channels.get('/agent/0').id },
    ] }));
    const decoded = () => binaries.filter((b) => b[0] === 1).map((b) => ({
      sub: b.readUInt32LE(1), t: b.readBigUInt64LE(5), msg: JSON.parse(b.subarray(13).toString()),
    }));
    const frames = await waitFor(() => {
      const f = decoded().filter((d) => d.sub === subs.frame);
      return f.length >= 3 ? f : null;
    }, 30000, 'three /uavsim/frame messages');
    const last = frames[frames.length - 1];
    assert.ok(last.msg.agents.length >= 2, 'agents in the frame');
    assert.equal(last.t, BigInt(Math.round(last.msg.step * last.msg.dt_s * 1e9)), 'timestamp = simulated time');
    assert.ok(frames[frames.length - 1].msg.step > frames[0].msg.step, 'steps advance');
    for (const a of last.msg.agents) {
      assert.ok(Number.isFinite(a.x) && Number.isFinite(a.y) && Number.isFinite(a.z), 'a position');
    }
    const scene = await waitFor(() => decoded().find((d) => d.sub === subs.scene), 10000, '/scene/uavs');
    assert.equal(scene.msg.entities.filter((e) => e.id.startsWith('uav/')).length, last.msg.agents.length);
    assert.ok(scene.msg.entities[0].spheres[0].size.x > 0, 'a sphere of the UAV radius');
    const agent = await waitFor(() => decoded().find((d) => d.sub === subs.agent && d.msg.step > 0), 10000,
      '/agent/0 after step 0');
    assert.equal(agent.msg.agent, 0);
    assert.ok('decision' in agent.msg, 'the agent channel carries the decision');
    assert.ok(binaries.some((b) => b[0] === 2), 'time frames');

    // A malformed request gets a status message; the connection stays.
    ws.send('not json');
    const status = await waitFor(() => texts.find((t) => t.op === 'status'), 5000, 'status for a malformed request');
    assert.equal(status.level, 2);
    assert.match(status.message, /malformed request/);

    // Unsubscribe: after the frames already on their way, no more.
    ws.send(JSON.stringify({ op: 'unsubscribe', subscriptionIds: [subs.frame, subs.scene, subs.agent] }));
    await sleep(1000);
    const before = decoded().length;
    await sleep(1500);
    const after = decoded().length;
    assert.equal(after, before, 'no message data after unsubscribe');
    ws.close();
    // The run goes on to its end despite the stalled client.
    const code = await Promise.race([run.exited, sleep(60000, { unref: true }).then(() => 'still running')]);
    assert.equal(code, 0, `the run ends by itself (exit ${code})\n${run.log()}`);
    const hash = /state hash: ([0-9a-f]{16})/.exec(run.log());
    assert.ok(hash, `a state hash\n${run.log()}`);
    assert.equal(hash[1], goldenHash, 'the golden state hash with a stalled live client');
    const stats = /live view: (\d+) steps in, (\d+) shown, (\d+) clients, (\d+) frames dropped/.exec(run.log());
    assert.ok(stats, `the monitor reports the live view\n${run.log()}`);
    // (It failed twice under load, each time with nothing to tell why: the
    // run's whole log goes with the message now.)
    assert.ok(Number(stats[4]) > 0,
      `frames dropped for the stalled client (it did fall behind): ${stats[0]}\n${run.log()}`);
    assert.ok(Number(stats[2]) > 0 && Number(stats[2]) <= Number(stats[1]), 'steps shown');
    stalled.kill('SIGTERM');
    console.log(`${stats[0]}`);
    console.log(`live ws ok: ${channels.size} channels, ${frames.length} frames, last step ${last.msg.step} ` +
                `(t = ${last.msg.time_s} s), ${last.msg.agents.length} agents`);
  } finally {
    await run.stop();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
