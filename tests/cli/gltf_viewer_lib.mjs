// What the viewer tests share (gltf_viewer.mjs, gltf_asset_viewer.mjs): the
// checks' output, the engine's OBJ frames, the position bound, and three.js
// in headless Chromium behind a tiny static server.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

export const results = { passed: 0, failed: 0 };
export function check(what, ok, detail) {
  if (ok) results.passed++; else results.failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ': ' + detail : ''}`);
}

// "v x y z" lines of an OBJ file, as numbers (the engine writes %.9g: the
// float it computed, exactly).
export function objPositions(file) {
  const out = [];
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    const f = line.trim().split(/\s+/);
    if (f[0] === 'v') out.push(+f[1], +f[2], +f[3]);
  }
  return out;
}

// Largest distance between corresponding vertices.
export function maxDistance(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; i += 3)
    d = Math.max(d, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return d;
}

// The bound, derived here and not read from the report. The export promises a
// chord error (sagitta of one step of each arc) of at most tolerance × the
// bounding diagonal of the from and to shapes (engine[0], engine[2]). On top
// of that, float: the target deltas are float32 (one rounding of a difference
// of two floats: ≤ 2⁻²⁴·|delta|), the weights are float32 (≤ 2⁻²⁴ each, times
// |delta|), three.js sums in double, and the engine's frame is one float per
// coordinate (≤ 2⁻²⁴·|x|). With M the largest |coordinate| of the three
// frames, |delta| ≤ 2M, so per coordinate ≤ 2⁻²⁴·(2M + 2·2M + M) < 8·2⁻²⁴·M,
// and per vertex √3 times that.
export function positionBound(engine, tolerance) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  let M = 0;
  for (const f of [engine[0], engine[2]])
    for (let i = 0; i < f.length; ++i) {
      lo[i % 3] = Math.min(lo[i % 3], f[i]);
      hi[i % 3] = Math.max(hi[i % 3], f[i]);
    }
  for (const f of engine) for (const x of f) M = Math.max(M, Math.abs(x));
  const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const floatBound = Math.sqrt(3) * 8 * 2 ** -24 * M;
  return { diagonal, floatBound, bound: tolerance * diagonal + floatBound };
}

// Serves PAGE at /, the three package under /three/ and WORK under /work/ on
// 127.0.0.1 (anything else is a 404, recorded in `errors`: a test fails on
// it), and opens the page in Debian's chromium, as root, headless, no network
// beyond loopback, WebGL on SwiftShader (no GPU here). Page errors and
// console errors go to `errors` too.
export async function openViewer(modules, page, work) {
  const { chromium } = await import(pathToFileURL(path.join(path.resolve(modules), 'playwright-core', 'index.mjs')));
  const roots = { '/three/': path.join(path.resolve(modules), 'three'), '/work/': path.resolve(work) };
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
                  '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.obj': 'text/plain', '.png': 'image/png' };
  const errors = [];
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (url === '/favicon.ico') { res.writeHead(204); res.end(); return; }
    let file = null;
    if (url === '/' || url === '/index.html') file = path.resolve(page);
    for (const [prefix, root] of Object.entries(roots)) {
      if (!url.startsWith(prefix)) continue;
      const f = path.resolve(root, '.' + url.slice(prefix.length - 1));
      if (f.startsWith(root + path.sep)) file = f;
    }
    fs.readFile(file || '/nonexistent', (err, data) => {
      if (err) { errors.push(`not found: ${url}`); res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(data);
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const base = `http://127.0.0.1:${server.address().port}`;
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'morph-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.MORPH_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    timeout: 60000,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const close = async () => {
    await context.close();
    server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  try {
    const tab = await context.newPage();
    tab.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    tab.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
    await tab.goto(base + '/');
    await tab.waitForFunction(() => window.viewerReady === true, null, { timeout: 30000 });
    const workUrl = (file) => `${base}/work/${path.relative(path.resolve(work), path.resolve(file))}`;
    return { tab, errors, workUrl, close };
  } catch (e) {
    await close();
    throw e;
  }
}

// Prints the totals and exits 1 when a check failed.
export function finish() {
  console.log(`${results.passed} passed, ${results.failed} failed`);
  process.exit(results.failed ? 1 : 0);
}
