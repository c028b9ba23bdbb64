// glTF in -> glTF out in a real viewer: three.js (GLTFLoader, AnimationMixer)
// in headless Chromium, driven by playwright-core, loads the asset `morph run
// ASSET --target T --gltf OUT` wrote from gltf_asset_make.py's asset and checks
// that it is still that asset (hierarchy, texture, attributes, its own
// animation) and that its "morph" clip plays the engine's frames. Prints a
// line per check; exits 1 when any fails. The picture stays in WORK.
//   node gltf_asset_viewer.mjs NODE_MODULES PAGE WORK GLB FRAMES_DIR
// FRAMES_DIR holds frame_0000.obj … frame_0002.obj (`-n 3`: t = 0, 0.5, 1).
import fs from 'node:fs';
import path from 'node:path';
import { check, finish, maxDistance, objPositions, openViewer, positionBound } from './gltf_viewer_lib.mjs';

const [modules, page, work, glb, frames] = process.argv.slice(2);
const engine = [0, 1, 2].map((k) => objPositions(path.join(frames, `frame_000${k}.obj`)));
// The bound of gltf_viewer_lib.mjs: the chord tolerance (1e-3 of the
// diagonal, morph run's default) plus float rounding.
const { floatBound, bound } = positionBound(engine, 1e-3);

const { tab, errors, workUrl, close } = await openViewer(modules, page, work);
try {
  const url = workUrl(glb);
  const info = await tab.evaluate(([u]) => window.viewer.loadAsset(u, 0, [0.3, 1, 0.5]), [url]);
  console.log(`loaded: nodes ${info.nodes.join(', ')}; mesh 0 in ${info.parts} parts under ${info.path.join(' < ')}; ` +
              `${info.vertices} vertices; attributes ${info.attributes.join(', ')}; clips ${info.clips.join(', ')}`);
  check('the node hierarchy is kept (Root > Body, Plate)', ['Root', 'Body', 'Plate'].every((n) => info.nodes.includes(n)) &&
        info.path[0] === 'Body' && info.path.includes('Root'), info.path.join(' < '));
  check('both primitives, the engine frame\'s vertices', info.parts === 2 && info.vertices === engine[0].length / 3,
        `${info.vertices} vs ${engine[0].length / 3}`);
  check('the texture is loaded on both primitives (8 × 8 image)', info.textures.every((w) => w === 8), info.textures.join(', '));
  check('NORMAL, TEXCOORD_0 and COLOR_0 are kept', ['color', 'normal', 'uv'].every((a) => info.attributes.includes(a)));
  check('the old targets first, then the baked ones', info.targets[0] === 'bend' && info.targets[1] === 'bulge' &&
        info.targets.length > 2 && info.targets.slice(2).every((n) => n.startsWith('morph t=')), info.targets.join(', '));
  const clip = (name) => info.clips.find((c) => c.startsWith(name + ' '));
  check('clips "wiggle" (the asset\'s) and "morph"', clip('wiggle') && clip('morph'));
  const duration = clip('morph') ? +clip('morph').split(' ')[1] : 1;

  const at = (name, s) => tab.evaluate(([n, t]) => window.viewer.assetAt(n, t), [name, s]);
  const mid = await at('morph', duration / 2), start = await at('morph', 0), end = await at('morph', duration);
  const dMid = maxDistance(mid.positions, engine[1]);
  check('t = 0.5: three.js positions = the engine frame within the bound', dMid <= bound,
        `${dMid.toExponential(4)} ≤ ${bound.toExponential(4)}`);
  const d0 = maxDistance(start.positions, engine[0]), d1 = maxDistance(end.positions, engine[2]);
  check('t = 0 and t = 1: = the engine frames within float', d0 <= floatBound && d1 <= floatBound,
        `${d0.toExponential(3)}, ${d1.toExponential(3)} ≤ ${floatBound.toExponential(3)}`);
  const dNear = maxDistance((await at('morph', 0.45 * duration)).positions, engine[1]);
  check('control: t = 0.45 is outside the bound of the t = 0.5 frame', dNear > bound, dNear.toExponential(4));

  // NORMAL targets: the export turns the asset's normal by the rotation that
  // takes the morph's smooth normal at t = 0 to the one at t = 1. The exact
  // bent normals are the asset's own "bend" target (base + NORMAL delta, exact
  // for this shape), so at t = 1, per vertex, the angle to them is at most
  // e0 + e1: the angles between the smooth normals (computed here from the
  // engine's frames, area-weighted) and the exact ones at t = 0 and t = 1.
  const faces = fs.readFileSync(path.join(frames, 'frame_0000.obj'), 'utf8').split('\n')
    .filter((l) => l.startsWith('f ')).map((l) => l.trim().split(/\s+/).slice(1).map((x) => parseInt(x, 10) - 1));
  const smooth = (p) => {
    const n = new Array(p.length).fill(0);
    for (const [a, b, c] of faces) {
      const u = [0, 1, 2].map((k) => p[3 * b + k] - p[3 * a + k]), v = [0, 1, 2].map((k) => p[3 * c + k] - p[3 * a + k]);
      const x = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      for (const i of [a, b, c]) for (let k = 0; k < 3; ++k) n[3 * i + k] += x[k];
    }
    for (let i = 0; i < n.length; i += 3) {
      const l = Math.hypot(n[i], n[i + 1], n[i + 2]);
      for (let k = 0; k < 3; ++k) n[i + k] /= l;
    }
    return n;
  };
  const angles = (a, b) => {
    const out = [];
    for (let i = 0; i < a.length; i += 3) {
      const c = a[i] * b[i] + a[i + 1] * b[i + 1] + a[i + 2] * b[i + 2];
      out.push(Math.acos(Math.min(1, Math.max(-1, c))) * 180 / Math.PI);
    }
    return out;
  };
  const exactEnd = await tab.evaluate(() => window.viewer.bendNormals());
  const exactStart = (await at('wiggle', 0)).normals;  // weights 0: the asset's own normals
  const e0 = angles(smooth(engine[0]), exactStart), e1 = angles(smooth(engine[2]), exactEnd);
  const slack = 1e-3;  // degrees: float rounding of unit vectors
  const over = (got) => angles(got, exactEnd).map((a, i) => a - (e0[i] + e1[i] + slack));
  const worstOver = (got) => Math.max(...over(got));
  const worstBound = Math.max(...e0.map((a, i) => a + e1[i]));
  check('t = 1: every morphed normal is within e0 + e1 of the exact bent one', worstOver(end.normals) <= 0,
        `worst angle ${Math.max(...angles(end.normals, exactEnd)).toFixed(3)}°, largest bound ${worstBound.toFixed(3)}°`);
  check('control: the unmorphed normals are not', worstOver(exactStart) > 0,
        `worst angle ${Math.max(...angles(exactStart, exactEnd)).toFixed(3)}°`);

  // The asset's own animation still plays its own target ("bulge": radius × 1.2).
  const wiggle = await at('wiggle', 1);
  const bulge = await tab.evaluate(() => window.viewer.bulgePositions());
  const dW = maxDistance(wiggle.positions, bulge);
  check('"wiggle" at 1 s is still the base + "bulge"', dW <= floatBound, dW.toExponential(3));

  const picture = await tab.evaluate(([d]) => window.viewer.assetPicture('morph', d), [duration / 2]);
  fs.writeFileSync(path.join(work, 'asset_t0.5.png'), Buffer.from(picture.url.split(',')[1], 'base64'));
  check('the picture shows the red/blue checker texture', picture.red > 200 && picture.blue > 200,
        `${picture.red} red, ${picture.blue} blue pixels (${path.join(work, 'asset_t0.5.png')})`);
  check('no errors in the page', errors.length === 0, errors.join(' | '));
} finally {
  await close();
}
finish();
