// The glTF export in a real viewer: three.js (GLTFLoader, AnimationMixer,
// WebGLRenderer) in headless Chromium, driven by playwright-core. Serves
// gltf_viewer.html, three and the test's files from a tiny HTTP server on
// 127.0.0.1, plays the export's animation and compares what three.js shows
// at mid-animation with the engine's own t = 0.5 frame: the positions, and the
// silhouette in a picture. Prints a line per check; exits 1 when any fails.
//   node gltf_viewer.mjs NODE_MODULES PAGE WORK GLB FRAMES_DIR VIEW_X,Y,Z CONTROL_GLB
// FRAMES_DIR holds frame_0000.obj, frame_0001.obj, frame_0002.obj: `morph run
// … -n 3`, t = 0, 0.5, 1. CONTROL_GLB is the export of another morph of the
// same pair (linear), which must fail the t = 0.5 checks. The pictures are
// written into WORK.
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, page, work, glb, frames, view, controlGlb] = process.argv.slice(2);
const { chromium } = await import(pathToFileURL(path.join(path.resolve(modules), 'playwright-core', 'index.mjs')));

let passed = 0, failed = 0;
function check(what, ok, detail) {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ': ' + detail : ''}`);
}

// "v x y z" lines of an OBJ file, as numbers (the engine writes %.9g: the
// float it computed, exactly).
function objPositions(file) {
  const out = [];
  for (const line of fs.readFileSync(file, 'utf8').split('\n')) {
    const f = line.trim().split(/\s+/);
    if (f[0] === 'v') out.push(+f[1], +f[2], +f[3]);
  }
  return out;
}
const objFile = (k) => path.join(frames, `frame_000${k}.obj`);
const engine = [0, 1, 2].map((k) => objPositions(objFile(k)));

// Largest distance between corresponding vertices.
function maxDistance(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; i += 3)
    d = Math.max(d, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return d;
}

// The bound, derived here and not read from the report. The export promises a
// chord error (sagitta of one step of each arc) of at most tolerance × the
// bounding diagonal of the from and to shapes (default tolerance 1e-3, as
// `morph run` is called here). On top of that, float: the target deltas are
// float32 (one rounding of a difference of two floats: ≤ 2⁻²⁴·|delta|), the
// weights are float32 (≤ 2⁻²⁴ each, times |delta|), three.js sums in double,
// and the engine's frame is one float per coordinate (≤ 2⁻²⁴·|x|). With M the
// largest |coordinate| of the three frames, |delta| ≤ 2M, so per coordinate
// ≤ 2⁻²⁴·(2M + 2·2M + M) < 8·2⁻²⁴·M, and per vertex √3 times that.
const tolerance = 1e-3;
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
const bound = tolerance * diagonal + floatBound;
console.log(`bound at t = 0.5: ${tolerance} × diagonal ${diagonal.toPrecision(6)} + float ${floatBound.toExponential(3)}` +
            ` = ${bound.toExponential(4)}; at t = 0 and 1: float ${floatBound.toExponential(3)}`);

// A tiny static server: / is the page, /three/ the three package, /work/ the test's files.
const roots = { '/three/': path.join(path.resolve(modules), 'three'), '/work/': path.resolve(work) };
const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
                '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.obj': 'text/plain', '.png': 'image/png' };
// Anything else is a 404, and fails the test ("no errors in the page"); the
// browser's own favicon request gets an empty answer.
const notFound = [];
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
    if (err) { notFound.push(url); res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
    res.end(data);
  });
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const base = `http://127.0.0.1:${server.address().port}`;
const workUrl = (file) => `${base}/work/${path.relative(path.resolve(work), path.resolve(file))}`;

// Debian's chromium, as root, headless, no network beyond loopback; WebGL on
// SwiftShader (no GPU here).
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'morph-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.MORPH_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  timeout: 60000,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const errors = [];
try {
  const tab = await context.newPage();
  tab.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  tab.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  await tab.goto(base + '/');
  await tab.waitForFunction(() => window.viewerReady === true, null, { timeout: 30000 });

  const info = await tab.evaluate(([u, d]) => window.viewer.load(u, d), [workUrl(glb), view.split(',').map(Number)]);
  console.log(`three r${info.three}, WebGL: ${info.renderer}`);
  console.log(`loaded: ${info.vertices} vertices, ${info.targets} morph targets (relative: ${info.relative}), ` +
              `${info.animations} animation(s), clip "${info.clip}" of ${info.duration} s, tracks: ${info.tracks.join('; ')}`);
  check('GLTFLoader reads the mesh with its vertices', info.vertices === engine[1].length / 3,
        `${info.vertices} vs ${engine[1].length / 3} in the OBJ`);
  check('morph targets and one weights animation', info.targets >= 1 && info.animations === 1 &&
        info.tracks.length === 1 && /morphTargetInfluences/.test(info.tracks[0]) && info.duration > 0);
  const duration = info.duration;

  // Positions three.js draws, against the engine's frames.
  const at = (t) => tab.evaluate((s) => window.viewer.positionsAt(s), t * duration);
  const mid = await at(0.5);
  check('the mesh sits at the origin (identity world matrix)', mid.identity);
  check('the mixer played to half the clip', Math.abs(mid.time - duration / 2) < 1e-9, `time ${mid.time}`);
  const active = mid.influences.map((w, k) => [k, w]).filter(([, w]) => w !== 0);
  console.log(`influences at t = 0.5: ${active.map(([k, w]) => `target ${k}: ${w}`).join(', ')}`);
  const dMid = maxDistance(mid.positions, engine[1]);
  check('t = 0.5: three.js positions = the engine frame within the bound', dMid <= bound,
        `max distance ${dMid.toExponential(4)} ≤ ${bound.toExponential(4)}`);
  const start = await at(0);
  const dStart = maxDistance(start.positions, engine[0]);
  check('t = 0: three.js positions = the engine frame 0 within float', dStart <= floatBound,
        `max distance ${dStart.toExponential(4)} ≤ ${floatBound.toExponential(4)}`);
  const end = await at(1);
  const dEnd = maxDistance(end.positions, engine[2]);
  check('t = 1: three.js positions = the engine frame 2 within float', dEnd <= floatBound,
        `max distance ${dEnd.toExponential(4)} ≤ ${floatBound.toExponential(4)}`);
  // Negative controls: the check can fail — the start, or a time a little
  // off, is far from the t = 0.5 frame.
  const dControl = maxDistance(start.positions, engine[1]);
  check('control: t = 0 is far from the t = 0.5 frame', dControl > 10 * bound,
        `max distance ${dControl.toExponential(4)} > 10 × bound`);
  const dNear = maxDistance((await at(0.45)).positions, engine[1]);
  check('control: t = 0.45 is outside the bound of the t = 0.5 frame', dNear > bound,
        `max distance ${dNear.toExponential(4)} > ${bound.toExponential(4)}`);

  // Pictures with one camera: the glTF morphed on the GPU by three.js, and
  // the engine's OBJ frames (OBJLoader).
  const pictures = {
    'gltf_t0.5.png': await tab.evaluate((s) => window.viewer.gltfPicture(s), duration / 2),
    'engine_t0.5.png': await tab.evaluate((u) => window.viewer.objPicture(u), workUrl(objFile(1))),
    'gltf_t0.png': await tab.evaluate((s) => window.viewer.gltfPicture(s), 0),
    'engine_t0.png': await tab.evaluate((u) => window.viewer.objPicture(u), workUrl(objFile(0))),
    'gltf_t1.png': await tab.evaluate((s) => window.viewer.gltfPicture(s), duration),
    'engine_t1.png': await tab.evaluate((u) => window.viewer.objPicture(u), workUrl(objFile(2))),
  };
  const names = Object.keys(pictures);
  for (const name of names)
    fs.writeFileSync(path.join(work, name), Buffer.from(pictures[name].split(',')[1], 'base64'));
  console.log(`pictures: ${names.map((n) => path.join(work, n)).join(' ')}`);
  const [m05, m0, m1, c0] = await tab.evaluate(([urls, pairs]) => window.viewer.compare(urls, pairs),
                                               [names.map((n) => pictures[n]), [[0, 1], [2, 3], [4, 5], [2, 1]]]);
  const iou = (c) => c.inter / c.union;
  const xor = (c) => (c.union - c.inter) / c.pixels;
  const describe = (c) => `IoU ${iou(c).toFixed(4)}, XOR ${(100 * xor(c)).toFixed(3)} % of the picture ` +
                          `(${c.a} and ${c.b} pixels)`;
  check('the silhouettes are neither empty nor the whole picture',
        [m05, m0, m1].every((c) => c.a > 0.02 * c.pixels && c.a < 0.9 * c.pixels && c.b > 0.02 * c.pixels &&
                                   c.b < 0.9 * c.pixels));
  check('picture at t = 0.5: glTF silhouette = engine silhouette', iou(m05) >= 0.98, describe(m05));
  check('picture at t = 0: glTF = engine', iou(m0) >= 0.98, describe(m0));
  check('picture at t = 1: glTF = engine', iou(m1) >= 0.98, describe(m1));
  check('control: the t = 0 silhouette differs clearly from the t = 0.5 one', iou(c0) < 0.9, describe(c0));

  // Negative control end to end: the export of another morph of the same
  // pair (straight lines) loads and plays just as well, but is not the
  // engine's t = 0.5 frame.
  const other = await tab.evaluate(([u, d]) => window.viewer.load(u, d), [workUrl(controlGlb), view.split(',').map(Number)]);
  const dOther = maxDistance((await at(0.5)).positions, engine[1]);
  check(`control: the ${path.basename(controlGlb)} export (${other.targets} target) at t = 0.5 is outside the bound`,
        dOther > bound, `max distance ${dOther.toExponential(4)} > ${bound.toExponential(4)}`);
  const otherPicture = await tab.evaluate((s) => window.viewer.gltfPicture(s), duration / 2);
  fs.writeFileSync(path.join(work, 'control_t0.5.png'), Buffer.from(otherPicture.split(',')[1], 'base64'));
  const [cOther] = await tab.evaluate(([urls, pairs]) => window.viewer.compare(urls, pairs),
                                      [[otherPicture, pictures['engine_t0.5.png']], [[0, 1]]]);
  check('control: its picture at t = 0.5 (control_t0.5.png) fails the silhouette check', iou(cOther) < 0.98,
        describe(cOther));

  for (const url of notFound) errors.push(`not found: ${url}`);
  check('no errors in the page', errors.length === 0, errors.join(' | '));
} finally {
  await context.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
