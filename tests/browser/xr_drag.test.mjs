// Immersive mode on an emulated Quest 3 (iwer): enter VR, bring the right controller to the
// marker and squeeze (that asks for control), squeeze again to grab, move, release: the team
// follows the marker. Then a desktop operator asks for control: the headset's panel shows the
// request and the A button grants it.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { artifacts, distance, iwerScript, launchBrowser, openApp, serverAndBrowser, summary, waitForSummary } from './support.mjs';

const installQuest3 = `${readFileSync(iwerScript, 'utf8')}
window.__iwer = new IWER.XRDevice(IWER.metaQuest3);
window.__iwer.installRuntime({ forceInstall: true });`;

/// Waits for `n` more rendered frames (XR frames are what the emulated device's input reaches).
async function frames(page, n = 3) {
  const now = await page.evaluate(() => window.__flockxr.frameStats().total);
  await page.waitForFunction(([from, k]) => window.__flockxr.frameStats().total >= from + k, [now, n], { timeout: 20000 });
}

async function squeeze(page, value) {
  await page.evaluate((v) => window.__iwer.controllers.right.updateButtonValue('squeeze', v), value);
  await frames(page);
}

/// Moves the right controller and waits until the scene's controller is there (frame V [m]).
async function controllerTo(page, p) {
  await page.evaluate(([x, y, z]) => window.__iwer.controllers.right.position.set(x, y, z), p);
  await page.waitForFunction(
    ([x, y, z]) => window.__flockxr.controllers().some((c) => Math.hypot(c[0] - x, c[1] - y, c[2] - z) < 0.01),
    p,
    { timeout: 20000 },
  );
}

test('an emulated Quest 3 grabs the marker and drags the team', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const { page, logs } = await openApp(browser, server.url, { role: 'operator', name: 'quest' }, { initScripts: [installQuest3] });
  await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null && s.drones === 3, 'joined', 20000, logs);
  await page.waitForSelector('#VRButton', { timeout: 10000 });
  await page.click('#VRButton');
  await waitForSummary(page, (s) => s.xrPresenting && s.xrControllers >= 1, 'the immersive session with its controllers', 10000, logs);

  const marker = await page.evaluate(() => window.__flockxr.worldOf('marker'));
  await controllerTo(page, marker);
  await squeeze(page, 1);
  await squeeze(page, 0);
  const holding = await waitForSummary(page, (s) => s.iHold, 'control taken from VR', 5000, logs);

  const grabAt = await page.evaluate(() => window.__flockxr.worldOf('marker'));
  await controllerTo(page, grabAt);
  await squeeze(page, 1);
  await waitForSummary(page, (s) => s.xrGrabs === 1, 'the marker grabbed', 3000, logs);
  for (let i = 1; i <= 10; ++i) await controllerTo(page, [grabAt[0] + (1.5 * i) / 10, grabAt[1], grabAt[2]]);
  await squeeze(page, 0);

  const dropped = await summary(page);
  assert.ok(dropped.marker, 'the marker stands where it was let go');
  assert.ok(dropped.marker.x > holding.barycenter.x + 1.0, `marker x ${dropped.marker.x} moved with the controller`);
  const before = distance(holding.barycenter, dropped.marker);
  const moved = await waitForSummary(page, (s) => distance(s.barycenter, dropped.marker) < before - 0.5, 'the team following', 20000, logs);
  assert.equal(moved.lastError, null);
  await page.screenshot({ path: join(artifacts, 'xr_drag.png') });

  // Its own browser: a second page in the headset's browser would put the headset's page in the
  // background, where Chromium throttles its timers and the lease's keep-alives.
  const deskBrowser = await launchBrowser();
  t.after(() => deskBrowser.close());
  const desk = await openApp(deskBrowser, server.url, { role: 'operator', name: 'desk' });
  const deskJoined = await waitForSummary(desk.page, (s) => s.memberId !== null && s.holder === moved.memberId, 'the desk page sees the headset holding', 10000, desk.logs);
  await desk.page.click('#btn-take');
  await waitForSummary(
    page,
    (s) => s.takeoverRequester === deskJoined.memberId && s.xrPanel.some((line) => /desk asks: A grants/.test(line)),
    'the request on the headset panel',
    5000,
    logs,
  );
  await page.evaluate(() => window.__iwer.controllers.right.updateButtonValue('a-button', 1));
  await frames(page);
  await page.evaluate(() => window.__iwer.controllers.right.updateButtonValue('a-button', 0));
  await frames(page);
  await waitForSummary(desk.page, (s) => s.iHold, 'the desk page holding after the A button', 5000, desk.logs);
  await waitForSummary(page, (s) => !s.iHold && s.xrPanel.some((line) => /control: desk/.test(line)), 'the panel showing desk in control', 5000, logs);
});
