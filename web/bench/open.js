// Times opening a large mesh in the workbench: from the click on Open until the page shows it
// (the server reading the file, the binary transfer, the page's buffers, the first frame), in
// headless chromium; the page builds its BVH for picking after that frame. Then, per run, the
// stages apart: the server's open, the mesh's transfer, the page's buffers. Usage:
// node bench/open.js RELIEFSEG_CLI DATA_DIR MESH_NAME [RUNS]
import { spawn } from 'node:child_process';
import puppeteer from 'puppeteer-core';

const [cli, dataDir, name, runs = '3'] = process.argv.slice(2);

/** In the page: the seconds of the session's open (server), its mesh (transfer) and the
 *  viewer's setMesh (buffers), called one after the other as the page's Open does. */
async function timeStages(name) {
  const { state, viewer } = window.workbench;
  const t = [performance.now()];
  await state.session.open(name);
  t.push(performance.now());
  const mesh = await state.session.mesh();
  t.push(performance.now());
  viewer.setMesh(mesh);
  t.push(performance.now());
  return t.slice(1).map((x, i) => (x - t[i]) / 1000);
}

/** In the page: clicks Open, waits until the page has the mesh, then for the frame the viewer
 *  renders it in and for that frame to be drawn (a pixel read waits for every draw before it);
 *  the seconds in between, measured in the page (a task after the frame, the BVH's build,
 *  would delay the answer to the test but not the picture). */
function timeOpen(n) {
  return new Promise((done) => {
    const start = performance.now();
    document.getElementById('open').click();
    const poll = () => {
      if (window.workbench.state.opened <= n) return setTimeout(poll, 5);
      requestAnimationFrame(() => {
        const gl = window.workbench.viewer.renderer.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        done((performance.now() - start) / 1000);
      });
    };
    poll();
  });
}

const server = spawn(cli, ['-q', 'serve', '--port', '0', '--data-dir', dataDir], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let out = '';
  server.stdout.on('data', (d) => { out += d; const m = out.match(/http:\/\/\S+/); if (m) resolve(m[0]); });
});
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-background-networking', '--no-first-run', '--window-size=1280,800'],
});
try {
  const page = await browser.newPage();
  await page.goto(url);
  await page.waitForFunction(() => document.querySelectorAll('#mesh-list option').length > 0);
  await page.select('#mesh-list', name);
  for (let i = 0; i < Number(runs); ++i) {
    const seconds = await page.evaluate(timeOpen, i);
    const faces = await page.evaluate(() => window.workbench.state.info.faces);
    console.log(`open ${name}: ${faces} faces in ${seconds.toFixed(2)} s`);
  }
  for (let i = 0; i < Number(runs); ++i) {
    const [open, transfer, buffers] = await page.evaluate(timeStages, name);
    console.log(`stages: server ${open.toFixed(2)} s, transfer ${transfer.toFixed(2)} s, buffers ${buffers.toFixed(2)} s`);
  }
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
