// Shared by the live-view tests: starts `uavsim run SCENARIO --live PORT` on
// a DDS domain of its own, waits (bounded) for the live port, and stops the
// run by its PID (SIGTERM, then SIGKILL) whatever happens to the test.
'use strict';
const { spawn } = require('node:child_process');
const net = require('node:net');

// An unref'd sleep does not keep the process alive once all else is done
// (a timeout raced against something that usually wins first).
function sleep(ms, { unref = false } = {}) {
  return new Promise((r) => {
    const t = setTimeout(r, ms);
    if (unref) t.unref();
  });
}

async function waitForPort(port, timeoutMs) {
  const until = Date.now() + timeoutMs;
  while (Date.now() < until) {
    const ok = await new Promise((resolve) => {
      const s = net.connect(port, '127.0.0.1');
      s.once('connect', () => { s.destroy(); resolve(true); });
      s.once('error', () => resolve(false));
    });
    if (ok) return;
    await sleep(100);
  }
  throw new Error(`live port ${port} not listening after ${timeoutMs} ms`);
}

// Returns { child, log(), exited: Promise<code> }.
function startRun({ uavsim, scenario, port, domain, record, extra = [] }) {
  const args = ['run', scenario, '--live', String(port), '--domain', String(domain), ...extra];
  if (record) args.push('--record', record);
  const child = spawn(uavsim, args, { stdio: ['ignore', 'pipe', 'pipe'], detached: true });
  let out = '';
  child.stdout.on('data', (d) => { out += d; });
  child.stderr.on('data', (d) => { out += d; });
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve(code ?? signal)));
  const stop = async () => {
    if (child.exitCode !== null || child.signalCode !== null) return;
    // uavsim stops the processes it started; if it does not, its process
    // group (it and they) is killed.
    try { process.kill(child.pid, 'SIGTERM'); } catch (e) { /* gone */ }
    const done = await Promise.race([exited.then(() => true), sleep(8000, { unref: true }).then(() => false)]);
    if (!done) {
      try { process.kill(-child.pid, 'SIGKILL'); } catch (e) { /* gone */ }
    }
  };
  process.on('exit', () => {
    if (child.exitCode === null && child.signalCode === null) {
      try { process.kill(-child.pid, 'SIGKILL'); } catch (e) { /* gone */ }
    }
  });
  return { child, log: () => out, exited, stop };
}

// Fails the test after `ms` whatever it waits for.
function deadline(ms, what) {
  const t = setTimeout(() => {
    console.error(`timeout: ${what} not done after ${ms} ms`);
    process.exit(1);
  }, ms);
  t.unref();
}

module.exports = { sleep, waitForPort, startRun, deadline };
