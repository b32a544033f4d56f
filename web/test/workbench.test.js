// End-to-end tests of the workbench in a real headless browser: Debian's chromium driven by
// puppeteer-core against `reliefseg serve` on a free port, on a synthetic scene with its
// spots.json and contour.json (RELIEFSEG_CLI names the binary; ctest sets it).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';

const cli = process.env.RELIEFSEG_CLI || 'build/release/reliefseg';
const screenshots = process.env.RELIEFSEG_SCREENSHOTS;  // a folder for the docs' pictures
let dir, server, url, browser, page;

before(async () => {
  dir = mkdtempSync(join(tmpdir(), 'reliefseg-workbench-'));
  execFileSync(cli, ['-q', 'synth', 'bird-dimples', '--vertices', '20000', '-o', join(dir, 'data', 'bird')]);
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

async function openBird() {
  await page.select('#mesh-list', 'bird/mesh.ply');
  await page.click('#open');
  await page.waitForFunction(() => window.workbench.state.opened > 0);
}

async function runJob(button) {
  await page.click(button);
  await page.waitForFunction(() => document.querySelector('#progress').hidden === false || document.querySelector('#error').hidden === false);
  await page.waitForFunction(() => document.querySelector('#progress').hidden === true, { timeout: 120000 });
}

test('opens a listed mesh and shows its info', async () => {
  await openBird();
  const info = await text('#info');
  const vertices = JSON.parse(execFileSync(cli, ['info', '--json', join(dir, 'data', 'bird', 'mesh.ply')])).vertices;
  assert.match(info, new RegExp(`vertices${vertices}`));
});

test('paints a spot by click-and-drag and deletes it', async () => {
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
  await page.click('#spots li button');
  assert.equal(await page.evaluate(() => window.workbench.annotations.spots.length), 0);
  await page.click('input[name=tool][value=view]');
});

test('draws a contour by clicks', async () => {
  await page.click('input[name=tool][value=contour]');
  const box = await (await page.$('#view')).boundingBox();
  for (const [dx, dy] of [[-60, -40], [60, -40], [60, 40], [-60, 40]]) {
    await page.mouse.click(box.x + box.width / 2 + dx, box.y + box.height / 2 + dy);
  }
  await page.click('#finish');
  const points = await page.evaluate(() => window.workbench.annotations.contours.map((c) => c.points.length));
  assert.deepEqual(points, [4]);
  // drawn as the surface path extract joins the points by, once the server answers
  await page.waitForFunction(() => window.workbench.annotations.contours[0].path);
  const path = await page.evaluate(() => window.workbench.annotations.contours[0].path.length);
  assert.ok(path > 4, `path of ${path} points`);
  await page.click('#contours li button');
  await page.click('input[name=tool][value=view]');
});

async function loadInputs(contour = 'contour.json') {
  await (await page.$('#load-spots')).uploadFile(join(dir, 'data', 'bird', 'spots.json'));
  await page.waitForFunction(() => window.workbench.annotations.spots.length === 7);
  const file = contour === 'contour.json' ? join(dir, 'data', 'bird', contour) : join(dir, contour);
  await (await page.$('#load-contour')).uploadFile(file);
  await page.waitForFunction(() => window.workbench.annotations.contours.length > 0);
}

test('extracts the relief by smoothing and shows it', async () => {
  await loadInputs();
  await page.select('#method', 'smooth');
  await runJob('#run-extract');
  assert.equal(await page.$eval('#error', (e) => e.hidden), true, await text('#error'));
  const job = await page.evaluate(() => window.workbench.state.job);
  assert.equal(job.state, 'done');
  // the page colours what the server's labels say, and the labels agree with the truth
  const truth = readFileSync(join(dir, 'data', 'bird', 'gt_labels.txt'), 'utf8').trim().split('\n').map(Number);
  const labels = await page.evaluate(() => Array.from(window.workbench.state.values.labels));
  const agree = labels.filter((l, i) => l === truth[i]).length / truth.length;
  assert.ok(agree > 0.97, `agreement ${agree}`);
  const downloads = await page.$$eval('#downloads a', (a) => a.map((e) => e.textContent));
  for (const f of ['relief.ply', 'labels.txt', 'report.json', 'snake.json']) assert.ok(downloads.includes(f), f);
  assert.equal(await page.$eval('#phase-row', (e) => e.hidden), false);
  assert.equal(await page.$eval('#smoothed-row', (e) => e.hidden), false);
  const size = await page.evaluate(async () => {
    const a = document.querySelector('#downloads a[download="relief.ply"]');
    return (await (await fetch(a.href)).arrayBuffer()).byteLength;
  });
  assert.ok(size > 1000);
  if (screenshots) await page.screenshot({ path: join(screenshots, 'workbench-extract.jpg'), quality: 85 });
});

test('classifies and shows the decision values', async () => {
  await runJob('#run-classify');
  assert.equal(await page.$eval('#error', (e) => e.hidden), true, await text('#error'));
  assert.match(await text('#summary'), /vertices relief; kappa/);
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
