// The page checks its URL parameters before it joins and never joins silently as something
// else: a wrong role, an unknown session, a malformed name, ws, align or an unknown parameter
// are shown in the middle of the page with what would be valid (the server's sessions from GET
// /api/sessions, the three roles) and links that fix them; nothing connects. When the server
// refuses the hello (a wrong token, a closed role), its reason is what the page shows, and the
// page stops there instead of retrying or showing a later, misleading error.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { artifacts, openApp, serverAndBrowser, summary, waitForSummary } from './support.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const scenario = resolve(here, '../../deploy/scenarios/paper.yaml');

/// Clicks a link of the panel and waits for the page it opens.
async function follow(page, selector) {
  const before = page.url();
  await Promise.all([page.waitForURL((u) => u.href !== before, { timeout: 30000 }), page.click(selector)]);
  await page.waitForFunction(() => window.__flockxr !== undefined, null, { timeout: 60000 });
}

/// The panel's title and lines as the page shows them.
const panel = (page) => page.evaluate(() => ({ title: document.getElementById('problems-title').textContent, text: document.getElementById('problems').innerText, links: [...document.querySelectorAll('#problems a')].map((a) => ({ label: a.textContent, href: a.href })) }));

test('a wrong role or an unknown session is shown with what is valid, and nothing joins', async (t) => {
  const { server, browser } = await serverAndBrowser(t);

  // ?role=pilot: before, the page joined as a spectator without a word.
  const pilot = await openApp(browser, server.url, { role: 'pilot', name: 'newcomer' });
  const s = await waitForSummary(pilot.page, (n) => n.problemsShown, 'the problems panel', 10000, pilot.logs);
  assert.equal(await pilot.page.isVisible('#problems'), true);
  assert.match(s.problems[0], /role "pilot" is not a role/);
  assert.match(s.problems[0], /operator.*spectator.*admin/);
  const shown = await panel(pilot.page);
  assert.match(shown.title, /cannot join/);
  assert.deepEqual(shown.links.map((l) => l.label), ['role=operator', 'role=spectator', 'role=admin']);
  await pilot.page.waitForTimeout(1500);
  const still = await summary(pilot.page);
  assert.equal(still.memberId, null, 'it never joined');
  assert.equal(still.connection, 'closed');
  assert.match(still.banner, /Not joined/);
  await pilot.page.screenshot({ path: join(artifacts, 'url_params_role.png') });
  // The link fixes it: the page joins as a spectator, and says so.
  await follow(pilot.page, '#problems a:text("role=spectator")');
  const fixed = await waitForSummary(pilot.page, (n) => n.memberId !== null, 'joined after the fix', 20000, pilot.logs);
  assert.equal(fixed.joinedRole, 'spectator');
  assert.equal(fixed.problemsShown, false);

  // ?session=nope: before, "join the session with hello first" over an empty scene.
  const nope = await openApp(browser, server.url, { session: 'nope', role: 'spectator' });
  const n = await waitForSummary(nope.page, (x) => x.problemsShown, 'the problems panel', 10000, nope.logs);
  assert.match(n.problems.join('\n'), /no session named "nope"/);
  assert.match(n.problems.join('\n'), /a session of this server: paper/);
  const links = (await panel(nope.page)).links;
  assert.deepEqual(links.map((l) => l.label), ['session=paper']);
  assert.equal(n.lastError, null, 'no hello was sent, so no server error');
  assert.doesNotMatch(await nope.page.innerText('body'), /hello first/);
  await nope.page.screenshot({ path: join(artifacts, 'url_params_session.png') });
  await follow(nope.page, '#problems a');
  await waitForSummary(nope.page, (x) => x.memberId !== null && x.session === 'paper', 'joined paper after the fix', 20000, nope.logs);
});

test('every malformed parameter is listed at once', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const params = { role: 'Operator', name: '', ws: 'http://127.0.0.1:1/ws', align: '1,2', antialias: 'yes', roel: 'spectator' };
  const { page, logs } = await openApp(browser, server.url, params);
  const s = await waitForSummary(page, (x) => x.problemsShown, 'the problems panel', 10000, logs);
  const text = s.problems.join('\n');
  for (const expected of [/"roel" is not a parameter/, /role "Operator" is not a role/, /name is empty/, /ws "http:\/\/127\.0\.0\.1:1\/ws" is not a ws:\/\/ or wss:\/\/ URL/, /align="1,2" is not tx,ty,tz,yawDeg,scale/, /antialias "yes" is neither 0 nor 1/])
    assert.match(text, expected);
  assert.equal(s.problems.length, 6, text);
  assert.match((await panel(page)).title, /6 parameters to fix/);
  assert.equal(s.memberId, null);

  // A name the server would cut short, and a session named twice.
  const more = await openApp(browser, server.url, {}, {});
  await more.page.goto(`${server.url}/?name=${'x'.repeat(40)}&session=paper&session=other`);
  await more.page.waitForFunction(() => window.__flockxr !== undefined);
  const m = await waitForSummary(more.page, (x) => x.problemsShown, 'the problems panel', 10000, more.logs);
  assert.match(m.problems.join('\n'), /name is 40 characters long.*1 to 32 characters/);
  assert.match(m.problems.join('\n'), /session is given 2 times/);
});

test("the server's refusal of the hello is shown as it is, and the page stops there", async (t) => {
  // paper asks the operator's token and opens the spectator role without one; admin is closed.
  const dir = mkdtempSync(join(tmpdir(), 'flockxr-url-params-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const config = join(dir, 'server.yaml');
  writeFileSync(config, `lease:\n  stale_after_s: 10.0\nsessions:\n  - name: paper\n    scenario: ${scenario}\n    tokens:\n      operator: "s3cret"\n    open: [spectator]\n`);
  const { server, browser } = await serverAndBrowser(t, ['--config', config]);

  const op = await openApp(browser, server.url, { role: 'operator', name: 'no-token' });
  const s = await waitForSummary(op.page, (x) => x.connection === 'refused', 'the refusal', 15000, op.logs);
  assert.match(s.refusal, /^Unauthorized: wrong or missing token for the operator role/);
  assert.equal(await op.page.isVisible('#problems'), true);
  const shown = await panel(op.page);
  assert.match(shown.title, /refused to let this page join session "paper" as operator/);
  assert.match(shown.text, /Unauthorized: wrong or missing token for the operator role/);
  assert.match(shown.text, /token/);
  assert.ok(shown.links.some((l) => l.label === 'role=spectator'));
  assert.match(s.banner, /Not joined: the server refused \(Unauthorized: wrong or missing token/);
  await op.page.screenshot({ path: join(artifacts, 'url_params_refused.png') });
  // It stays the refusal: no retry, no later "join the session with hello first".
  await op.page.waitForTimeout(2500);
  const later = await summary(op.page);
  assert.equal(later.connection, 'refused');
  assert.match(later.lastError, /wrong or missing token/);
  assert.doesNotMatch(await op.page.innerText('body'), /hello first/);

  const admin = await openApp(browser, server.url, { role: 'admin', name: 'closed' });
  const a = await waitForSummary(admin.page, (x) => x.connection === 'refused', 'the refusal', 15000, admin.logs);
  assert.match(a.refusal, /^Unauthorized: the admin role is closed/);

  const ok = await openApp(browser, server.url, { role: 'operator', name: 'with-token', token: 's3cret' });
  const joined = await waitForSummary(ok.page, (x) => x.memberId !== null && x.drones === 3, 'joined with the token', 20000, ok.logs);
  assert.equal(joined.joinedRole, 'operator');
  assert.equal(joined.problemsShown, false);
  assert.equal(joined.refusal, null);
});
