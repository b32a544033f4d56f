// End-to-end tests of the workbench in a real headless browser: Debian's chromium driven by
// puppeteer-core against `reliefseg serve` on a free port, on a synthetic scene with its
// spots.json and contour.json (RELIEFSEG_CLI names the binary; ctest sets it).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';

const cli = process.env.RELIEFSEG_CLI || 'build/release/reliefseg';
// A folder for the screenshots (ctest: out/workbench/, CI's artefacts; the docs' pictures).
const screenshots = process.env.RELIEFSEG_SCREENSHOTS;
let dir, server, url, browser, page;

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'reliefseg-workbench-'));
  execFileSync(cli, ['-q', 'synth', 'bird-dimples', '--vertices', '20000', '-o', join(dir, 'data', 'bird')]);
  execFileSync(cli, ['-q', 'synth', 'bird-dimples', '--vertices', '500000', '-o', join(dir, 'data', 'large')]);
  if (screenshots) mkdirSync(screenshots, { recursive: true });
  writeFileSync(join(dir, 'one-point.json'), JSON.stringify({ contours: [{ closed: true, points: [[50, 35, 0]] }] }));
  server = spawn(cli, ['serve', '--port', '0', '--data-dir', join(dir, 'data')], { stdio: ['ignore', 'pipe', 'inherit'] });
  url = await new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/\S+/);
      if (m) resolve(m[0]);
    });
    server.on('exit', (code) => reject(new Error(`reliefseg serve exited with ${code}`)));
  });
  browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
           '--disable-quic', '--window-size=1280,800'],
    userDataDir: join(dir, 'chromium'),
  });
  page = await browser.newPage();
  // generous: ctest runs this beside other tests on two cores
  page.setDefaultTimeout(120000);
  await page.setViewport({ width: 1280, height: 800 });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(url);
  await page.waitForFunction(() => document.querySelectorAll('#mesh-list option').length > 0);
});

after(async () => {
  await browser?.close();
  server?.kill('SIGTERM');
  rmSync(dir, { recursive: true, force: true });
});

const text = (selector) => page.$eval(selector, (e) => e.textContent);

async function open(name) {
  const opened = await page.evaluate(() => window.workbench.state.opened);
  await page.select('#mesh-list', name);
  await page.click('#open');
  await page.waitForFunction((n) => window.workbench.state.opened > n, { timeout: 120000 }, opened);
}

/** Where a model point shows on the page. */
const screenOf = (p) => page.evaluate(([x, y, z]) => {
  const s = window.workbench.viewer.toScreen(new window.workbench.THREE.Vector3(x, y, z));
  return [s.x, s.y];
}, p);

async function runJob(button) {
  await page.click(button);
  await page.waitForFunction(() => document.querySelector('#progress').hidden === false || document.querySelector('#error').hidden === false);
  await page.waitForFunction(() => document.querySelector('#progress').hidden === true, { timeout: 120000 });
}

test('opens a listed mesh and shows its info', async () => {
  await open('bird/mesh.ply');
  const info = await text('#info');
  const vertices = JSON.parse(execFileSync(cli, ['info', '--json', join(dir, 'data', 'bird', 'mesh.ply')])).vertices;
  assert.match(info, new RegExp(`vertices${vertices}`));
});

test('paints a spot by click-and-drag, edits its radius and deletes it', async () => {
  await page.click('input[name=tool][value=relief]');
  const box = await (await page.$('#view')).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 25, y, { steps: 5 });
  await page.mouse.up();
  const spots = await page.evaluate(() => window.workbench.annotations.spots.map((s) => ({ kind: s.kind, radius: s.radius })));
  assert.equal(spots.length, 1);
  assert.equal(spots[0].kind, 'relief');
  assert.ok(spots[0].radius > 0.5 && spots[0].radius < 20, `radius ${spots[0].radius}`);
  await page.$eval('#spots li input.radius', (input) => { input.value = '4.5'; input.dispatchEvent(new Event('change')); });
  assert.equal(await page.evaluate(() => window.workbench.annotations.spots[0].radius), 4.5);
  // a drag from its centre moves it, keeping its radius
  const centre = () => page.evaluate(() => window.workbench.annotations.spots[0].center.toArray());
  const before = await centre();
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 40, y + 20, { steps: 5 });
  await page.mouse.up();
  const after = await centre();
  assert.equal(await page.evaluate(() => window.workbench.annotations.spots.length), 1);
  assert.ok(after[0] < before[0] - 1 && after[1] < before[1] - 0.5, `moved from ${before} to ${after}`);
  assert.equal(await page.evaluate(() => window.workbench.annotations.spots[0].radius), 4.5);
  await page.$eval('#spots li button', (b) => b.click());
  assert.equal(await page.evaluate(() => window.workbench.annotations.spots.length), 0);
  await page.click('input[name=tool][value=view]');
});

test('draws a contour by clicks, drags a point and deletes one', async () => {
  await page.click('input[name=tool][value=contour]');
  const box = await (await page.$('#view')).boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  for (const [dx, dy] of [[-60, -40], [60, -40], [60, 40], [-60, 40], [-80, 0]]) {
    await page.mouse.click(cx + dx, cy + dy);
  }
  await page.click('#finish');
  const contour = () => page.evaluate(() => window.workbench.annotations.contours.map((c) => ({
    points: c.points.map((p) => p.point.toArray()), path: c.path?.length ?? 0,
  })));
  let [drawn] = await contour();
  assert.equal(drawn.points.length, 5);
  // drawn as the surface path extract joins the points by, once the server answers
  await page.waitForFunction(() => window.workbench.annotations.contours[0].path);
  [drawn] = await contour();
  assert.ok(drawn.path > 5, `path of ${drawn.path} points`);
  // a drag moves the point pressed, without adding one
  const before = drawn.points[1];
  await page.mouse.move(cx + 60, cy - 40);
  await page.mouse.down();
  await page.mouse.move(cx + 90, cy - 60, { steps: 5 });
  await page.mouse.up();
  [drawn] = await contour();
  assert.equal(drawn.points.length, 5);
  assert.ok(drawn.points[1][0] > before[0] + 1, `moved from ${before} to ${drawn.points[1]}`);
  // a double-click deletes a point
  await page.mouse.click(cx - 80, cy, { clickCount: 2 });
  [drawn] = await contour();
  assert.equal(drawn.points.length, 4);
  // in the page: a path arriving re-renders the list between a query and a click
  await page.$eval('#contours li button', (b) => b.click());
  assert.equal(await page.evaluate(() => window.workbench.annotations.contours.length), 0);
  await page.click('input[name=tool][value=view]');
});

async function loadInputs(contour = 'contour.json') {
  await page.evaluate(() => { window.workbench.annotations.clear(); window.workbench.annotations.changed(); });
  await (await page.$('#load-spots')).uploadFile(join(dir, 'data', 'bird', 'spots.json'));
  await page.waitForFunction(() => window.workbench.annotations.spots.length === 7);
  const file = contour === 'contour.json' ? join(dir, 'data', 'bird', contour) : join(dir, contour);
  await (await page.$('#load-contour')).uploadFile(file);
  await page.waitForFunction(() => window.workbench.annotations.contours.length > 0);
}

test('extracts the relief from spots painted and contours drawn with the mouse', async () => {
  // the scene's own spots and contours, given as a user would: a drag per spot, a click per point
  const spots = JSON.parse(readFileSync(join(dir, 'data', 'bird', 'spots.json'), 'utf8'));
  for (const kind of ['relief', 'background']) {
    await page.click(`input[name=tool][value=${kind}]`);
    for (const spot of spots[kind]) {
      const [x, y] = await screenOf(spot.center);
      const [ex] = await screenOf([spot.center[0] + spot.radius, spot.center[1], spot.center[2]]);
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(ex, y, { steps: 4 });
      await page.mouse.up();
    }
  }
  const contours = JSON.parse(readFileSync(join(dir, 'data', 'bird', 'contour.json'), 'utf8')).contours;
  // a click per point, but none within 12 pixels of the last or the first (a click that near
  // a point drags it): a user clicks fewer points round the small loop between the legs
  await page.click('input[name=tool][value=contour]');
  const clicked = [];
  for (const contour of contours) {
    const kept = [];
    for (const p of contour.points) {
      const [x, y] = await screenOf(p);
      if (kept.some(([kx, ky]) => Math.hypot(kx - x, ky - y) < 12)) continue;
      kept.push([x, y]);
      await page.mouse.click(x, y);
    }
    clicked.push(kept.length);
    await page.click('#finish');
  }
  await page.click('input[name=tool][value=view]');
  const drawn = await page.evaluate(() => ({
    spots: window.workbench.annotations.spots.length,
    points: window.workbench.annotations.contours.map((c) => c.points.length),
  }));
  assert.deepEqual(drawn, { spots: 7, points: clicked });
  assert.ok(clicked[1] >= 4, `${clicked[1]} points round the hole`);

  await runJob('#run-extract');
  assert.equal(await page.$eval('#error', (e) => e.hidden), true, await text('#error'));
  const job = await page.evaluate(() => window.workbench.state.job);
  assert.equal(job.state, 'done');
  // the page colours the server's labels; the API scores them against the scene's truth
  const truth = readFileSync(join(dir, 'data', 'bird', 'gt_labels.txt'), 'utf8');
  const score = await page.evaluate(async (truth) => {
    const { session, job } = window.workbench.state;
    const response = await fetch(`/api/sessions/${session.id}/jobs/${job.id}/score`, { method: 'POST', body: truth });
    return response.json();
  }, truth);
  assert.ok(score.kappa > 0.95, `kappa ${score.kappa}`);
  const relief = await page.evaluate(() => {
    const { values } = window.workbench.state;
    return values.labels.filter((l) => l === 1).length;
  });
  assert.equal(relief, score.confusion.true_relief + score.confusion.false_relief);
  const downloads = await page.$$eval('#downloads a', (a) => a.map((e) => e.textContent));
  for (const f of ['relief.ply', 'labels.txt', 'report.json', 'snake.json']) assert.ok(downloads.includes(f), f);
  assert.equal(await page.$eval('#phase-row', (e) => e.hidden), false);
  const size = await page.evaluate(async () => {
    const a = document.querySelector('#downloads a[download="relief.ply"]');
    return (await (await fetch(a.href)).arrayBuffer()).byteLength;
  });
  assert.ok(size > 1000);
  if (screenshots) await page.screenshot({ path: join(screenshots, 'workbench-extract.jpg'), quality: 85 });
});

test('loads spots.json and contour.json, classifies and shows the decision values', async () => {
  await loadInputs();
  await runJob('#run-classify');
  assert.equal(await page.$eval('#error', (e) => e.hidden), true, await text('#error'));
  assert.match(await text('#summary'), /vertices relief; kappa \d\.\d{3} on the training vertices, \d\.\d{3} by cross-validation/);
  await page.select('#colour-by', 'decision values');
  if (screenshots) await page.screenshot({ path: join(screenshots, 'workbench-classify.jpg'), quality: 85 });
});

test('says what is wrong with a one-point contour, and stays usable', async () => {
  await loadInputs('one-point.json');
  await page.click('#run-extract');
  await page.waitForFunction(() => document.querySelector('#error').hidden === false);
  assert.match(await text('#error'), /contour/);
  await runJob('#run-partition');
  assert.equal(await page.$eval('#error', (e) => e.hidden), true, await text('#error'));
  assert.match(await text('#summary'), /\d+ parts/);
});

test('opens a 1M-triangle mesh', async () => {
  const start = performance.now();
  await open('large/mesh.ply');
  await page.evaluate(() => new Promise((drawn) => requestAnimationFrame(() => {
    const gl = window.workbench.viewer.renderer.getContext();  // waits for the frame to be drawn
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    drawn();
  })));
  const seconds = (performance.now() - start) / 1000;
  const faces = await page.evaluate(() => window.workbench.state.info.faces);
  console.log(`opened ${faces} faces in ${seconds.toFixed(2)} s`);
  assert.ok(faces > 990000);
  // the target is 3 s (docs/performance.md measures it); this bound only catches a collapse
  assert.ok(seconds < 30, `${seconds} s`);
  if (screenshots) writeFileSync(join(screenshots, 'open-1m.json'), JSON.stringify({ faces, seconds }));
});

test('a server started with --token serves its page at the URL it printed, and nothing without it', async () => {
  const guarded = spawn(cli, ['-q', 'serve', '--port', '0', '--token', '--data-dir', join(dir, 'data')],
                        { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const printed = await new Promise((resolve) => {
      let out = '';
      guarded.stdout.on('data', (d) => { out += d; const m = out.match(/http:\/\/\S+/); if (m) resolve(m[0]); });
    });
    assert.match(printed, /\?token=[0-9a-f]{32}$/);
    await page.goto('about:blank');  // the 1M-triangle mesh's page, which may share a process
    const other = await browser.newPage();
    other.setDefaultTimeout(120000);
    await other.goto(printed);
    await other.waitForFunction(() => document.querySelectorAll('#mesh-list option').length > 0);
    await other.select('#mesh-list', 'bird/mesh.ply');
    await other.click('#open');
    await other.waitForFunction(() => window.workbench.state.opened > 0);
    await other.close();
    const bare = new URL(printed);
    bare.search = '';
    assert.equal((await fetch(new URL('/api/meshes', bare))).status, 401);
    assert.equal((await fetch(new URL('/app.js', bare))).status, 401);
  } finally {
    guarded.kill('SIGTERM');
  }
});
