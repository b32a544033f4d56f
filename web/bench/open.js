// Times opening a large mesh in the workbench: from the click on Open until the page shows it
// (the server reading the file, the binary transfer, the page's BVH and buffers), in headless
// chromium. Usage: node bench/open.js RELIEFSEG_CLI DATA_DIR MESH_NAME [RUNS]
import { spawn } from 'node:child_process';
import puppeteer from 'puppeteer-core';

const [cli, dataDir, name, runs = '3'] = process.argv.slice(2);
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
    const start = performance.now();
    await page.click('#open');
    await page.waitForFunction((n) => window.workbench.state.opened > n, { timeout: 120000, polling: 20 }, i);
    await page.evaluate(() => new Promise((drawn) => requestAnimationFrame(() => requestAnimationFrame(drawn))));
    const faces = await page.evaluate(() => window.workbench.state.info.faces);
    console.log(`open ${name}: ${faces} faces in ${((performance.now() - start) / 1000).toFixed(2)} s`);
  }
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
