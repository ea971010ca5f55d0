// The bout viewer's renderer (OpenGL 3.3 core): the ring (canvas, corner posts, three ropes), both
// boxers each from his performer's skinned mesh with his own look, linear blend skinning on the GPU in
// the vertex shader from the runtime's joint palette, a key light with contact shadows under the
// boxers, seen through a Camera (a plain view; broadcast_camera.hpp moves one through the bout). The only layer that links OpenGL; it needs a current
// GL context (a window, or the headless EGL context of headless.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::viewer {

// A view: eye, look-at point and lens.
struct Camera {
  anim::Float3 eye{0, 2.2f, -5.5f}, target{0, 1.0f, 0};
  float fov_y_deg = 45, near_m = 0.1f, far_m = 60;
  std::array<float, 16> view_projection(float aspect) const;  // column-major
};

class Renderer {
 public:
  // Uploads each corner's performer's mesh (levels of detail; a mesh the two share once) and builds
  // the shaders and the ring (context current). corners[0] red, [1] blue; the performers must
  // outlive the renderer's use of them only through the meshes it shares.
  static Result<std::unique_ptr<Renderer>> create(std::array<const assets::Performer*, 2> corners, float ring_half_size);
  // Both corners as the asset's first performer.
  static Result<std::unique_ptr<Renderer>> create(const assets::BoutAsset& asset, float ring_half_size);
  ~Renderer();

  // Draws one frame of the bout into the bound framebuffer (width x height pixels), from the poses
  // Bout::evaluate_for_drawing() evaluated (a boxer without an evaluated pose is not drawn).
  void draw(const sim::Bout& bout, std::span<const assets::ActorLook, 2> looks, const Camera& camera, int width, int height);
  // GPU skinning of `lod` for an actor's model pose, read back by transform feedback: 3 floats per
  // vertex in world space (the test against the CPU's SkinningJob); empty unless model() was evaluated.
  std::vector<float> skin_on_gpu(const anim::Actor& actor, int lod, int corner = 0);  // with `corner`'s mesh
  int lod_for_distance(float metres, int corner = 0) const;  // finest within 4.5 m, coarser beyond
  // Skin on the CPU (skin::SkinningJob, uploaded each frame) instead of in the vertex shader: the
  // comparison of docs/viewer.md.
  void set_cpu_skinning(bool on);

 private:
  Renderer() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ringside::viewer
