// It degrades well: the server goes away -> a reconnecting banner, the page keeps rendering;
// the server comes back on the same port -> the page rejoins by itself. A goal set by a click
// on the ground in goal mode reaches every member. Over https/wss with the server's
// self-signed certificate (what a headset needs for WebXR) the page works the same.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { launchBrowser, openApp, serverAndBrowser, startServer, summary, waitForSummary } from './support.mjs';

test('a reconnecting banner while the server is gone, and a rejoin when it is back', async (t) => {
  let server = await startServer();
  t.after(() => server.stop());
  const browser = await launchBrowser();
  t.after(() => browser.close());
  const { page, logs } = await openApp(browser, server.url, { role: 'operator', name: 'patient' });
  const first = await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null, 'joined', 20000, logs);
  const port = new URL(server.url).port;
  await server.stop();
  await waitForSummary(page, (s) => s.connection === 'reconnecting', 'the reconnecting state', 10000, logs);
  assert.equal(await page.isVisible('#banner'), true, 'the banner shows');
  assert.match(await page.textContent('#banner'), /Reconnecting/);
  // The page keeps rendering, never frozen: a few more frames while the server is gone.
  const framesBefore = await page.evaluate(() => window.__flockxr.frameStats().total);
  await page.waitForFunction((n) => window.__flockxr.frameStats().total >= n + 3, framesBefore, { timeout: 15000 });

  server = await startServer([], { port });
  const back = await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null && s.drones === 3, 'the rejoin', 20000, logs);
  assert.equal(back.iHold, false, 'a new member, without the old lease');
  assert.equal(await page.isVisible('#banner'), false, 'the banner is gone');
  assert.ok(first.memberId !== null);
});

test('goal mode: a click on the ground sets the final goal for every member', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const op = await openApp(browser, server.url, { role: 'operator', name: 'setter' });
  const watcher = await openApp(browser, server.url, { role: 'spectator', name: 'watcher' });
  await waitForSummary(op.page, (s) => s.memberId !== null && s.goalVisible, 'joined with the goal', 20000, op.logs);
  await waitForSummary(watcher.page, (s) => s.memberId !== null && s.goalVisible, 'watcher joined', 20000, watcher.logs);
  await op.page.click('#btn-take');
  await waitForSummary(op.page, (s) => s.iHold, 'holding', 5000, op.logs);
  await op.page.click('#btn-goal');
  const at = await op.page.evaluate(() => window.__flockxr.screenOfInertial(3, 1.5, 0));
  await op.page.mouse.click(at.x, at.y);
  const seen = await waitForSummary(watcher.page, (s) => Math.abs(s.goal.x - 3) < 0.2 && Math.abs(s.goal.y - 1.5) < 0.2, 'the new goal at the watcher', 5000, watcher.logs);
  assert.ok(seen.goal.z >= 0.5, `goal at flight height, z ${seen.goal.z}`);
  assert.equal((await summary(op.page)).lastError, null);
});

test('over https and wss with a self-signed certificate the page joins and shows the team', async (t) => {
  const { server, browser } = await serverAndBrowser(t, ['--tls-self-signed']);
  assert.match(server.url, /^https:/);
  const { page, logs } = await openApp(browser, server.url, { role: 'spectator', name: 'secure' }, { ignoreHTTPSErrors: true });
  const s = await waitForSummary(page, (n) => n.connection === 'open' && n.memberId !== null && n.drones === 3 && n.voxels > 0, 'joined over wss', 30000, logs);
  assert.equal(s.badFrames, 0);
  assert.equal(await page.evaluate(() => window.isSecureContext), true);
});
