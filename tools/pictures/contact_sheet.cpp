#include "ringside/pictures/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringside/mocap/naming.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

constexpr Rgb kLeft{30, 90, 200}, kRight{200, 40, 40}, kCentre{30, 30, 30}, kGrid{215, 215, 215}, kFloor{150, 150, 150},
    kLabel{60, 60, 60}, kTitle{0, 0, 0};

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", t);
  return b;
}

}  // namespace

std::vector<SheetRow> rows_over_time(double from, double to, double step, int columns, int animation) {
  std::vector<SheetRow> rows;
  const int n = std::max(1, static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1);
  for (int i = 0; i < n; i += columns) {
    SheetRow r;
    r.animation = animation;
    for (int k = i; k < std::min(n, i + columns); ++k) r.times.push_back(from + k * step);
    r.title = seconds(r.times.front()) + " - " + seconds(r.times.back()) + " s";
    rows.push_back(std::move(r));
  }
  return rows;
}

Image render_contact_sheet(const Take& take, const std::vector<SheetRow>& rows, const SheetOptions& opt) {
  const int h = opt.cell_height, view = h, cell_w = 3 * view + 6, title_h = 14;
  size_t columns = 1;
  for (const auto& r : rows) columns = std::max(columns, r.times.size());
  const int width = static_cast<int>(columns) * cell_w + 8;
  const int height = static_cast<int>(rows.size()) * (h + title_h + 16) + 8;
  Image img(width, height);
  std::vector<Rgb> colour(take.nodes.size(), kCentre);
  for (size_t i = 0; i < take.nodes.size(); ++i) {
    int s = side_of(take.nodes[i].name);
    colour[i] = s > 0 ? kLeft : s < 0 ? kRight : kCentre;
  }
  const double scale = h / 2.3;  // pixels per metre
  std::vector<LocalTransform> local, world;
  int y0 = 4;
  for (const auto& row : rows) {
    img.text(6, y0 + 2, row.title, kTitle, 1);
    const int top = y0 + title_h;
    if (row.animation < 0 || row.animation >= static_cast<int>(take.animations.size())) continue;
    const auto& anim = take.animations[row.animation];
    for (size_t c = 0; c < row.times.size(); ++c) {
      const double t = row.times[c];
      const int x0 = 4 + static_cast<int>(c) * cell_w;
      sample_local_pose(take, anim, t, local);
      local_to_world(take, local, world);
      const glm::dvec3 root = world.empty() ? glm::dvec3(0.0) : world[0].translation;
      // Three views: front (screen right = +X), side (screen right = +Z, the facing), top (up = +Z).
      for (int v = 0; v < 3; ++v) {
        const int vx = x0 + v * (view + 2), cx = vx + view / 2;
        img.fill_rect(vx, top, vx + view, top + h, {248, 248, 248});
        auto project = [&](const glm::dvec3& p, double& sx, double& sy) {
          if (v == 0) { sx = cx + (p.x - root.x) * scale; sy = top + h - 6 - p.y * scale; }
          else if (v == 1) { sx = cx + (p.z - root.z) * scale; sy = top + h - 6 - p.y * scale; }
          else { sx = cx + (p.x - root.x) * scale; sy = top + h / 2.0 - (p.z - root.z) * scale; }
        };
        // World grid every 0.5 m, so that travel shows as the grid moving under the figure.
        for (int g = -6; g <= 6; ++g) {
          double gx = std::floor(root.x * 2) / 2 + g * 0.5, gz = std::floor(root.z * 2) / 2 + g * 0.5;
          double sx, sy;
          if (v == 2) {
            project({gx, 0, root.z}, sx, sy);
            if (sx >= vx && sx < vx + view) img.line(sx, top, sx, top + h - 1, 1, kGrid);
            project({root.x, 0, gz}, sx, sy);
            if (sy >= top && sy < top + h) img.line(vx, sy, vx + view - 1, sy, 1, kGrid);
          } else {
            project(v == 0 ? glm::dvec3(gx, 0, 0) : glm::dvec3(0, 0, gz), sx, sy);
            if (sx >= vx && sx < vx + view) img.line(sx, sy - 3, sx, sy, 1, kFloor);
          }
        }
        if (v < 2) img.line(vx, top + h - 6, vx + view - 1, top + h - 6, 1, kFloor);
        for (size_t i = 1; i < take.nodes.size(); ++i) {
          const int p = take.nodes[i].parent;
          if (p < 0) continue;
          double ax, ay, bx, by;
          project(world[p].translation, ax, ay);
          project(world[i].translation, bx, by);
          auto clip = [&](double& x, double& y) {
            x = std::clamp(x, double(vx), double(vx + view - 1));
            y = std::clamp(y, double(top), double(top + h - 1));
          };
          clip(ax, ay);
          clip(bx, by);
          img.line(ax, ay, bx, by, 2.2, colour[i]);
        }
      }
      img.text(x0 + 2, top + h + 2, seconds(t) + " s", kLabel, 1);
    }
    y0 += h + title_h + 16;
  }
  return img;
}

}  // namespace ringside::pipeline
