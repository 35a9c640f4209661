// Desktop mode: the operator takes control, drags the red marker with the mouse, and the
// server's team moves toward it (the barycentre it reports comes nearer the marker).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { join } from 'node:path';
import { artifacts, distance, dragMouse, openApp, serverAndBrowser, summary, waitForSummary } from './support.mjs';

test('dragging the marker pulls the team toward it', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const { page, logs } = await openApp(browser, server.url, { role: 'operator', name: 'desk' });
  await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null && s.drones === 3, 'joined with drones', 20000, logs);

  await page.click('#btn-take');
  const holding = await waitForSummary(page, (s) => s.iHold, 'holding control', 5000, logs);
  const start = holding.barycenter;

  // Drag the marker from the barycentre 1.5 m along +x, on the horizontal plane.
  const from = await page.evaluate(() => window.__flockxr.screenOf('marker'));
  const to = await page.evaluate((b) => window.__flockxr.screenOfInertial(b.x + 1.5, b.y, b.z), start);
  await dragMouse(page, from, to, 15);

  const dropped = await summary(page);
  assert.ok(dropped.marker, 'the marker stands where it was dropped');
  assert.ok(Math.abs(dropped.marker.x - (start.x + 1.5)) < 0.3, `marker x ${dropped.marker.x} near ${start.x + 1.5}`);
  const before = distance(start, dropped.marker);
  const moved = await waitForSummary(page, (s) => distance(s.barycenter, dropped.marker) < before - 0.5, 'the team moving toward the marker', 20000, logs);
  assert.ok(moved.barycenter.x > start.x + 0.4, `barycentre x ${moved.barycenter.x} moved from ${start.x}`);
  assert.equal(moved.lastError, null, 'no command refused');
  await page.screenshot({ path: join(artifacts, 'desktop_drag.png') });
});
