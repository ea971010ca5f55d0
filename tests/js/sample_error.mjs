// The world-space error of docs/error_metrics.md between two glTF files, with both sampled by
// three.js (GLTFLoader, AnimationMixer: its own LINEAR and CUBICSPLINE interpolants): every node's
// origin and three virtual points at 3 cm, at every source frame of the first animation. An
// independent check of `ringside simplify --cubic` output; prints the max in mm.
//   node sample_error.mjs SOURCE.glb LOSSY.glb [--rate HZ]   (rate: the source's extras.ringside.frameRate)
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

async function load(path) {
  const bytes = await readFile(path);
  return new Promise((resolve, reject) =>
    new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
}

const [sourcePath, lossyPath] = process.argv.slice(2).filter((a, i, all) => !a.startsWith('--') && all[i - 1] !== '--rate');
const rateArg = process.argv.indexOf('--rate');
const [a, b] = [await load(sourcePath), await load(lossyPath)];
const rate = rateArg > 0 ? Number(process.argv[rateArg + 1]) : a.parser.json.extras?.ringside?.frameRate;
if (!(rate > 0) || a.animations.length === 0 || b.animations.length === 0) {
  console.error('sample_error: no frame rate or no animation');
  process.exit(2);
}
const posers = [a, b].map((g) => {
  const mixer = new THREE.AnimationMixer(g.scene);
  const action = mixer.clipAction(g.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const nodes = [];
  g.scene.traverse((o) => { if (o !== g.scene) nodes.push(o); });
  return { mixer, nodes, scene: g.scene };
});
const duration = Math.max(...a.animations[0].tracks.map((t) => t.times[t.times.length - 1]));
const d = 0.03, points = [new THREE.Vector3(0, 0, 0), new THREE.Vector3(d, 0, 0), new THREE.Vector3(0, d, 0), new THREE.Vector3(0, 0, d)];
const n = Math.floor(duration * rate + 1e-6) + 1;
let worst = 0, worstTime = 0;
const pa = new THREE.Vector3(), pb = new THREE.Vector3();
for (let k = 0; k < n; k++) {
  const t = Math.min(duration, k / rate);
  for (const p of posers) {
    p.mixer.setTime(t);
    p.scene.updateMatrixWorld(true);
  }
  for (let j = 0; j < posers[0].nodes.length; j++)
    for (const v of points) {
      pa.copy(v).applyMatrix4(posers[0].nodes[j].matrixWorld);
      pb.copy(v).applyMatrix4(posers[1].nodes[j].matrixWorld);
      const e = pa.distanceTo(pb);
      if (e > worst) { worst = e; worstTime = t; }
    }
}
console.log(`three: max ${(worst * 1000).toFixed(4)} mm at ${worstTime.toFixed(3)} s over ${n} frames, ${posers[0].nodes.length} nodes`);
