// The live page in headless Chromium (Debian's, driven by playwright-core)
// during a real distributed run: it must show the UAVs. Checks the page's
// own state (window.uavsim): one UAV marker per agent, each drawn on screen
// (the pixel at its projected centre is not background), the picture not
// blank, the step advancing; with a huge threshold every pair is
// highlighted. Saves a screenshot.
// Usage: node live_page_test.cjs UAVSIM SCENARIO PORT DOMAIN AGENTS SCREENSHOT.png [MIN_STEP [QUERY]]
'use strict';
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { chromium } = require('playwright-core');
const { waitForPort, startRun, deadline } = require('./harness.cjs');

const [uavsim, scenario, portArg, domain, agentsArg, shotPath, minStepArg, query = ''] = process.argv.slice(2);
const port = Number(portArg);
const agents = Number(agentsArg);
const minStep = Number(minStepArg ?? 12);
deadline(150000, 'live page test');

// Flags known to work headless as root on these machines (no GPU, closed network).
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader'];

async function main() {
  const run = startRun({ uavsim, scenario, port, domain, extra: ['--realtime'] });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'uavsim-chromium-'));
  let browser;
  try {
    await waitForPort(port, 30000);
    browser = await chromium.launchPersistentContext(profile, {
      executablePath: process.env.UAVSIM_CHROMIUM || '/usr/bin/chromium', headless: true, args: CHROMIUM_ARGS,
      viewport: { width: 1280, height: 720 },
    });
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`http://127.0.0.1:${port}/${query}`);
    // Step k reached and several frames in (a page that joins late may see
    // step k in its first frame); a timeout here fails the test.
    await page.waitForFunction((k) => window.uavsim && window.uavsim.step >= k && window.uavsim.frames >= 3, minStep,
      { timeout: 90000 });
    const s = await page.evaluate(() => ({
      renderer: uavsim.renderer, error: uavsim.error, markers: uavsim.markerCount, agents: uavsim.agents,
      onScreen: uavsim.markersOnScreen(), lit: uavsim.litFraction(), step: uavsim.step, time_s: uavsim.time_s,
      frames: uavsim.frames, connected: uavsim.connected, scenario: uavsim.scenario,
    }));
    await page.screenshot({ path: shotPath });
    assert.deepEqual(errors, [], 'no script errors');
    assert.ok(s.connected, 'connected to the live server');
    assert.equal(s.agents, agents, 'agents in the frames');
    assert.equal(s.markers, agents, 'one UAV marker per agent in the scene');
    assert.equal(s.onScreen, agents, 'every UAV marker drawn on screen');
    assert.ok(s.lit > 0.003, `not blank (${(100 * s.lit).toFixed(2)} % of pixels drawn)`);
    assert.ok(s.frames >= 3, 'several frames received');
    const stepBefore = s.step;
    await page.waitForFunction((k) => window.uavsim.step > k, stepBefore, { timeout: 10000 });
    assert.ok(fs.statSync(shotPath).size > 20000, 'a screenshot with content');

    // Every pair highlighted below a threshold larger than the scene.
    const all = await browser.newPage();
    await all.goto(`http://127.0.0.1:${port}/?threshold=1e9`);
    await all.waitForFunction(() => window.uavsim && window.uavsim.frames >= 2, null, { timeout: 20000 });
    const pairs = await all.evaluate(() => uavsim.closePairs.length);
    const live = await all.evaluate(() => uavsim.agents);
    assert.equal(pairs, (live * (live - 1)) / 2, 'every pair below the threshold is highlighted');
    console.log(`live page ok (${s.renderer}${s.error ? `: ${s.error}` : ''}): ${s.scenario} step ${s.step} ` +
                `t = ${s.time_s} s, ${s.markers} UAV markers, ${s.onScreen} on screen, ` +
                `${(100 * s.lit).toFixed(2)} % of pixels drawn; screenshot ${shotPath}`);
  } finally {
    if (browser) await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
    await run.stop();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
