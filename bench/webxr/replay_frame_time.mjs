// Frame time of the web client playing a replay in headless Chromium (Debian's, software WebGL):
// flockxr-server --replay serves the recordings at DIR on a free 127.0.0.1 port with the test
// build; the page joins the first one, picks each speed on the timeline and measures the frames
// of a window of playback (mean, p50, p95, max), with the replay's position before and after
// (so that the window really was playback at that speed).
//
//   node bench/webxr/replay_frame_time.mjs SERVER DIST-TEST RECORDINGS [SPEED ...]
//   e.g. node bench/webxr/replay_frame_time.mjs build/server/flockxr-server build/webxr/dist-test recordings 1 4
import { spawn } from 'node:child_process';
import { launchBrowser } from '../../tests/browser/support.mjs';

const [serverPath, dist, recordings, ...speedArgs] = process.argv.slice(2);
const speeds = speedArgs.length > 0 ? speedArgs : ['1', '4'];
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
  await page.selectOption('#tl-speed', String(speed));
  await page.waitForTimeout(1500);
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
