// The page loads from the real server, connects, joins, and shows the drones, the growing
// map and the plan; its screenshot is not blank.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { join } from 'node:path';
import { artifacts, canvasStats, openApp, serverAndBrowser, waitForSummary } from './support.mjs';

test('the page shows drones, voxels and a plan from the real server', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const { page, logs } = await openApp(browser, server.url, { role: 'spectator', name: 'viewer' });
  const s = await waitForSummary(page, (s) => s.connection === 'open' && s.memberId !== null && s.drones === 3 && s.voxels > 50 && s.planPoints > 1 && s.goalVisible, 'drones, voxels, a plan and the goal', 30000, logs);
  assert.match(await page.textContent('#hud-xr'), /desktop mode/, 'no headset: the note says desktop mode');
  const context = `summary ${JSON.stringify(s)}\nconsole:\n${logs.join('\n')}`;
  assert.deepEqual([...s.droneIds].sort(), ['drone0', 'drone1', 'drone2'], context);
  assert.equal(s.badFrames, 0, context);
  assert.equal(s.mapVersionGaps, 0, context);
  const grown = await waitForSummary(page, (n) => n.mapVersion > s.mapVersion, 'a map delta', 20000, logs);
  assert.ok(grown.teamUpdates > s.teamUpdates, 'team state keeps arriving');
  // Bad frames are refused with a reason, never thrown (the connection logs and skips them).
  const bad = await page.evaluate(() => [
    window.__flockxr.decodeFrame([1, 2, 3]),
    window.__flockxr.decodeFrame([12, 0, 0, 0, 88, 88, 88, 88, 0, 0, 0, 0]),
    window.__flockxr.decodeFrame([12, 0, 0, 0, 70, 88, 82, 49, 255, 255, 255, 127]),
  ]);
  assert.deepEqual(bad.map((d) => d.ok), [false, false, false]);
  assert.match(bad[0].reason, /too short/);
  assert.match(bad[1].reason, /FXR1/);
  assert.match(bad[2].reason, /corrupt|version|not one the server sends/);
  const file = join(artifacts, 'page_loads.png');
  await page.screenshot({ path: file });
  const shown = await canvasStats(page);
  assert.ok(shown.distinctColors > 20 && shown.differentFraction > 0.05, `the scene looks blank (${JSON.stringify(shown)}), see ${file}`);
});
