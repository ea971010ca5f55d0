// ringside render BOUT.glb -o boxer.png [--clip NAME] [--time S] [--performer ID]: pictures of the packed boxer drawn
// through the runtime (load_bout, SampleJob, LocalToModelJob, PaletteJob, SkinningJob), so what is
// shown is what the runtime plays, not a second path through the pipeline.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <glm/geometric.hpp>

#include "cli.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/pictures/mesh_render.hpp"
#include "ringside/skin/skinning.hpp"

namespace ringside::cli {

namespace {

struct RenderArgs {
  std::string input, output, clip, performer;
  double time = -1;
  int size = 420;
};

int run_render(const RenderArgs& a) {
  if (auto st = pipeline::check_output(a.output, {a.input}); !st) return report(st.error());
  using namespace ringside::pipeline;
  auto bout = assets::load_bout(a.input);
  if (!bout) return report(bout.error());
  auto performer = bout->performer(a.performer);
  if (!performer) return report(Error::input(a.input, 0, 0, performer.error().where.message));
  const anim::AnimationSet& set = *performer.value()->animation;
  const assets::SkinnedMesh& mesh = *performer.value()->mesh;
  const assets::MeshLod& lod = mesh.lods.front();
  // The posed frame: the clip asked for, else the first jab at its impact, else none.
  int clip = -1;
  double t = a.time;
  if (!a.clip.empty()) {
    clip = set.find_clip(a.clip);
    if (clip < 0) return report(Error::input(a.input, 0, 0, "has no animation named '" + a.clip + "'"));
  } else {
    for (size_t i = 0; i < set.clips.size() && clip < 0; ++i)
      if (set.clips[i].action == "jab") clip = static_cast<int>(i);
  }
  if (clip >= 0 && t < 0) {
    for (const auto& e : set.clips[clip].events)
      if (e.type == anim::EventType::Impact && t < 0) t = e.time;
    if (t < 0) t = 0.5 * set.clips[clip].duration;
  }
  if (!(std::isfinite(t) || clip < 0)) return report(Error::usage("--time must be a finite number of seconds"));

  std::vector<MeshDrawPart> parts;
  for (const auto& p : lod.parts)
    parts.push_back({p.material < static_cast<int>(mesh.materials.size()) ? mesh.materials[p.material].base_color
                                                                          : std::array<float, 4>{0.8f, 0.8f, 0.8f, 1},
                     p.indices});
  const int cell = a.size;
  const int rows = clip >= 0 ? 2 : 1;
  Image img(2 * cell, rows * cell + 20 * rows, {236, 236, 236});
  MeshCanvas canvas(img);
  std::vector<anim::Transform> local(set.skeleton.size());
  std::vector<anim::Float4x4> model(set.skeleton.size()), palette(mesh.skin_joints.size());
  std::vector<float> P(lod.positions.size()), N(lod.normals.size());
  for (int row = 0; row < rows; ++row) {
    if (row == 0) std::copy(set.skeleton.rest.begin(), set.skeleton.rest.end(), local.begin());
    else if (auto st = anim::SampleJob{&set.skeleton, &set.clips[clip], static_cast<float>(t), anim::Wrap::Clamp, nullptr, local}.run(); !st)
      return report(st.error());
    Status st = anim::LocalToModelJob{&set.skeleton, local, {}, model}.run();
    if (st) st = skin::PaletteJob{model, mesh.skin_joints, mesh.inverse_bind, palette}.run();
    if (st) st = skin::SkinningJob{palette, lod.positions, lod.normals, lod.joints, lod.weights, P, N}.run();
    if (!st) return report(st.error());
    glm::dvec3 lo(1e30), hi(-1e30);
    for (size_t i = 0; i + 2 < P.size(); i += 3)
      lo = glm::min(lo, glm::dvec3(P[i], P[i + 1], P[i + 2])), hi = glm::max(hi, glm::dvec3(P[i], P[i + 1], P[i + 2]));
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const int y0 = row * (cell + 20);
    const std::string label = row == 0 ? "rest pose" : set.clips[clip].name + " at " + std::to_string(t).substr(0, 4) + " s";
    for (int col = 0; col < 2; ++col) {
      MeshView v;
      v.x0 = col * cell, v.y0 = y0 + 20, v.width = cell, v.height = cell;
      v.centre = 0.5 * (lo + hi);
      v.look = col == 0 ? glm::dvec3(0, 0, -1) : glm::dvec3(-1, 0, 0);  // front (the boxer faces +Z), then his left side
      v.pixels_per_metre = 0.92 * cell / extent;
      canvas.draw(v, parts, P, N);
      img.text(col * cell + 6, y0 + 4, label + (col == 0 ? ", front" : ", side"), {40, 40, 40}, 2);
    }
  }
  if (auto st = img.write_png(a.output); !st) return report(st.error());
  std::printf("wrote %s: %zu vertices, %zu triangles, %zu pixels drawn\n", a.output.c_str(), lod.vertex_count(),
              lod.triangle_count(), canvas.pixels_drawn());
  return kOk;
}

}  // namespace

void add_render(CLI::App& app, int& exit) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Draw a bout asset's skinned mesh in the rest pose and mid-clip, front and side (PNG)");
  cmd->add_option("input", args->input, "bout asset from `ringside pack` (Draco or plain)")->required();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required();
  cmd->add_option("--clip", args->clip, "animation to pose (default: the first jab)");
  cmd->add_option("--performer", args->performer, "the performer to draw (default: the asset's first)");
  cmd->add_option("--time", args->time, "seconds into the clip (default: its impact event, else its middle)");
  cmd->add_option("--size", args->size, "pixels per view")->check(CLI::Range(64, 4096))->capture_default_str();
  cmd->footer("A software rasteriser (no GPU) over the runtime's skinning. Example: ringside render build/assets/bout.glb -o build/boxer.png");
  cmd->callback([args, &exit] { exit = run_render(*args); });
}

}  // namespace ringside::cli
