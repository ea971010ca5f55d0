#include "ringside/pack/replay.hpp"

#include <algorithm>
#include <cstring>

#include "ringside/infra/glb_builder.hpp"
#include "ringside/rig/mesh_gltf.hpp"
#include "ringside/rig/skinned_mesh.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/sim/ring_mesh.hpp"

namespace ringside::pipeline {

namespace {

// The recorded rotations of skeleton node `i` of corner `c` (his nodes start at `first`; for a
// root, its translations too).
Status add_recorded_tracks(const ReplayRecording& rec, const anim::Skeleton& skeleton, int c, size_t first, size_t i,
                           const std::vector<float>& times, Animation& anim) {
  const size_t n = skeleton.size();
  for (const auto& pose : rec.poses[c])
    if (pose.size() != n) return Error::usage("replay: a recorded pose has the wrong node count");
  Track rot;
  rot.node = static_cast<int>(first + i);
  rot.path = TrackPath::Rotation;
  rot.times = times;
  for (const auto& pose : rec.poses[c]) {
    const auto& q = pose[i].rotation;
    rot.values.insert(rot.values.end(), {q.x, q.y, q.z, q.w});
  }
  anim.tracks.push_back(std::move(rot));
  if (skeleton.parents[i] < 0) {  // only the roots move; the other bones are rigid
    Track tr;
    tr.node = static_cast<int>(first + i);
    tr.path = TrackPath::Translation;
    tr.times = times;
    for (const auto& pose : rec.poses[c]) {
      const auto& t = pose[i].translation;
      tr.values.insert(tr.values.end(), {t.x, t.y, t.z});
    }
    anim.tracks.push_back(std::move(tr));
  }
  return {};
}

// Both skeletons in one take (red's nodes, then blue's; each his own performer's) with the recorded
// motion as "bout". first[c] is where corner c's nodes start.
Result<Take> replay_take(std::array<const anim::Skeleton*, 2> skeletons, const ReplayRecording& rec, size_t frames,
                         std::array<size_t, 2>& first) {
  Take take;
  for (int c = 0; c < 2; ++c) {
    const auto& skeleton = *skeletons[c];
    first[c] = take.nodes.size();
    for (size_t i = 0; i < skeleton.size(); ++i) {
      Node node;
      node.name = rec.names[c] + "_" + skeleton.names[i];
      const int p = skeleton.parents[i];
      node.parent = p < 0 ? -1 : p + static_cast<int>(first[c]);
      const auto& r = skeleton.rest[i];
      node.translation = {r.translation.x, r.translation.y, r.translation.z};
      node.rotation = {r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w};
      node.end_site = skeleton.end_site[i];
      take.nodes.push_back(node);
    }
  }
  Animation anim;
  anim.name = "bout";
  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) times[k] = static_cast<float>(k) * rec.frame_dt;
  for (int c = 0; c < 2; ++c)
    for (size_t i = 0; i < skeletons[c]->size(); ++i)
      if (auto st = add_recorded_tracks(rec, *skeletons[c], c, first[c], i, times, anim); !st) return st.error();
  take.animations.push_back(std::move(anim));
  take.frame_rate = 1.0 / rec.frame_dt;
  take.extras = {{"ringside", {{"kind", "replay"}, {"corners", rec.names}, {"frames", frames}}}};
  if (rec.extras.is_object())
    for (const auto& [key, value] : rec.extras.items()) take.extras["ringside"][key] = value;
  return take;
}

// Corner `c`'s boxer: the finest level of his performer's mesh, skinned to his skeleton (his nodes
// start at `first`), in his look.
SkinnedMesh corner_mesh(const assets::SkinnedMesh& mesh, const ReplayRecording& rec, int c, size_t first) {
  const auto& lod = mesh.lods.front();
  SkinnedMesh m;
  const size_t nv = lod.vertex_count();
  for (size_t v = 0; v < nv; ++v) {
    m.positions.push_back({lod.positions[3 * v], lod.positions[3 * v + 1], lod.positions[3 * v + 2]});
    m.normals.push_back({lod.normals[3 * v], lod.normals[3 * v + 1], lod.normals[3 * v + 2]});
    m.uvs.push_back({0, 0});
    std::vector<std::pair<int, double>> w;
    for (int k = 0; k < 4; ++k)
      if (lod.weights[4 * v + k] > 0) w.emplace_back(lod.joints[4 * v + k], lod.weights[4 * v + k]);
    const auto q = quantize_influences(w);
    std::array<std::uint16_t, 4> j{};
    for (int k = 0; k < 4; ++k) j[k] = static_cast<std::uint16_t>(q.ids[k] < 0 ? 0 : q.ids[k]);
    m.joints.push_back(j);
    m.weights.push_back(q.weights);
  }
  for (const auto& p : lod.parts) m.parts.push_back({p.material, p.indices});
  for (size_t k = 0; k < mesh.materials.size(); ++k) {
    Material mat;
    mat.name = rec.names[c] + "_" + mesh.materials[k].name;
    mat.base_color = k < rec.looks[c].colours.size() ? rec.looks[c].colours[k] : mesh.materials[k].base_color;
    mat.roughness = mesh.materials[k].roughness;
    m.materials.push_back(mat);
  }
  for (size_t j = 0; j < mesh.skin_joints.size(); ++j) {
    m.skin_joints.push_back(static_cast<int>(mesh.skin_joints[j] + first));
    std::array<float, 16> ibm;
    std::copy(mesh.inverse_bind[j].m, mesh.inverse_bind[j].m + 16, ibm.begin());
    m.inverse_bind.push_back(ibm);
  }
  return m;
}

// The ring: one unskinned mesh of four coloured parts at the scene root.
void add_ring(GlbBuilder& b, float h) {
  auto& doc = b.doc();
  nlohmann::json prims = nlohmann::json::array();
  std::vector<std::vector<float>> pos, nrm;
  for (const auto& part : sim::ring_mesh(h)) {
    auto& p = pos.emplace_back();
    auto& q = nrm.emplace_back();
    for (size_t i = 0; i + 5 < part.triangles.size(); i += 6) {
      p.insert(p.end(), part.triangles.begin() + i, part.triangles.begin() + i + 3);
      q.insert(q.end(), part.triangles.begin() + i + 3, part.triangles.begin() + i + 6);
    }
    const int material = static_cast<int>(doc["materials"].size());
    doc["materials"].push_back({{"name", "ring_" + part.name},
                                {"pbrMetallicRoughness", {{"baseColorFactor", {part.colour[0], part.colour[1], part.colour[2], 1.0}},
                                                          {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}});
    const auto view = [&](const std::vector<float>& v) {
      std::vector<std::uint8_t> bytes(v.size() * 4);
      std::memcpy(bytes.data(), v.data(), bytes.size());
      return b.add_buffer_view_copy(std::move(bytes), 34962);  // ARRAY_BUFFER
    };
    std::vector<double> lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
    for (size_t i = 0; i < p.size(); ++i) lo[i % 3] = std::min<double>(lo[i % 3], p[i]), hi[i % 3] = std::max<double>(hi[i % 3], p[i]);
    const int pa = b.add_accessor(view(p), p.size() / 3, 5126, "VEC3", false, &lo, &hi);
    const int na = b.add_accessor(view(q), q.size() / 3, 5126, "VEC3", false);
    prims.push_back({{"attributes", {{"POSITION", pa}, {"NORMAL", na}}}, {"material", material}});
  }
  doc["meshes"].push_back({{"name", "ring"}, {"primitives", prims}});
  doc["nodes"].push_back({{"name", "ring"}, {"mesh", doc["meshes"].size() - 1}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
}

}  // namespace

Result<std::vector<std::uint8_t>> write_replay(std::array<const assets::Performer*, 2> corners, const ReplayRecording& rec, float h) {
  for (const auto* p : corners)
    if (!p || !p->animation || !p->mesh || p->mesh->lods.empty()) return Error::usage("replay: a corner has no performer with a mesh");
  const size_t frames = rec.poses[0].size();
  if (frames < 2 || rec.poses[1].size() != frames) return Error::usage("replay: needs at least two frames of both boxers");
  std::array<size_t, 2> first{};
  auto take = replay_take({&corners[0]->animation->skeleton, &corners[1]->animation->skeleton}, rec, frames, first);
  if (!take) return take.error();
  // The last check: no non-finite pose reaches the replay (it names the node and channel).
  if (auto st = check_finite(take.value(), "the replay"); !st) return st.error();
  GlbBuilder b;
  add_take(b, take.value());
  std::array<SkinnedMesh, 2> meshes;  // referenced by the builder until finish()
  for (int c = 0; c < 2; ++c) {
    MeshWriteOptions opt;
    opt.draco = false;
    opt.lods = false;
    meshes[c] = corner_mesh(*corners[c]->mesh, rec, c, first[c]);
    if (auto st = add_skinned_mesh(b, {meshes[c]}, rec.names[c] + "_boxer", opt); !st) return st.error();
    b.doc()["skins"].back()["skeleton"] = static_cast<int>(first[c] + static_cast<size_t>(corners[c]->animation->root));
  }
  add_ring(b, h);
  return b.finish();
}

Result<std::vector<std::uint8_t>> write_replay(const assets::BoutAsset& asset, const ReplayRecording& rec, float h) {
  if (asset.performers.empty()) return Error::usage("replay: the bout asset has no performers");
  return write_replay({&asset.performers.front(), &asset.performers.front()}, rec, h);
}

}  // namespace ringside::pipeline
