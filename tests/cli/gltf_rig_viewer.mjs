// Rigs to glTF in a real viewer: three.js (GLTFLoader with its sparse
// accessors, AnimationMixer) in headless Chromium plays the "morph" clip of
// `morph rig … --gltf OUT` and, at every keyframe, what it shows must be the
// rig's own frame within the bound gltf_rig_check.py derived for that
// keyframe (its output, CHECK_TXT: "… keyframe F (T s): … <= BOUND" lines).
// Prints a line per check; exits 1 when any fails.
//   node gltf_rig_viewer.mjs NODE_MODULES PAGE WORK GLB FRAMES_DIR CHECK_TXT
import fs from 'node:fs';
import path from 'node:path';
import { check, finish, maxDistance, objPositions, openViewer } from './gltf_viewer_lib.mjs';

const [modules, page, work, glb, frames, checkTxt] = process.argv.slice(2);
const keys = [];
for (const line of fs.readFileSync(checkTxt, 'utf8').split('\n')) {
  const m = /keyframe (\d+) \(([-0-9.e+]+) s\):.*<= ([-0-9.e+]+)$/.exec(line);
  if (m) keys.push({ frame: +m[1], time: +m[2], bound: +m[3] });
}
check('keyframes and bounds from gltf_rig_check.py', keys.length > 1, `${keys.length}`);
const { tab, errors, workUrl, close } = await openViewer(modules, page, work);
try {
  const info = await tab.evaluate(([u]) => window.viewer.loadAsset(u, 0, [1, 0.3, 0.2]), [workUrl(glb)]);
  console.log(`loaded: ${info.vertices} vertices, ${info.targets.length} targets, clips ${info.clips.join(', ')}`);
  check('one mesh, its in-between targets, the clip "morph"', info.parts === 1 && info.targets.length > 1 &&
        info.clips.some((c) => c.startsWith('morph ')));
  for (const k of keys) {
    const frame = objPositions(path.join(frames, `frame_${String(k.frame).padStart(4, '0')}.obj`));
    const at = await tab.evaluate(([t]) => window.viewer.assetAt('morph', t), [k.time]);
    const d = maxDistance(at.positions, frame);
    check(`keyframe ${k.frame} (${k.time} s): three.js = the rig's frame within its bound`, d <= k.bound,
          `${d.toExponential(3)} <= ${k.bound.toExponential(3)}`);
  }
  // Control: a keyframe's frame against another keyframe's picture.
  const last = keys[keys.length - 1];
  const first = await tab.evaluate(([t]) => window.viewer.assetAt('morph', t), [keys[0].time]);
  const dControl = maxDistance(first.positions, objPositions(path.join(frames, `frame_${String(last.frame).padStart(4, '0')}.obj`)));
  check('control: the first keyframe is not the last frame', dControl > last.bound, dControl.toExponential(3));
  check('no errors in the page', errors.length === 0, errors.join(' | '));
} finally {
  await close();
}
finish();
