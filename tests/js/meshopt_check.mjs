// An independent reading of a simplified take in EXT_meshopt_compression form: three.js's
// GLTFLoader with meshoptimizer's own JavaScript/WebAssembly decoder (MeshoptDecoder), its
// AnimationMixer sampling and its matrices, against the source take read the same way. Prints the
// world-space error of docs/error_metrics.md (every node's position and three virtual points at
// --point-mm along its local axes, at every source frame) and fails when it is over the bounds.
// --normalize renormalizes every sampled quaternion first, as Ringside's runtime and metric do
// (three.js itself does not: a normalized int16 key is off unit length and scales its subtree).
//   node meshopt_check.mjs --source TAKE.glb --lossy SIMPLIFIED.glb --rate 100 --max MM [--p99 MM] [--normalize]
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const sourcePath = opt('--source'), lossyPath = opt('--lossy');
const rate = Number(opt('--rate') ?? 100), maxMm = Number(opt('--max')), p99Mm = opt('--p99') ? Number(opt('--p99')) : 0;
const pointM = Number(opt('--point-mm') ?? 30) / 1000;
const normalize = args.includes('--normalize');
if (!sourcePath || !lossyPath || !(maxMm > 0)) {
  console.error('usage: node meshopt_check.mjs --source TAKE.glb --lossy SIMPLIFIED.glb --rate HZ --max MM [--p99 MM]');
  process.exit(2);
}

await MeshoptDecoder.ready;
async function load(path) {
  const data = await readFile(path);
  const loader = new GLTFLoader();
  loader.setMeshoptDecoder(MeshoptDecoder);
  const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
  const gltf = await new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  const nodes = [];
  gltf.scene.traverse((o) => { if (o !== gltf.scene) nodes.push(o); });
  return { gltf, mixer, nodes, duration: gltf.animations[0].duration };
}

const a = await load(sourcePath), b = await load(lossyPath);
const used = (await readFile(lossyPath)).includes('EXT_meshopt_compression');
const pairs = a.nodes.map((n) => [n, b.gltf.scene.getObjectByName(n.name)]);
if (pairs.some(([, m]) => !m)) { console.error('meshopt_check: a node of the source is missing from the lossy file'); process.exit(1); }
const frames = Math.floor(a.duration * rate + 1e-6) + 1;
const errors = [];
const axes = [null, new THREE.Vector3(pointM, 0, 0), new THREE.Vector3(0, pointM, 0), new THREE.Vector3(0, 0, pointM)];
const pa = new THREE.Vector3(), pb = new THREE.Vector3();
for (let k = 0; k < frames; ++k) {
  const t = Math.min(a.duration, k / rate);
  a.mixer.setTime(t);
  b.mixer.setTime(t);
  if (normalize)
    for (const n of [...a.nodes, ...b.nodes]) n.quaternion.normalize();
  a.gltf.scene.updateMatrixWorld(true);
  b.gltf.scene.updateMatrixWorld(true);
  for (const [na, nb] of pairs) {
    let worst = 0;
    for (const axis of axes) {
      pa.set(0, 0, 0); pb.set(0, 0, 0);
      if (axis) { pa.copy(axis); pb.copy(axis); }
      pa.applyMatrix4(na.matrixWorld);
      pb.applyMatrix4(nb.matrixWorld);
      worst = Math.max(worst, pa.distanceTo(pb));
    }
    errors.push(worst * 1000);
  }
}
const max = Math.max(...errors);
errors.sort((x, y) => x - y);
const p99 = errors[Math.floor(0.99 * (errors.length - 1))];
console.log(`three.js (meshopt ${used ? 'decoded' : 'absent'}): ${pairs.length} nodes, ${frames} frames, max ${max.toFixed(4)} mm, p99 ${p99.toFixed(4)} mm`);
if (!used || max > maxMm + 1e-6 || (p99Mm > 0 && p99 > p99Mm + 1e-6)) {
  console.error(`meshopt_check: over the bound (max ${maxMm} mm${p99Mm ? `, p99 ${p99Mm} mm` : ''}) or not meshopt`);
  process.exit(1);
}
console.log(`within the bounds (max ${maxMm} mm${p99Mm ? `, p99 ${p99Mm} mm` : ''})`);
