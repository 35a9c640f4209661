// Shared session: a spectator page cannot move the team (its controls are off and the server
// refuses what it sends); two operator pages hand control over by a takeover request that the
// holder grants; each sees the other's marker.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openApp, serverAndBrowser, summary, waitForSummary } from './support.mjs';

test('a spectator cannot move the team', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const { page, logs } = await openApp(browser, server.url, { role: 'spectator', name: 'watcher' });
  await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null && s.drones === 3, 'joined', 20000, logs);
  assert.equal(await page.isVisible('#btn-take'), false, 'no take button for spectators');
  const before = await summary(page);
  assert.equal(await page.evaluate(() => window.__flockxr.take()), false, 'the client refuses locally');
  // Drag on the marker anyway: nothing may move.
  const from = await page.evaluate(() => window.__flockxr.screenOf('marker'));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 200, from.y, { steps: 10 });
  await page.mouse.up();
  await page.waitForTimeout(1500);
  const after = await summary(page);
  assert.equal(after.holder, null, 'nobody holds control');
  assert.equal(after.marker, null, 'a spectator has no marker');
  assert.ok(Math.hypot(after.barycenter.x - before.barycenter.x, after.barycenter.y - before.barycenter.y) < 0.1, 'the team held');
});

test('control passes between two operators by a granted takeover', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const a = await openApp(browser, server.url, { role: 'operator', name: 'alice' });
  const b = await openApp(browser, server.url, { role: 'operator', name: 'bob' });
  const sa = await waitForSummary(a.page, (s) => s.memberId !== null && s.drones === 3, 'alice joined', 20000, a.logs);
  const sb = await waitForSummary(b.page, (s) => s.memberId !== null, 'bob joined', 20000, b.logs);

  await a.page.click('#btn-take');
  await waitForSummary(b.page, (s) => s.holder === sa.memberId, 'bob sees alice holding', 5000, b.logs);
  assert.equal(await b.page.textContent('#btn-take'), 'Request takeover');
  await b.page.click('#btn-take');
  await waitForSummary(a.page, (s) => s.takeoverRequester === sb.memberId, 'alice sees bob asking', 5000, a.logs);
  assert.equal(await a.page.isVisible('#hud-request'), true, 'the request is shown to the holder');
  assert.match(await a.page.textContent('#hud-request'), /bob asks for control/);
  await a.page.click('#btn-grant');
  const bobHolds = await waitForSummary(b.page, (s) => s.iHold, 'bob holding', 5000, b.logs);
  assert.ok(bobHolds.epoch > 0);
  const aliceAfter = await waitForSummary(a.page, (s) => s.holder === sb.memberId && !s.iHold, 'alice sees bob holding', 5000, a.logs);
  assert.equal(aliceAfter.lastError, null);

  // Bob drags; alice sees his marker among the other members.
  const from = await b.page.evaluate(() => window.__flockxr.screenOf('marker'));
  await b.page.mouse.move(from.x, from.y);
  await b.page.mouse.down();
  await b.page.mouse.move(from.x + 120, from.y + 40, { steps: 8 });
  await b.page.mouse.up();
  await waitForSummary(a.page, (s) => s.otherMembers >= 1 && s.otherMarkers >= 1, "alice seeing bob's marker", 5000, a.logs);
});
