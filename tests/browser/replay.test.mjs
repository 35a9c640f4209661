// A recorded session replayed in the page: `flockxr-server --record DIR --run-for` records the
// paper scenario while a headless operator (flockxr-client --script) flies it and writes every
// TeamState's drones (--record-drones), then `flockxr-server --replay FILE` serves the recording.
// The page shows the timeline (never in a live session), says it is a replay, hides the live
// controls; dragging the slider to the middle seeks there (throttled seeks while dragging, one on
// release), and the drones drawn are those of the TeamState the page got after the seek, which
// is the recorded one at the ReplayStatus's session time (the operator's own record of the live
// run), and not where they started. Play, pause and the speed go through the server.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { execFileSync, spawn } from 'node:child_process';
import { copyFileSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { artifacts, dragMouse, launchBrowser, openApp, startServer, summary, waitForSummary } from './support.mjs';

const { FLOCKXR_SERVER: serverBinary, FLOCKXR_CLIENT: clientBinary, FLOCKXR_SCENARIOS: scenarios } = process.env;

/// The server's --help: does it record and replay yet?
function serverFlags() {
  try {
    return execFileSync(serverBinary, ['--help'], { encoding: 'utf8' });
  } catch (err) {
    return `${err.stdout ?? ''}${err.stderr ?? ''}`;
  }
}
const help = serverBinary ? serverFlags() : '';
const missing = ['--record', '--replay'].filter((flag) => !help.includes(flag));
const skip = missing.length > 0 ? `flockxr-server has no ${missing.join(' or ')} yet (the replay server is not built in)` : false;

/// Runs a process to its end; resolves with its output, rejects on a non-zero exit.
function run(binary, args, timeoutMs) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (c) => (output += c));
    child.stderr.on('data', (c) => (output += c));
    const timer = setTimeout(() => child.kill('SIGKILL'), timeoutMs);
    child.on('exit', (code, signal) => {
      clearTimeout(timer);
      if (code === 0) resolve(output);
      else reject(new Error(`${binary} ${args.join(' ')} ended with ${code ?? signal}:\n${output}`));
    });
  });
}

/// The operator's --record-drones CSV: TeamState time [s] -> the drones' positions by id.
function recordedDrones(file) {
  const [header, ...rows] = readFileSync(file, 'utf8').trim().split('\n');
  const col = Object.fromEntries(header.split(',').map((name, i) => [name, i]));
  const byTime = new Map();
  for (const row of rows) {
    const f = row.split(',');
    const t = Number(f[col.time_s]);
    if (!byTime.has(t)) byTime.set(t, {});
    byTime.get(t)[f[col.id]] = { x: Number(f[col.x]), y: Number(f[col.y]), z: Number(f[col.z]) };
  }
  return byTime;
}

const dist = (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);
const pad = (n) => String(n).padStart(2, '0');
const localDateTime = (unixS) => {
  const d = new Date(Math.floor(unixS) * 1000);
  return `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())} ${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
};

test('a recording replays in the page: the timeline seeks, and the drones are where the recording says', { skip }, async (t) => {
  assert.ok(clientBinary && scenarios, 'FLOCKXR_CLIENT and FLOCKXR_SCENARIOS are set');
  const dir = mkdtempSync(join(tmpdir(), 'flockxr-replay-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const recordings = join(dir, 'recordings');
  const dronesCsv = join(dir, 'drones.csv');
  const browser = await launchBrowser();
  t.after(() => browser.close());

  // 1. Record: the paper scenario, flown by the scripted operator, for a fixed time.
  const live = await startServer(['--record', recordings, '--run-for', '40']);
  t.after(() => live.stop());
  const port = new URL(live.url).port;
  // A page on the live session meanwhile: no timeline there, the live controls show.
  const watcher = await openApp(browser, live.url, { role: 'operator', name: 'live' });
  const operator = run(clientBinary, ['--port', port, '--role', 'operator', '--script', join(scenarios, 'paper.yaml'), '--duration', '30', '--record-drones', dronesCsv, '--quiet'], 60000);
  const l = await waitForSummary(watcher.page, (s) => s.memberId !== null && s.drones === 3 && s.teamUpdates > 50, 'the live session', 30000, watcher.logs);
  assert.equal(l.replayMode, false);
  assert.equal(l.timeline.shown, false, 'no timeline in a live session');
  assert.equal(await watcher.page.isVisible('#timeline'), false);
  assert.equal(l.takeShown, true, 'Take control shows in a live session');
  await watcher.context.close();
  await operator;
  await new Promise((resolve) => (live.child.exitCode !== null ? resolve() : live.child.once('exit', resolve)));
  assert.equal(live.child.exitCode, 0, `the recording server ended with ${live.child.exitCode}:\n${live.output()}`);
  const files = readdirSync(recordings).filter((f) => f.endsWith('.mcap'));
  assert.equal(files.length, 1, `one recording in ${recordings}: ${files.join(', ')}\n${live.output()}`);
  const recorded = recordedDrones(dronesCsv);
  assert.ok(recorded.size > 100, `the operator recorded ${recorded.size} team states`);

  // 2. Replay the directory, with a copy of the recording beside it (two sessions to pick from),
  // and open the page (no role: it asks for operator, the replay makes everyone a spectator;
  // no session: the server's first).
  const copy = files[0].replace(/\.mcap$/, '-copy.mcap');
  copyFileSync(join(recordings, files[0]), join(recordings, copy));
  const replay = await startServer(['--replay', recordings]);
  t.after(() => replay.stop());
  const { page, logs } = await openApp(browser, replay.url, { name: 'historian' });
  const first = await waitForSummary(page, (s) => s.replay !== null && s.timeline.shown && s.drones === 3, 'the timeline and the drones', 30000, logs);
  const context = () => `console:\n${logs.slice(-20).join('\n')}`;
  assert.equal(first.joinedRole, 'spectator');
  assert.equal(first.replay.recording, files[0]);
  assert.match(first.hudTitle, new RegExp(`^REPLAY · ${files[0].replace(/\./g, '\\.')}$`));
  assert.equal(first.takeShown, false, 'no Take control in a replay');
  assert.equal(first.goalShown, false, 'no Set goal in a replay');
  assert.equal(first.autopilotShown, false, 'no autopilot in a replay');
  assert.equal(first.markerShown, false, 'no marker of mine in a replay');
  assert.equal(first.problemsShown, false);
  const duration = first.replay.durationS;
  assert.ok(duration > 20 && duration < 60, `the recording lasts ${duration} s`);
  // The drones as they started (the server starts every viewer at the beginning, playing).
  assert.ok(first.lastTeam && first.lastTeam.timeS < 3, `the first team state is from ${first.lastTeam?.timeS} s`);
  const atStart = first.lastTeam.drones;

  // It starts playing: statuses come at 4 Hz and the position advances.
  const playing = await waitForSummary(page, (s) => s.replay.playing && s.replayStatuses >= first.replayStatuses + 4, 'statuses while playing', 10000, logs);
  assert.ok(playing.replay.positionS > first.replay.positionS, 'the position advances');

  // Pause, then back to the start (Home on the slider): the scene is the recording's there, and
  // what the recording has not yet (no team state in its first instant) is not drawn either.
  await page.click('#tl-play');
  await waitForSummary(page, (s) => s.replay.playing === false, 'paused', 5000, logs);
  await page.focus('#tl-slider');
  await page.keyboard.press('Home');
  await waitForSummary(page, (s) => s.replay.positionS === 0 && !s.timeline.dragging, 'back at the start', 10000, logs);
  await page.waitForTimeout(500);
  const start = await summary(page);
  assert.deepEqual(start.dronesDrawn, start.lastTeam ? start.lastTeam.drones : [], 'the drones drawn at the start are its team state (or none)');
  assert.ok(!start.lastTeam || start.lastTeam.timeS <= start.replay.sessionTimeS + 0.05, `a team state from ${start.lastTeam?.timeS} s at the start`);
  assert.ok(start.voxels <= first.voxels + 50, `the map at the start has ${start.voxels} voxels`);

  // Drag the thumb to the middle of the track: seeks while dragging, and one on release.
  const box = await page.locator('#tl-slider').boundingBox();
  const y = box.y + box.height / 2;
  const thumb = 8; // half the thumb's width [px]: its centre at 0 and at the end
  const xOf = (s) => box.x + thumb + ((box.width - 2 * thumb) * s) / duration;
  const seeksBefore = start.seeksSent;
  await dragMouse(page, { x: xOf(0), y }, { x: xOf(duration / 2), y }, 20, 60);
  const middle = duration / 2;
  const sought = await waitForSummary(page, (s) => Math.abs(s.replay.positionS - middle) < 1 && !s.timeline.dragging, 'the status at the middle', 10000, logs);
  assert.ok(sought.seeksSent >= seeksBefore + 2, `seeks while dragging and on release: ${sought.seeksSent - seeksBefore}`);
  assert.equal(sought.replay.playing, false, 'still paused');
  await page.waitForTimeout(700); // the seek's frames are all in; paused, nothing more comes
  const s = await summary(page);
  assert.ok(Math.abs(s.timeline.positionS - s.replay.positionS) < 0.1, `the slider at ${s.timeline.positionS}, the replay at ${s.replay.positionS}`);

  // The drones drawn are the TeamState the page got after the seek ...
  assert.ok(s.lastTeam, 'a TeamState arrived');
  assert.deepEqual(s.dronesDrawn.map((d) => d.id), ['drone0', 'drone1', 'drone2']);
  for (const d of s.dronesDrawn) {
    const got = s.lastTeam.drones.find((x) => x.id === d.id);
    assert.ok(got && dist(d, got) < 1e-6, `${d.id} drawn at ${JSON.stringify(d)}, the TeamState says ${JSON.stringify(got)}`);
  }
  // ... at the session time the status reports (the last TeamState at or before it) ...
  assert.ok(s.lastTeam.timeS <= s.replay.sessionTimeS + 0.05 && s.lastTeam.timeS > s.replay.sessionTimeS - 0.5, `TeamState at ${s.lastTeam.timeS} s, the status at ${s.replay.sessionTimeS} s`);
  // ... which is what the operator saw live at that time ...
  const times = [...recorded.keys()];
  const nearest = times.reduce((a, b) => (Math.abs(b - s.lastTeam.timeS) < Math.abs(a - s.lastTeam.timeS) ? b : a));
  assert.ok(Math.abs(nearest - s.lastTeam.timeS) < 0.1, `the operator's record has no team state near ${s.lastTeam.timeS} s (nearest ${nearest})`);
  for (const d of s.dronesDrawn) {
    const live = recorded.get(nearest)[d.id];
    assert.ok(live && dist(d, live) < (nearest === s.lastTeam.timeS ? 1e-3 : 0.15), `${d.id} replayed at ${JSON.stringify(d)}, live at ${nearest} s ${JSON.stringify(live)}`);
  }
  // ... and not where they started.
  const moved = Math.max(...s.dronesDrawn.map((d) => dist(d, atStart.find((a) => a.id === d.id))));
  assert.ok(moved > 0.3, `the drones at the middle are within ${moved.toFixed(2)} m of the start`);

  // The labels: the recording's wall-clock time there (local), the session time, the duration.
  assert.equal(s.timeline.wallClock.slice(0, 19), localDateTime(s.replay.startUnixS + s.replay.positionS), context());
  assert.match(s.timeline.sessionTime, new RegExp(`^session ${s.replay.sessionTimeS.toFixed(1).replace('.', '\\.')} s$`));
  assert.match(s.timeline.times, /^\d+:\d\d\.\d \/ \d+:\d\d\.\d$/);
  // The headset's panel (a minimal timeline): the recording, the position, the session time.
  assert.equal(s.xrPanelPreview[0], `REPLAY · ${files[0]}`);
  assert.match(s.xrPanelPreview[1], /^❚❚ \d+:\d\d\.\d \/ \d+:\d\d\.\d · 1x$/);
  assert.match(s.xrPanelPreview[2], /^session \d+\.\d s$/);
  await page.screenshot({ path: join(artifacts, 'replay.png') });

  // Speed and play go through the server.
  await page.selectOption('#tl-speed', '2');
  await waitForSummary(page, (n) => n.replay.speed === 2, 'the speed at 2x', 5000, logs);
  await page.click('#tl-play');
  const resumed = await waitForSummary(page, (n) => n.replay.playing && n.replay.positionS > s.replay.positionS + 1, 'playing on at 2x', 10000, logs);
  assert.equal(resumed.lastError, null, `no command refused: ${resumed.lastError}`);
  assert.equal(resumed.badFrames, 0);

  // The other recording, picked on the timeline, opens in the page.
  assert.deepEqual(await page.$$eval('#tl-recording option', (o) => o.map((x) => x.value)), [files[0], copy].map((f) => f.replace(/\.mcap$/, '')));
  await Promise.all([page.waitForURL(/session=.*-copy/, { timeout: 30000 }), page.selectOption('#tl-recording', copy.replace(/\.mcap$/, ''))]);
  await page.waitForFunction(() => window.__flockxr !== undefined, null, { timeout: 60000 });
  const other = await waitForSummary(page, (n) => n.replay !== null && n.timeline.shown, 'the other recording', 30000, logs);
  assert.equal(other.replay.recording, copy);
  assert.equal(other.hudTitle, `REPLAY · ${copy}`);
});
