// Frame time of the web client playing a replay in headless Chromium (Debian's, software WebGL):
// flockxr-server --replay serves the recordings at DIR on a free 127.0.0.1 port with the test
// build; for each speed the page joins the first one, seeks to FROM (a fraction of the
// recording, 0.6 by default, where the map is nearly whole: the frame time grows with the map,
// so every speed must draw the same one), picks the speed on the timeline (0: paused there, the
// baseline) and measures the frames of a 5 s window (mean, p50, p95, max), with how far the
// replay moved in it (so that the window really was playback at that speed).
//
//   FROM=0.6 node bench/webxr/replay_frame_time.mjs SERVER DIST-TEST RECORDINGS [SPEED ...]
//   e.g. node bench/webxr/replay_frame_time.mjs build/server/flockxr-server build/webxr/dist-test recordings 0 1 4
import { spawn } from 'node:child_process';
import { launchBrowser } from '../../tests/browser/support.mjs';

const [serverPath, dist, recordings, ...speedArgs] = process.argv.slice(2);
const speeds = speedArgs.length > 0 ? speedArgs : ['0', '1', '4'];
const from = Number(process.env.FROM ?? 0.6);
if (!serverPath || !dist || !recordings) {
  console.error('replay_frame_time: SERVER DIST-TEST RECORDINGS [SPEED ...]');
  process.exit(2);
}
const server = spawn(serverPath, ['--replay', recordings, '--address', '127.0.0.1', '--port', '0', '--web-root', dist, '--run-for', '600']);
const url = await new Promise((resolve, reject) => {
  let out = '';
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/open (http:\/\/127\.0\.0\.1:\d+)\//);
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error(`the server ended (${code}): ${out}`)));
});

const browser = await launchBrowser();
console.log(`replay_frame_time: ${recordings}, Chromium ${browser.version()}, viewport 1280x800`);
console.log('speed  frames  mean_ms  p50_ms  p95_ms  max_ms  fps  replay_s');
for (const speed of speeds) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`${url}/?role=spectator`);
  await page.waitForFunction(() => window.__flockxr?.summary?.().replay?.durationS > 0, null, { timeout: 30000 });
  // Seek by a click on the slider, then pause there (speed 0) or play at the speed.
  const box = await page.locator('#tl-slider').boundingBox();
  await page.mouse.click(box.x + box.width * from, box.y + box.height / 2);
  await page.waitForFunction((f) => Math.abs(window.__flockxr.summary().replay.positionS / window.__flockxr.summary().replay.durationS - f) < 0.05, from, { timeout: 10000 });
  if (Number(speed) === 0) await page.click('#tl-play');  // playing since the join: pause
  else await page.selectOption('#tl-speed', String(speed));
  await page.waitForTimeout(1000);
  const before = await page.evaluate(() => window.__flockxr.summary().replay.positionS);
  await page.evaluate(() => window.__flockxr.resetFrameStats());
  await page.waitForTimeout(5000);
  const s = await page.evaluate(() => window.__flockxr.frameStats());
  const after = await page.evaluate(() => window.__flockxr.summary().replay.positionS);
  console.log(
    `${String(speed).padStart(5)}  ${String(s.frames).padStart(6)}  ${s.meanMs.toFixed(1).padStart(7)}  ${s.p50Ms.toFixed(1).padStart(6)}  ${s.p95Ms.toFixed(1).padStart(6)}  ${s.maxMs.toFixed(1).padStart(6)}  ${(1000 / s.meanMs).toFixed(1).padStart(4)}  ${(after - before).toFixed(1).padStart(8)}`,
  );
  await page.close();
}
await browser.close();
server.kill('SIGINT');
