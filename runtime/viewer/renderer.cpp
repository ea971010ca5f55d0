#include "ringside/viewer/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ringside/sim/ring_mesh.hpp"
#include "ringside/skin/skinning.hpp"

namespace ringside::viewer {

using anim::Float3;

namespace {

// GPU linear blend skinning: each vertex blends up to four palette matrices (model x inverse
// bind) by its weights, exactly as skin::SkinningJob does on the CPU. v_world is also captured by
// transform feedback for the test against the CPU.
const char* kSkinnedVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_joints;
layout(location = 3) in vec4 a_weights;
uniform mat4 u_palette[64];
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
void main() {
  mat4 m = a_weights.x * u_palette[int(a_joints.x)] + a_weights.y * u_palette[int(a_joints.y)] +
           a_weights.z * u_palette[int(a_joints.z)] + a_weights.w * u_palette[int(a_joints.w)];
  vec4 w = m * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(m) * a_normal;
  gl_Position = u_view_proj * w;
}
)";

const char* kStaticVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
uniform vec4 u_offset;  // xyz translation, w uniform scale (contact shadows)
out vec3 v_world;
out vec3 v_normal;
void main() {
  v_world = a_position * u_offset.w + u_offset.xyz;
  v_normal = a_normal;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
)";

// A key light from above and to the side, a sky fill, linear colours written as sRGB.
const char* kFs = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_colour;
uniform int u_unlit;
out vec4 o_colour;
void main() {
  vec3 c = u_colour.rgb;
  if (u_unlit == 0) {
    vec3 n = normalize(v_normal);
    float key = max(dot(n, normalize(vec3(0.35, 1.0, -0.45))), 0.0);
    float fill = 0.5 + 0.5 * n.y;
    c *= 0.18 + 0.7 * key + 0.22 * fill;
  }
  o_colour = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), u_colour.a);
}
)";

GLuint compile(GLenum type, const char* src, std::string& log) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    log = buf;
  }
  return s;
}

GLuint link(const char* vs, const char* fs, bool capture, std::string& log) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, vs, log));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs, log));
  if (capture) {
    const char* varyings[] = {"v_world"};
    glTransformFeedbackVaryings(p, 1, varyings, GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
    log += buf;
    return 0;
  }
  return p;
}

struct Geometry {
  std::vector<float> data;  // position, normal interleaved
  void box(Float3 lo, Float3 hi) {
    const Float3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                         {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3}, {1, 2, 6, 5}, {3, 7, 6, 2}, {0, 1, 5, 4}};
    const Float3 n[6] = {{0, 0, -1}, {0, 0, 1}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    for (int i = 0; i < 6; ++i)
      for (int k : {0, 1, 2, 0, 2, 3}) {
        const Float3& p = c[f[i][k]];
        data.insert(data.end(), {p.x, p.y, p.z, n[i].x, n[i].y, n[i].z});
      }
  }
  void disc(int segments) {  // unit disc at y = 0, facing up
    for (int i = 0; i < segments; ++i) {
      const float a0 = 2 * 3.14159265f * i / segments, a1 = 2 * 3.14159265f * (i + 1) / segments;
      data.insert(data.end(), {0, 0, 0, 0, 1, 0, std::cos(a1), 0, std::sin(a1), 0, 1, 0, std::cos(a0), 0, std::sin(a0), 0, 1, 0});
    }
  }
};

struct StaticMesh {
  GLuint vao = 0, vbo = 0;
  GLsizei count = 0;
  void upload(const Geometry& g) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.data.size() * 4), g.data.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
    count = static_cast<GLsizei>(g.data.size() / 6);
  }
};

struct SkinnedLod {
  GLuint vao = 0, buffers[5] = {};
  GLuint cpu_vao = 0, cpu_buffers[2] = {};  // positions and normals skinned on the CPU, uploaded per frame
  GLsizei vertices = 0;
  std::vector<std::pair<size_t, size_t>> parts;  // first index, count
  std::vector<int> materials;
};

std::array<float, 16> multiply(const std::array<float, 16>& a, const std::array<float, 16>& b) {
  std::array<float, 16> r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}

}  // namespace

// One performer's mesh on the GPU: his levels of detail.
struct SkinnedGpuMesh {
  std::shared_ptr<const assets::SkinnedMesh> mesh;
  std::vector<SkinnedLod> lods;
};

struct Renderer::Impl {
  std::vector<SkinnedGpuMesh> meshes;  // each performer's once
  std::array<int, 2> corner_mesh{0, 0};  // red's and blue's in `meshes`
  GLuint skinned = 0, flat = 0;
  StaticMesh canvas, apron, posts, ropes, floor, disc;
  GLuint feedback = 0;
  std::vector<anim::Float4x4> palette;
  bool cpu_skinning = false;
  std::vector<float> cpu_positions, cpu_normals;
};

std::array<float, 16> Camera::view_projection(float aspect) const {
  Float3 f = target - eye;
  f = f * (1 / length(f));
  Float3 s = cross(f, {0, 1, 0});
  s = s * (1 / length(s));
  const Float3 u = cross(s, f);
  const std::array<float, 16> view = {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
                                      -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
  const float t = 1 / std::tan(fov_y_deg * 3.14159265f / 360), n = near_m, fa = far_m;
  const std::array<float, 16> proj = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (fa + n) / (n - fa), -1, 0, 0, 2 * fa * n / (n - fa), 0};
  return multiply(proj, view);
}

namespace {

// Uploads a mesh's levels of detail: GPU-skinned arrays, and the buffers the CPU path fills.
std::vector<SkinnedLod> upload_lods(const assets::SkinnedMesh& mesh) {
  std::vector<SkinnedLod> out;
  for (const auto& lod : mesh.lods) {
    SkinnedLod g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(5, g.buffers);
    const auto upload = [&](int i, const std::vector<float>& v, int comps) {
      glBindBuffer(GL_ARRAY_BUFFER, g.buffers[i]);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * 4), v.data(), GL_STATIC_DRAW);
      glEnableVertexAttribArray(i);
      glVertexAttribPointer(i, comps, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    upload(0, lod.positions, 3);
    upload(1, lod.normals, 3);
    upload(2, std::vector<float>(lod.joints.begin(), lod.joints.end()), 4);
    upload(3, lod.weights, 4);
    std::vector<std::uint32_t> indices;
    for (const auto& p : lod.parts) {
      g.parts.push_back({indices.size(), p.indices.size()});
      g.materials.push_back(p.material);
      indices.insert(indices.end(), p.indices.begin(), p.indices.end());
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * 4), indices.data(), GL_STATIC_DRAW);
    // The CPU path: the same indices over positions and normals the CPU skins every frame.
    glGenVertexArrays(1, &g.cpu_vao);
    glBindVertexArray(g.cpu_vao);
    glGenBuffers(2, g.cpu_buffers);
    for (int i = 0; i < 2; ++i) {
      glBindBuffer(GL_ARRAY_BUFFER, g.cpu_buffers[i]);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lod.positions.size() * 4), nullptr, GL_DYNAMIC_DRAW);
      glEnableVertexAttribArray(i);
      glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[4]);
    g.vertices = static_cast<GLsizei>(lod.vertex_count());
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(const assets::BoutAsset& asset, float h) {
  if (asset.performers.empty()) return Error::usage("viewer: the bout asset has no performers");
  return create(std::array<const assets::Performer*, 2>{&asset.performers.front(), &asset.performers.front()}, h);
}

Result<std::unique_ptr<Renderer>> Renderer::create(std::array<const assets::Performer*, 2> corners, float h) {
  std::unique_ptr<Renderer> r(new Renderer);
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  for (const auto* c : corners)
    if (!c || !c->mesh || c->mesh->lods.empty()) return Error::usage("viewer: a corner has no performer with a mesh");
    else if (c->mesh->skin_joints.size() > 64)
      return Error::input("viewer", 0, 0, "performer '" + c->id + "': the skin has more than 64 joints (the shader's palette)");
  std::string log;
  m.skinned = link(kSkinnedVs, kFs, true, log);
  m.flat = link(kStaticVs, kFs, false, log);
  if (!m.skinned || !m.flat) return Error::io("viewer", "the shaders do not build: " + log);
  for (int i = 0; i < 2; ++i) {
    const auto& mesh = corners[i]->mesh;
    auto it = std::find_if(m.meshes.begin(), m.meshes.end(), [&](const SkinnedGpuMesh& g) { return g.mesh == mesh; });
    if (it == m.meshes.end()) {
      m.meshes.push_back({mesh, upload_lods(*mesh)});
      it = m.meshes.end() - 1;
    }
    m.corner_mesh[i] = static_cast<int>(it - m.meshes.begin());
  }
  // The ring (sim/ring_mesh.hpp, shared with replays) and a floor around it.
  Geometry canvas, apron, posts, ropes, floor, disc;
  const auto ring = sim::ring_mesh(h);
  canvas.data = ring[0].triangles, apron.data = ring[1].triangles, posts.data = ring[2].triangles, ropes.data = ring[3].triangles;
  floor.box({-30, -0.95f, -30}, {30, -0.9f, 30});
  disc.disc(32);
  m.canvas.upload(canvas), m.apron.upload(apron), m.posts.upload(posts), m.ropes.upload(ropes), m.floor.upload(floor), m.disc.upload(disc);
  glGenBuffers(1, &m.feedback);
  if (glGetError() != GL_NO_ERROR) return Error::io("viewer", "OpenGL reported an error while uploading the scene");
  return r;
}

Renderer::~Renderer() = default;

void Renderer::set_cpu_skinning(bool on) { impl_->cpu_skinning = on; }

int Renderer::lod_for_distance(float metres, int corner) const {
  const int last = static_cast<int>(impl_->meshes[impl_->corner_mesh[corner & 1]].lods.size()) - 1;
  return std::min(last, metres < 4.5f ? 0 : metres < 9 ? 1 : 2);
}

void Renderer::draw(const sim::Bout& bout, std::span<const assets::ActorLook, 2> looks, const Camera& camera, int width, int height) {
  Impl& m = *impl_;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const auto vp = camera.view_projection(aspect);
  glViewport(0, 0, width, height);
  glClearColor(0.09f, 0.10f, 0.13f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glUseProgram(m.flat);
  glUniformMatrix4fv(glGetUniformLocation(m.flat, "u_view_proj"), 1, GL_FALSE, vp.data());
  const GLint colour = glGetUniformLocation(m.flat, "u_colour"), offset = glGetUniformLocation(m.flat, "u_offset"),
              unlit = glGetUniformLocation(m.flat, "u_unlit");
  glUniform4f(offset, 0, 0, 0, 1);
  glUniform1i(unlit, 0);
  const auto draw_static = [&](const StaticMesh& s, float r, float g, float b) {
    glUniform4f(colour, r, g, b, 1);
    glBindVertexArray(s.vao);
    glDrawArrays(GL_TRIANGLES, 0, s.count);
  };
  draw_static(m.floor, 0.05f, 0.05f, 0.06f);
  draw_static(m.apron, 0.10f, 0.12f, 0.30f);
  draw_static(m.canvas, 0.55f, 0.58f, 0.62f);
  draw_static(m.posts, 0.75f, 0.75f, 0.78f);
  draw_static(m.ropes, 0.70f, 0.05f, 0.05f);
  // Contact shadows: a dark disc on the canvas under each boxer's root.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glUniform1i(unlit, 1);
  for (int i = 0; i < 2; ++i) {
    const Float3 p = bout.boxer(i).evaluated_position();
    glUniform4f(colour, 0, 0, 0, 0.45f);
    glUniform4f(offset, p.x, 0.003f, p.z, 0.42f);
    glBindVertexArray(m.disc.vao);
    glDrawArrays(GL_TRIANGLES, 0, m.disc.count);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  // The boxers: each his performer's mesh with his own palette and look; the level of detail by distance.
  glUseProgram(m.skinned);
  glUniformMatrix4fv(glGetUniformLocation(m.skinned, "u_view_proj"), 1, GL_FALSE, vp.data());
  const GLint scol = glGetUniformLocation(m.skinned, "u_colour"), spal = glGetUniformLocation(m.skinned, "u_palette");
  glUniform1i(glGetUniformLocation(m.skinned, "u_unlit"), 0);
  for (int i = 0; i < 2; ++i) {
    const auto& gm = m.meshes[m.corner_mesh[i]];
    const auto& mesh = *gm.mesh;
    m.palette.resize(mesh.skin_joints.size());
    const auto& actor = bout.boxer(i).actor();
    if (!skin::PaletteJob{actor.evaluated_model(), mesh.skin_joints, mesh.inverse_bind, m.palette}.run()) continue;
    const Float3 p = bout.boxer(i).evaluated_position();
    // The level of detail by apparent size: a zoomed-in camera's distance counts as a 45-degree lens's.
    const float zoom = std::tan(camera.fov_y_deg * 3.14159265f / 360) / std::tan(45 * 3.14159265f / 360);
    const int lod = lod_for_distance(length(p - camera.eye) * zoom, i);
    const auto& g = gm.lods[lod];
    if (m.cpu_skinning) {
      const auto& l = mesh.lods[lod];
      m.cpu_positions.resize(l.positions.size());
      m.cpu_normals.resize(l.normals.size());
      if (!skin::SkinningJob{m.palette, l.positions, l.normals, l.joints, l.weights, m.cpu_positions, m.cpu_normals}.run()) continue;
      glBindBuffer(GL_ARRAY_BUFFER, g.cpu_buffers[0]);
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.cpu_positions.size() * 4), m.cpu_positions.data());
      glBindBuffer(GL_ARRAY_BUFFER, g.cpu_buffers[1]);
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.cpu_normals.size() * 4), m.cpu_normals.data());
      glUseProgram(m.flat);
      glUniform4f(offset, 0, 0, 0, 1);
      glUniform1i(unlit, 0);
      glBindVertexArray(g.cpu_vao);
    } else {
      glUseProgram(m.skinned);
      glUniformMatrix4fv(spal, static_cast<GLsizei>(m.palette.size()), GL_FALSE, m.palette.front().m);
      glBindVertexArray(g.vao);
    }
    for (size_t k = 0; k < g.parts.size(); ++k) {
      const auto& c = looks[i].colours[std::min<size_t>(g.materials[k], looks[i].colours.size() - 1)];
      glUniform4f(m.cpu_skinning ? colour : scol, c[0], c[1], c[2], 1);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.parts[k].second), GL_UNSIGNED_INT,
                     reinterpret_cast<void*>(g.parts[k].first * 4));
    }
  }
  glBindVertexArray(0);
}

std::vector<float> Renderer::skin_on_gpu(const anim::Actor& actor, int lod, int corner) {
  Impl& m = *impl_;
  const auto& gm = m.meshes.at(m.corner_mesh.at(corner));
  const auto& g = gm.lods.at(lod);
  m.palette.resize(gm.mesh->skin_joints.size());
  if (!skin::PaletteJob{actor.evaluated_model(), gm.mesh->skin_joints, gm.mesh->inverse_bind, m.palette}.run()) return {};
  glUseProgram(m.skinned);
  glUniformMatrix4fv(glGetUniformLocation(m.skinned, "u_palette"), static_cast<GLsizei>(m.palette.size()), GL_FALSE, m.palette.front().m);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, m.feedback);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(g.vertices) * 12, nullptr, GL_STREAM_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, m.feedback);
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(g.vao);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, g.vertices);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> out(static_cast<size_t>(g.vertices) * 3);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(out.size() * 4), out.data());
  glBindVertexArray(0);
  return out;
}

}  // namespace ringside::viewer
