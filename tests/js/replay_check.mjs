// Opens a `ringside bout --export` replay with three.js's GLTFLoader and prints what a viewer would
// see: skinned meshes, animations and their durations, and whether the ring is there.
//   node replay_check.mjs REPLAY.glb
import { readFile } from 'node:fs/promises';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const bytes = await readFile(process.argv[2]);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
// three.js makes a SkinnedMesh per primitive (one per material); a boxer is one skeleton.
const skeletons = new Map();
let ring = false;
gltf.scene.traverse((o) => {
  if (o.isSkinnedMesh) skeletons.set(o.skeleton.bones[0].uuid, o.skeleton.bones.length);
  if (o.name === 'ring') ring = true;
});
const skinned = skeletons.size, bones = [...skeletons.values()];
const anims = gltf.animations.map((a) => `${a.name} ${a.duration.toFixed(4)} s`).join(', ');
console.log(`three: ${skinned} skinned boxers (${bones.join(' and ')} bones), ring ${ring ? 'present' : 'missing'}, ${gltf.animations.length} animation: ${anims}`);
process.exit(skinned === 2 && ring ? 0 : 1);
