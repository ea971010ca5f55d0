// ringside render ASSET.glb -o boxer.png [--clip NAME] [--time S]
#include <cstdio>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cli.hpp"
#include "ringside/pipeline/mesh_render.hpp"
#include "ringside/pipeline/pack.hpp"
#include "ringside/pipeline/pose.hpp"
#include "ringside/pipeline/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct RenderArgs {
  std::string input, output, clip;
  double time = -1;
  int size = 420;
};

int run_render(const RenderArgs& a) {
  using namespace ringside::pipeline;
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  auto mesh = read_gltf_mesh(a.input, take.value());
  if (!mesh) return report(mesh.error());
  const Take& tk = take.value();
  // The posed frame: the clip asked for, else the first jab at its impact, else none.
  const Animation* anim = nullptr;
  double t = a.time;
  for (const auto& an : tk.animations) {
    const auto& rs = an.extras.contains("ringside") ? an.extras["ringside"] : nlohmann::json::object();
    if (!a.clip.empty() ? an.name == a.clip : (!anim && rs.value("action", "") == "jab")) {
      anim = &an;
      if (t < 0)
        for (const auto& e : rs.value("events", nlohmann::json::array()))
          if (e.value("type", "") == "impact") t = e.value("time", 0.0);
    }
  }
  if (!a.clip.empty() && !anim) return report(Error::input(a.input, 0, 0, "has no animation named '" + a.clip + "'"));
  if (anim && t < 0) t = 0.5 * anim->duration();

  const int cell = a.size;
  const int rows = anim ? 2 : 1;
  Image img(2 * cell, rows * cell + 20 * rows, {236, 236, 236});
  MeshCanvas canvas(img);
  std::vector<LocalTransform> local, world;
  std::vector<std::array<double, 16>> W(tk.nodes.size());
  std::vector<Vec3> P, N;
  for (int row = 0; row < rows; ++row) {
    if (row == 0) rest_local_pose(tk, local);
    else sample_local_pose(tk, *anim, t, local);
    local_to_world(tk, local, world);
    for (size_t i = 0; i < world.size(); ++i) {
      const glm::dmat4 M = glm::translate(glm::dmat4(1.0), world[i].translation) * glm::mat4_cast(world[i].rotation);
      std::copy(glm::value_ptr(M), glm::value_ptr(M) + 16, W[i].begin());
    }
    skin_vertices(mesh.value(), W, P, &N);
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const auto& p : P) lo = glm::min(lo, glm::dvec3(p[0], p[1], p[2])), hi = glm::max(hi, glm::dvec3(p[0], p[1], p[2]));
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const int y0 = row * (cell + 20);
    const std::string label = row == 0 ? "rest pose" : anim->name + " at " + std::to_string(t).substr(0, 4) + " s";
    for (int col = 0; col < 2; ++col) {
      MeshView v;
      v.x0 = col * cell, v.y0 = y0 + 20, v.width = cell, v.height = cell;
      v.centre = 0.5 * (lo + hi);
      v.look = col == 0 ? glm::dvec3(0, 0, -1) : glm::dvec3(-1, 0, 0);  // front (the boxer faces +Z), then his left side
      v.pixels_per_metre = 0.92 * cell / extent;
      canvas.draw(v, mesh.value(), P, N);
      img.text(col * cell + 6, y0 + 4, label + (col == 0 ? ", front" : ", side"), {40, 40, 40}, 2);
    }
  }
  if (auto st = img.write_png(a.output); !st) return report(st.error());
  std::printf("wrote %s: %zu vertices, %zu triangles, %zu pixels drawn\n", a.output.c_str(), mesh->vertex_count(),
              mesh->triangle_count(), canvas.pixels_drawn());
  return kOk;
}

}  // namespace

void add_render(CLI::App& app, int& exit) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Draw a bout asset's skinned mesh in the rest pose and mid-clip, front and side (PNG)");
  cmd->add_option("input", args->input, "glTF with a skinned mesh (bout.glb, Draco or plain)")->required();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required();
  cmd->add_option("--clip", args->clip, "animation to pose (default: the first jab)");
  cmd->add_option("--time", args->time, "seconds into the clip (default: its impact event, else its middle)");
  cmd->add_option("--size", args->size, "pixels per view")->check(CLI::Range(64, 4096))->capture_default_str();
  cmd->footer("A software rasteriser (no GPU). Example: ringside render build/assets/bout.glb -o docs/images/boxer.png");
  cmd->callback([args, &exit] { exit = run_render(*args); });
}

}  // namespace ringside::cli
