// Frame time of the web client in headless Chromium (Debian's, software WebGL through
// SwiftShader) with a synthetic scene of N voxels and M drones (the page's ?bench=N,M mode:
// the same layers the server's frames drive, no server). Prints mean, p50, p95 and max over
// a window of frames after a warm-up, for each load given.
//
//   node bench/webxr/frame_time.mjs [build/webxr/dist-test] [VOXELS,DRONES ...]
//   e.g. node bench/webxr/frame_time.mjs build/webxr/dist-test 0,3 50000,10
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, resolve } from 'node:path';
import { launchBrowser } from '../../tests/browser/support.mjs';

const dist = resolve(process.argv[2] ?? 'build/webxr/dist-test');
const loads = process.argv.length > 3 ? process.argv.slice(3) : ['0,3', '50000,10'];
if (!existsSync(join(dist, 'index.html'))) {
  console.error(`frame_time: no built client in ${dist} (run scripts/build.sh)`);
  process.exit(2);
}
const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.map': 'application/json' };
const server = createServer((req, res) => {
  const path = join(dist, new URL(req.url, 'http://x').pathname.replace(/^\/$/, '/index.html'));
  if (!path.startsWith(dist) || !existsSync(path) || !statSync(path).isFile()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'content-type': types[extname(path)] ?? 'application/octet-stream' });
  createReadStream(path).pipe(res);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const url = `http://127.0.0.1:${server.address().port}`;

const browser = await launchBrowser();
console.log(`frame_time: ${dist}, Chromium ${browser.version()}, viewport 1280x800`);
console.log('voxels  drones  frames  mean_ms  p50_ms  p95_ms  max_ms  fps');
for (const load of loads) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`${url}/?bench=${load}${process.env.ANTIALIAS === '0' ? '&antialias=0' : ''}`);
  await page.waitForFunction(() => window.__flockxr !== undefined);
  await page.waitForTimeout(2000);
  await page.evaluate(() => window.__flockxr.resetFrameStats());
  await page.waitForTimeout(5000);
  const s = await page.evaluate(() => window.__flockxr.frameStats());
  const [voxels, drones] = load.split(',');
  console.log(
    `${voxels.padStart(6)}  ${drones.padStart(6)}  ${String(s.frames).padStart(6)}  ${s.meanMs.toFixed(1).padStart(7)}  ${s.p50Ms.toFixed(1).padStart(6)}  ${s.p95Ms.toFixed(1).padStart(6)}  ${s.maxMs.toFixed(1).padStart(6)}  ${(1000 / s.meanMs).toFixed(1)}`,
  );
  await page.close();
}
await browser.close();
server.close();
