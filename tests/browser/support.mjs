// Shared by the browser tests: start flockxr-server on a free loopback port, launch Debian's
// Chromium headless through playwright-core, and wait on the page's test hooks.
import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const webxr = resolve(here, '../../webxr');
const require = createRequire(join(webxr, 'package.json'));
export const { chromium } = require('playwright-core');
export const iwerScript = join(webxr, 'node_modules/iwer/build/iwer.min.js');

const serverBinary = process.env.FLOCKXR_SERVER;
/// The test build of the web client (window.__flockxr), which the server serves instead of its default.
const webRoot = process.env.FLOCKXR_WEB_ROOT;
/// The server configuration of these tests (a lease that outlasts a software-rendered XR frame).
const testConfig = join(here, 'server.yaml');
export const artifacts = process.env.FLOCKXR_ARTIFACTS ?? resolve(here, '../../build/test-artifacts');
mkdirSync(artifacts, { recursive: true });

/// Starts flockxr-server with `args` (tests/browser/server.yaml unless they name a `--config` or a
/// `--scenario`, which come with the server's own defaults) on
/// `port` (0: the OS picks a free one) and resolves once it prints its URL.
/// `stop()` ends it (and is safe to call twice).
export async function startServer(args = [], { port = 0 } = {}) {
  if (!serverBinary) throw new Error('FLOCKXR_SERVER (the flockxr-server binary) is not set');
  const web = webRoot ? ['--web-root', webRoot] : [];
  const config = args.includes('--config') || args.includes('--scenario') ? [] : ['--config', testConfig];
  const child = spawn(serverBinary, ['--address', '127.0.0.1', '--port', String(port), ...config, ...web, ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = await new Promise((resolvePromise, reject) => {
    const timer = setTimeout(() => reject(new Error(`flockxr-server printed no URL in 20 s:\n${output}`)), 20000);
    const onData = (chunk) => {
      output += chunk;
      const match = /open (https?:\/\/127\.0\.0\.1:\d+)\//.exec(output);
      if (match) {
        clearTimeout(timer);
        resolvePromise(match[1]);
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => reject(new Error(`flockxr-server exited with ${code}:\n${output}`)));
  });
  const stop = async () => {
    if (child.exitCode !== null) return;
    child.kill('SIGTERM');
    await new Promise((r) => {
      const kill = setTimeout(() => child.kill('SIGKILL'), 5000);
      child.once('exit', () => {
        clearTimeout(kill);
        r();
      });
    });
  };
  return { url, child, stop, output: () => output };
}

/// A server started with `args` (as startServer) and a browser, both ended when test `t` ends:
/// the setup of nearly every browser test.
export async function serverAndBrowser(t, args = []) {
  const server = await startServer(args);
  t.after(() => server.stop());
  const browser = await launchBrowser();
  t.after(() => browser.close());
  return { server, browser };
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: [
      '--no-sandbox',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--use-gl=angle',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--ignore-gpu-blocklist',
    ],
  });
}

/// Opens the app with URL parameters and collects its console (for failure reports).
export async function openApp(browser, url, params = {}, { initScripts = [], viewport = { width: 1280, height: 800 }, ignoreHTTPSErrors = false } = {}) {
  const context = await browser.newContext({ viewport, ignoreHTTPSErrors });
  for (const script of initScripts) await context.addInitScript(script);
  const page = await context.newPage();
  const logs = [];
  page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
  const query = new URLSearchParams(params).toString();
  // Generous: on a loaded 2-core machine Chromium's software GL takes its time to start a page.
  await page.goto(`${url}/?${query}`, { timeout: 60000 });
  await page.waitForFunction(() => window.__flockxr !== undefined, null, { timeout: 60000 });
  return { page, context, logs };
}

/// Drags the mouse from `from` to `to` (page pixels) in `steps` moves `pauseMs` apart, as a hand
/// does (the page sees every step), and releases it there.
export async function dragMouse(page, from, to, steps, pauseMs = 30) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; ++i) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    await page.waitForTimeout(pauseMs);
  }
  await page.mouse.up();
}

export const summary = (page) => page.evaluate(() => window.__flockxr.summary());

/// Polls the page's summary until `predicate` holds; fails with the last summary and logs.
export async function waitForSummary(page, predicate, what, timeoutMs = 20000, logs = []) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    last = await summary(page);
    if (predicate(last)) return last;
    await page.waitForTimeout(100);
  }
  throw new Error(`timed out waiting for ${what}; last summary ${JSON.stringify(last)}\nconsole:\n${logs.slice(-20).join('\n')}`);
}

export const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);

/// What the WebGL canvas shows: how many distinct colours (quantised) and the share of pixels
/// that differ from the background. A blank or frozen-black canvas has one colour.
export function canvasStats(page) {
  return page.evaluate(() => {
    const source = document.querySelector('#app canvas');
    const probe = document.createElement('canvas');
    probe.width = 320;
    probe.height = 200;
    const ctx = probe.getContext('2d');
    ctx.drawImage(source, 0, 0, probe.width, probe.height);
    const data = ctx.getImageData(0, 0, probe.width, probe.height).data;
    const colors = new Set();
    let differ = 0;
    const [r0, g0, b0] = [data[0], data[1], data[2]];
    for (let i = 0; i < data.length; i += 4) {
      colors.add(((data[i] >> 4) << 8) | ((data[i + 1] >> 4) << 4) | (data[i + 2] >> 4));
      if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 30) differ++;
    }
    return { distinctColors: colors.size, differentFraction: differ / (data.length / 4) };
  });
}
