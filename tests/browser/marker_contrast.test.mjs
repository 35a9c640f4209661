// The red marker stands out over every map colour: its red is far from every colour a voxel
// takes (the voxels' reds near the ground are quieted: desaturated and darker), and a white
// ring drawn over everything surrounds it; on the real server's growing map the pixels at the
// marker are its red and its ring shows white around it.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { join } from 'node:path';
import { artifacts, dragMouse, openApp, serverAndBrowser, waitForSummary } from './support.mjs';

const rgb = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
/// CIE L*a*b* (D65) of an sRGB triple, and the CIE76 colour difference: about 2 is just
/// noticeable, the old marker (#ff1744) over the old floor voxels (#e53935) was 15.5.
function lab(c) {
  const [r, g, b] = c.map((v) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4));
  const f = (t) => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  const x = f((0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047);
  const y = f(0.2126 * r + 0.7152 * g + 0.0722 * b);
  const z = f((0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883);
  return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
}
const deltaE = (a, b) => Math.hypot(...lab(a).map((v, i) => v - lab(b)[i]));
/// HSL saturation and lightness (0..1) of an sRGB triple.
function sl([r, g, b]) {
  const max = Math.max(r, g, b) / 255;
  const min = Math.min(r, g, b) / 255;
  const l = (max + min) / 2;
  const s = max === min ? 0 : l > 0.5 ? (max - min) / (2 - max - min) : (max - min) / (max + min);
  return { s, l };
}

/// The canvas's pixels in a square of half-size `r` [px] around (x, y) [page px], as [r, g, b] rows.
const patch = (page, x, y, r) =>
  page.evaluate(
    ({ x, y, r }) => {
      const source = document.querySelector('#app canvas');
      const rect = source.getBoundingClientRect();
      const sx = source.width / rect.width;
      const probe = document.createElement('canvas');
      probe.width = probe.height = 2 * r + 1;
      const ctx = probe.getContext('2d');
      ctx.drawImage(source, (x - rect.left - r) * sx, (y - rect.top - r) * sx, (2 * r + 1) * sx, (2 * r + 1) * sx, 0, 0, 2 * r + 1, 2 * r + 1);
      const data = ctx.getImageData(0, 0, 2 * r + 1, 2 * r + 1).data;
      const out = [];
      for (let i = 0; i < data.length; i += 4) out.push([data[i], data[i + 1], data[i + 2]]);
      return out;
    },
    { x, y, r },
  );

test('no voxel takes the marker\'s colour, and the ground voxels are quiet', async (t) => {
  const { server, browser } = await serverAndBrowser(t);
  const { page, logs } = await openApp(browser, server.url, { role: 'operator', name: 'finder' });
  await waitForSummary(page, (s) => s.memberId !== null && s.drones === 3, 'joined', 20000, logs);

  const heights = Array.from({ length: 81 }, (_, i) => i * 0.05);
  const colors = await page.evaluate((zs) => window.__flockxr.heightColors(zs), heights);
  const marker = rgb(await page.evaluate(() => window.__flockxr.markerColor()));
  const nearest = Math.min(...colors.map((c) => deltaE(rgb(c), marker)));
  assert.ok(nearest > 45, `a voxel colour is within deltaE ${nearest.toFixed(1)} of the marker's`);
  // z = 0.1 m, the first layer of 0.2 m voxels (it was #e53935: s 0.77, l 0.56)
  const floor = sl(rgb(colors[2]));
  const column = sl(rgb(colors[30])); // z = 1.5 m
  assert.ok(floor.s < 0.3 && floor.l < 0.4, `the floor voxels are quiet: ${colors[2]} (s ${floor.s.toFixed(2)}, l ${floor.l.toFixed(2)})`);
  assert.ok(column.s > 0.4, `the obstacles keep their colour: ${colors[30]} (s ${column.s.toFixed(2)})`);

  // On the real map: the pixels at the marker are its red, and its white ring surrounds it.
  await page.click('#btn-take');
  const held = await waitForSummary(page, (s) => s.iHold && s.voxels > 200, 'holding control over a grown map', 30000, logs);
  // Away from the team (which then flies toward it), over the map.
  const b = held.barycenter;
  const from = await page.evaluate(() => window.__flockxr.screenOf('marker'));
  const to = await page.evaluate((p) => window.__flockxr.screenOfInertial(p.x + 0.6, p.y - 1.6, p.z), b);
  await dragMouse(page, from, to, 10);
  await waitForSummary(page, (s) => s.marker !== null, 'the marker dropped', 5000, logs);
  await page.waitForTimeout(100);
  const at = await page.evaluate(() => window.__flockxr.screenOf('marker'));
  const radius = await page.evaluate(() => window.__flockxr.markerScreenRadius());
  const centre = await patch(page, at.x, at.y, Math.max(1, Math.floor(radius / 3)));
  await page.screenshot({ path: join(artifacts, 'marker_contrast.png') });
  assert.ok(radius > 3, `the marker is ${radius.toFixed(1)} px on screen`);
  const red = centre.filter(([r, g, b]) => r > 180 && r > 2.5 * g && r > 2 * b).length;
  assert.ok(red >= centre.length / 2, `the marker's centre is its red: ${JSON.stringify(centre)}`);
  const ring = await patch(page, at.x, at.y, Math.ceil(radius * 3.2));
  const white = ring.filter(([r, g, b]) => r > 200 && g > 200 && b > 200).length;
  assert.ok(white >= 8, `the white ring around the marker shows (${white} white pixels)`);
});
