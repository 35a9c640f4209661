// The two builds of the web client (webxr/vite.config.ts): production carries neither the test
// hooks (window.__flockxr) nor a preserved drawing buffer; the test build carries both.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

/// Every JavaScript file of a built client, concatenated.
function bundle(dist) {
  assert.ok(dist, 'the dist directory is not set');
  const assets = join(dist, 'assets');
  return readdirSync(assets)
    .filter((f) => f.endsWith('.js'))
    .map((f) => readFileSync(join(assets, f), 'utf8'))
    .join('\n');
}

test('the production build has no test hooks and no preserved drawing buffer', () => {
  const js = bundle(process.env.FLOCKXR_WEB_DIST);
  assert.ok(js.includes('WebGLRenderer'), 'not the client bundle');
  assert.ok(!js.includes('__flockxr'), 'window.__flockxr is in the production bundle');
  assert.ok(!js.includes('timeRender'), 'a test hook is in the production bundle');
  assert.match(js, /preserveDrawingBuffer:(!1|false)/);
});

test('the test build has the hooks and a preserved drawing buffer', () => {
  const js = bundle(process.env.FLOCKXR_WEB_TEST_DIST);
  assert.ok(js.includes('__flockxr'));
  assert.ok(js.includes('timeRender'));
  assert.match(js, /preserveDrawingBuffer:(!0|true)/);
});
