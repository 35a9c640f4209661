// The autopilot panel against a simulated PX4 fleet (flockxr-dronesim, px4 profile, on the
// loopback DDS domain FLOCKXR_DDS_DOMAIN): an admin arms drone0 and switches it to offboard
// from the page, a disarm needs a second click, and every member sees PX4's answers; an
// operator's page shows no actions.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { artifacts, launchBrowser, openApp, startServer, summary, waitForSummary } from './support.mjs';

const { FLOCKXR_DRONESIM: dronesim, FLOCKXR_SCENARIOS: scenarios, FLOCKXR_DDS_DOMAIN: domain } = process.env;

/// The fleet scenario with every drone in the px4 profile, in a folder of its own.
function px4Scenario() {
  const dir = mkdtempSync(join(tmpdir(), 'flockxr-px4-'));
  const fleet = readFileSync(join(scenarios, 'fleet.yaml'), 'utf8')
    .replace(/^base: paper\.yaml/m, `base: ${join(scenarios, 'paper.yaml')}`)
    .replaceAll('link: dds}', 'link: dds, profile: px4}');
  assert.equal(fleet.match(/profile: px4/g)?.length, 3, 'every drone of fleet.yaml in the px4 profile');
  const file = join(dir, 'px4.yaml');
  writeFileSync(file, fleet);
  return { dir, file };
}

test('an admin arms a simulated PX4 and switches it to offboard; every member sees its answers', async (t) => {
  assert.ok(dronesim && scenarios && domain, 'FLOCKXR_DRONESIM, FLOCKXR_SCENARIOS and FLOCKXR_DDS_DOMAIN are set');
  const scenario = px4Scenario();
  t.after(() => rmSync(scenario.dir, { recursive: true, force: true }));
  const server = await startServer(['--scenario', scenario.file, '--dds-domain', domain]);
  t.after(() => server.stop());
  const sim = spawn(dronesim, ['--scenario', scenario.file, '--domain', domain], { stdio: 'ignore' });
  t.after(() => sim.kill('SIGTERM'));
  const browser = await launchBrowser();
  t.after(() => browser.close());

  const admin = await openApp(browser, server.url, { role: 'admin', name: 'flight-director' });
  const operator = await openApp(browser, server.url, { role: 'operator', name: 'pilot' });
  await waitForSummary(admin.page, (s) => s.drones === 3 && s.autopilotShown, 'the admin sees three drones and the autopilot panel', 30000, admin.logs);
  const op = await waitForSummary(operator.page, (s) => s.drones === 3, 'the operator sees three drones', 30000, operator.logs);
  assert.equal(op.autopilotShown, false, "an operator's page shows no autopilot actions");

  await admin.page.selectOption('#drone-select', 'drone0');
  await admin.page.click('#btn-arm');
  await waitForSummary(admin.page, (s) => s.droneReports.some((r) => /^drone0: PX4 accepted arm/.test(r)), "PX4's answer to arm", 15000, admin.logs);
  await admin.page.click('#btn-offboard');
  await waitForSummary(admin.page, (s) => s.droneReports.some((r) => /^drone0: PX4 armed, mode offboard/.test(r)), 'drone0 armed in offboard', 15000, admin.logs);
  await waitForSummary(operator.page, (s) => s.droneReports.some((r) => /^drone0: PX4 armed, mode offboard/.test(r)), "the operator sees drone0's state", 15000, operator.logs);

  // A disarm needs a second click: the first only asks.
  const disarmed = (s) => s.droneReports.some((r) => /^drone0: PX4 disarmed/.test(r));
  await admin.page.click('#btn-disarm');
  assert.equal(await admin.page.textContent('#btn-disarm'), 'Disarm? Click again');
  await admin.page.waitForTimeout(1500);
  assert.equal(disarmed(await summary(admin.page)), false, 'one click sent no disarm');
  await admin.page.click('#btn-disarm');
  await waitForSummary(admin.page, disarmed, 'drone0 disarmed after the second click', 15000, admin.logs);
  await admin.page.screenshot({ path: join(artifacts, 'drone_actions.png') });
  const last = await summary(admin.page);
  assert.equal(last.lastError, null, `no error: ${last.lastError}`);
});
