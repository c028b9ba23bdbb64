// The glTF export in a real viewer: three.js (GLTFLoader, AnimationMixer,
// WebGLRenderer) in headless Chromium, driven by playwright-core. Serves
// gltf_viewer.html, three and the test's files from a tiny HTTP server on
// 127.0.0.1, plays the export's animation and compares what three.js shows
// at mid-animation with the engine's own t = 0.5 frame: the positions, and the
// silhouette in a picture. Prints a line per check; exits 1 when any fails.
//   node gltf_viewer.mjs NODE_MODULES PAGE WORK GLB FRAMES_DIR VIEW_X,Y,Z CONTROL_GLB [QUANTIZED_GLB]
// FRAMES_DIR holds frame_0000.obj, frame_0001.obj, frame_0002.obj: `morph run
// … -n 3`, t = 0, 0.5, 1. CONTROL_GLB is the export of another morph of the
// same pair (linear), which must fail the t = 0.5 checks. QUANTIZED_GLB, the
// same morph with --gltf-quantize (KHR_mesh_quantization), must give the same
// world positions within the bound plus its quantisation. The pictures are
// written into WORK.
import fs from 'node:fs';
import path from 'node:path';
import { check, finish, maxDistance, objPositions, openViewer, positionBound } from './gltf_viewer_lib.mjs';

const [modules, page, work, glb, frames, view, controlGlb, quantizedGlb] = process.argv.slice(2);
const objFile = (k) => path.join(frames, `frame_000${k}.obj`);
const engine = [0, 1, 2].map((k) => objPositions(objFile(k)));

// The bound (gltf_viewer_lib.mjs positionBound): the export's chord tolerance
// (default 1e-3, as `morph run` is called here) plus float rounding.
const tolerance = 1e-3;
const { diagonal, floatBound, bound } = positionBound(engine, tolerance);
console.log(`bound at t = 0.5: ${tolerance} × diagonal ${diagonal.toPrecision(6)} + float ${floatBound.toExponential(3)}` +
            ` = ${bound.toExponential(4)}; at t = 0 and 1: float ${floatBound.toExponential(3)}`);

const { tab, errors, workUrl, close } = await openViewer(modules, page, work);
try {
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

  if (quantizedGlb) {
    // The quantised export: three.js decodes KHR_mesh_quantization; its node
    // maps the 16-bit grid back, a step of scale/32767, so each shape is within
    // √3·scale/(2·32767) of its float positions.
    const q = await tab.evaluate(([u, d]) => window.viewer.load(u, d), [workUrl(quantizedGlb), view.split(',').map(Number)]);
    const world = (t) => tab.evaluate((s) => window.viewer.worldAt(s), t * q.duration);
    const w0 = await world(0), w5 = await world(0.5), w1 = await world(1);
    const qBound = Math.sqrt(3) * w0.scale / (2 * 32767);
    check(`quantised (${path.basename(quantizedGlb)}): normalized 16-bit positions, ${q.targets} targets`,
          w0.normalized === true && q.targets === info.targets);
    const dq = [maxDistance(w0.positions, engine[0]), maxDistance(w5.positions, engine[1]), maxDistance(w1.positions, engine[2])];
    check('quantised: t = 0, 0.5, 1 = the engine frames within the bound + quantisation',
          dq[0] <= floatBound + qBound && dq[1] <= bound + qBound && dq[2] <= floatBound + qBound,
          `${dq.map((d) => d.toExponential(3)).join(', ')}; quantisation ${qBound.toExponential(3)}`);
    check('quantised: control: t = 0 is far from the t = 0.5 frame', maxDistance(w0.positions, engine[1]) > 10 * bound);
  }
  check('no errors in the page', errors.length === 0, errors.join(' | '));
} finally {
  await close();
}
finish();
