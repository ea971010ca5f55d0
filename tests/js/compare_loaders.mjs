// Opens a bout asset with two independent loaders and checks that they report what
// `ringside inspect --json` reports: joint count, animation count and every animation's duration.
//   node compare_loaders.mjs --inspect INSPECT.json --three FILE.glb [--assimp-dump DUMP.xml]
// three.js: GLTFLoader, with Draco decoded by Google's draco3d (WebAssembly) through a small
// DRACOLoader stand-in (DRACOLoader itself needs Web Workers, which Node lacks).
// assimp: the XML dump of `assimp dump FILE DUMP.xml` (animation durations in ticks).
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import draco3d from 'draco3d';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const inspectPath = opt('--inspect'), threePath = opt('--three'), dumpPath = opt('--assimp-dump');
if (!inspectPath || !threePath) {
  console.error('usage: node compare_loaders.mjs --inspect INSPECT.json --three FILE.glb [--assimp-dump DUMP.xml]');
  process.exit(2);
}
const inspect = JSON.parse(await readFile(inspectPath, 'utf8'));
const expected = {
  joints: inspect.jointCount,
  animations: inspect.animationCount,
  durations: Object.fromEntries(inspect.animations.map((a) => [a.name, a.duration])),
};

class NodeDracoLoader {
  constructor(module) { this.m = module; }
  preload() { return this; }
  decodeDracoFile(buffer, callback, attributeIDs, attributeTypes, _colorSpace, onError) {
    try {
      const M = this.m;
      const decoder = new M.Decoder();
      const db = new M.DecoderBuffer();
      db.Init(new Int8Array(buffer), buffer.byteLength);
      const mesh = new M.Mesh();
      const status = decoder.DecodeBufferToMesh(db, mesh);
      if (!status.ok()) throw new Error('draco3d: ' + status.error_msg());
      const geometry = new THREE.BufferGeometry();
      const n = mesh.num_faces() * 3;
      const ptr = M._malloc(n * 4);
      decoder.GetTrianglesUInt32Array(mesh, n * 4, ptr);
      geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(M.HEAPU32.buffer, ptr, n).slice(), 1));
      M._free(ptr);
      const types = { Float32Array: [M.DT_FLOAT32, Float32Array], Uint8Array: [M.DT_UINT8, Uint8Array],
                      Uint16Array: [M.DT_UINT16, Uint16Array], Uint32Array: [M.DT_UINT32, Uint32Array],
                      Int8Array: [M.DT_INT8, Int8Array], Int16Array: [M.DT_INT16, Int16Array] };
      for (const name in attributeIDs) {
        const att = decoder.GetAttributeByUniqueId(mesh, attributeIDs[name]);
        if (!att || att.ptr === 0) throw new Error(`draco3d: no attribute ${name}`);
        const [dt, Ctor] = types[attributeTypes[name]];
        const count = mesh.num_points() * att.num_components();
        const bytes = count * Ctor.BYTES_PER_ELEMENT;
        const p = M._malloc(bytes);
        decoder.GetAttributeDataArrayForAllPoints(mesh, att, dt, bytes, p);
        const array = new Ctor(M.HEAPU8.buffer, p, count).slice();
        M._free(p);
        geometry.setAttribute(name, new THREE.BufferAttribute(array, att.num_components()));
      }
      M.destroy(mesh); M.destroy(db); M.destroy(decoder);
      callback(geometry);
    } catch (e) {
      onError(e);
    }
  }
}

const failures = [];
function compare(loader, got) {
  if (got.joints !== expected.joints) failures.push(`${loader}: ${got.joints} joints, inspect says ${expected.joints}`);
  if (got.animations !== expected.animations)
    failures.push(`${loader}: ${got.animations} animations, inspect says ${expected.animations}`);
  for (const [name, d] of Object.entries(expected.durations)) {
    if (!(name in got.durations)) failures.push(`${loader}: no animation '${name}'`);
    else if (Math.abs(got.durations[name] - d) > 1e-4)
      failures.push(`${loader}: '${name}' lasts ${got.durations[name]} s, inspect says ${d} s`);
  }
  console.log(`${loader}: ${got.joints} joints, ${got.animations} animations, ${got.vertices ?? '?'} vertices`);
}

// three.js
{
  const bytes = await readFile(threePath);
  const loader = new GLTFLoader();
  loader.setDRACOLoader(new NodeDracoLoader(await draco3d.createDecoderModule({})));
  const gltf = await new Promise((resolve, reject) =>
    loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
  // Joints: the bones of every skin (a bout asset has one skin per performer, its levels of detail
  // sharing it), each bone once.
  const bones = new Set();
  let vertices = 0;
  gltf.scene.traverse((o) => {
    if (o.isSkinnedMesh) {
      for (const b of o.skeleton.bones) bones.add(b);
      vertices += o.geometry.attributes.position.count;
      const w = o.geometry.attributes.skinWeight;
      for (let i = 0; i < w.count; ++i) {
        const s = w.getX(i) + w.getY(i) + w.getZ(i) + w.getW(i);
        if (Math.abs(s - 1) > 1e-4) { failures.push(`three: vertex ${i} weights sum to ${s}`); break; }
      }
    }
  });
  compare('three', { joints: bones.size, animations: gltf.animations.length, vertices,
                     durations: Object.fromEntries(gltf.animations.map((a) => [a.name, a.duration])) });
}

// assimp (XML dump): bones named by the meshes, and animations with their durations in ticks.
if (dumpPath) {
  const xml = await readFile(dumpPath, 'utf8');
  const bones = new Set([...xml.matchAll(/<Bone name="([^"]*)"/g)].map((m) => m[1]));
  const anims = [...xml.matchAll(/<Animation name="([^"]*)" duration="([^"]*)" tick_cnt="([^"]*)"/g)];
  compare('assimp', { joints: bones.size, animations: anims.length,
                      durations: Object.fromEntries(anims.map((m) => [m[1], Number(m[2]) / Number(m[3])])) });
}

for (const f of failures) console.error('FAIL ' + f);
process.exit(failures.length ? 1 : 0);
