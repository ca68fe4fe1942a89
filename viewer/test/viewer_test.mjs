// The viewer end to end in headless Chromium (Debian's): load a plan's .glb and its record, move the slider,
// take screenshots, check that the figure's pose changed and the metrics are shown.
// Usage: node test/viewer_test.mjs PAGE.html ANTHROPLAN_BINARY [CHROMIUM]
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import puppeteer from 'puppeteer-core';

const [page_html, binary, chromium = '/usr/bin/chromium'] = process.argv.slice(2);
if (!page_html || !binary) {
  console.error('usage: viewer_test.mjs PAGE.html ANTHROPLAN_BINARY [CHROMIUM]');
  process.exit(2);
}
if (!existsSync(page_html)) {
  console.error(`${page_html}: no viewer page (build it with 'make viewer')`);
  process.exit(2);
}
const root = resolve(new URL('../..', import.meta.url).pathname);
const tmp = mkdtempSync(join(tmpdir(), 'viewer-test-'));
function check(condition, what) {
  if (!condition) throw new Error(`failed: ${what}`);
  console.log(`ok: ${what}`);
}

let browser;
try {
  const record = join(tmp, 'plan.json');
  const glb = join(tmp, 'plan.glb');
  execFileSync(binary, ['plan', 'data/problems/human_clutter.yaml', '-o', record, '--smooth', 'none', '--quiet'], { cwd: root });
  execFileSync(binary, ['export', record, '--gltf', glb], { cwd: root });

  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-sandbox'],
  });
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // Nothing may be fetched but the page itself.
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.setViewport({ width: 800, height: 600 });
  await page.goto('file://' + resolve(page_html), { waitUntil: 'load' });
  await (await page.$('#glb')).uploadFile(glb);
  await page.waitForFunction(() => window.anthroplanViewer && window.anthroplanViewer.loaded, { timeout: 30000 });
  await (await page.$('#record')).uploadFile(record);
  await page.waitForFunction(() => document.getElementById('metrics').textContent.includes('solved'), { timeout: 10000 });

  const duration = await page.evaluate(() => window.anthroplanViewer.duration);
  check(duration > 0, `the animation has a duration (${duration.toFixed(3)} s)`);
  // A forearm's world position, read from the three.js scene.
  const forearm = () => page.evaluate(() => {
    const v = window.anthroplanViewer;
    let node = null;
    v.root.traverse((o) => { if (!node && o.name === 'r_forearm') node = o; });
    if (!node) return null;
    node.updateWorldMatrix(true, false);
    const p = node.matrixWorld.elements;
    return [p[12], p[13], p[14]];
  });
  const before = await forearm();
  check(before !== null, 'the figure\'s links are nodes (r_forearm found)');
  const shotBefore = await page.screenshot({ encoding: 'binary' });

  // Move the slider to its end with the mouse, as a user would.
  const box = await (await page.$('#slider')).boundingBox();
  await page.mouse.click(box.x + box.width - 2, box.y + box.height / 2);
  await page.waitForFunction(() => window.anthroplanViewer.time > 0, { timeout: 5000 });
  const time = await page.evaluate(() => window.anthroplanViewer.time);
  check(time > 0.9 * duration, `the slider moved the time to ${time.toFixed(3)} s`);
  const after = await forearm();
  const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  check(moved > 0.05, `the forearm moved ${moved.toFixed(3)} m`);
  const shotAfter = await page.screenshot({ encoding: 'binary' });
  writeFileSync(join(tmp, 'before.png'), shotBefore);
  writeFileSync(join(tmp, 'after.png'), shotAfter);
  check(Buffer.compare(shotBefore, shotAfter) !== 0, 'the screenshots before and after differ');
  const metrics = await page.$eval('#metrics', (t) => t.textContent);
  check(metrics.includes('length_rad') && metrics.includes('min_clearance_m'), 'the record\'s metrics are shown');
  check(errors.length === 0, `no page errors (${errors.join('; ')})`);
  const remote = requests.filter((u) => !u.startsWith('file://') && !u.startsWith('data:') && !u.startsWith('blob:'));
  check(remote.length === 0, `nothing fetched from the network (${remote.join(', ')})`);
  if (process.env.VIEWER_SCREENSHOT) writeFileSync(process.env.VIEWER_SCREENSHOT, shotAfter);
  console.log('viewer test passed');
} catch (e) {
  console.error(e.message || e);
  process.exitCode = 1;
} finally {
  if (browser) await browser.close();
  rmSync(tmp, { recursive: true, force: true });
}
