#include "ringside/motion/features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ringside/motion/body.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

Result<BodyMap> find_body(const Take& take) {
  // One body-role finder for the whole pipeline (body.cpp): the features measure the same hands,
  // feet and head that the boxer's body, hit volumes and mirror map are built on.
  auto roles = find_body_roles(take);
  if (!roles) return roles.error();
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  BodyMap b;
  b.root = roles->spine.front();
  b.head_tip = roles->spine.back();
  for (int k = 0; k < 2; ++k) {
    b.fist[k] = roles->arms[k].chain.back();
    b.shoulder[k] = roles->arms[k].upper;
    b.foot[k] = roles->legs[k].chain.back();
    b.arm_length[k] = glm::length(world[b.fist[k]].translation - world[b.shoulder[k]].translation);
  }
  return b;
}

Features compute_features(const Take& take, const BodyMap& body, int animation) {
  Features f;
  const Animation& anim = take.animations.at(animation);
  const Track* dense = nullptr;
  for (const auto& t : anim.tracks)
    if (!dense || t.key_count() > dense->key_count()) dense = &t;
  if (!dense) return f;
  f.rate = take.frame_rate > 0 ? take.frame_rate : (dense->key_count() - 1) / std::max(1e-9, double(dense->times.back()));
  std::vector<LocalTransform> local, world, prev;
  const size_t n = dense->key_count();
  auto push = [&](std::vector<double>& v, double x) { v.push_back(x); };
  double unwrap = 0, last_raw = 0;
  for (size_t k = 0; k < n; ++k) {
    const double t = dense->times[k];
    sample_local_pose(take, anim, t, local);
    local_to_world(take, local, world);
    const auto& root = world[body.root];
    push(f.time, t);
    push(f.root_height, root.translation.y);
    // Heading: the hips' forward (+Z) projected on the floor.
    glm::dvec3 fwd = root.rotation * glm::dvec3(0, 0, 1);
    double raw = std::atan2(fwd.x, fwd.z) * 180 / 3.14159265358979323846;
    if (k > 0) {
      double d = raw - last_raw;
      while (d > 180) d -= 360;
      while (d < -180) d += 360;
      unwrap += d;
    } else {
      unwrap = raw;
    }
    last_raw = raw;
    push(f.heading, unwrap);
    // Key times are floats; at the source rate the true interval is 1/rate exactly.
    double dt = k > 0 ? t - dense->times[k - 1] : 1.0;
    if (k > 0 && std::abs(dt * f.rate - 1.0) < 1e-3) dt = 1.0 / f.rate;
    auto vel = [&](int i) {
      if (k == 0) return glm::dvec3(0.0);
      return ((world[i].translation - root.translation) - (prev[i].translation - prev[body.root].translation)) / dt;
    };
    glm::dvec3 rv = k > 0 ? (root.translation - prev[body.root].translation) / dt : glm::dvec3(0.0);
    push(f.root_speed, std::hypot(rv.x, rv.z));
    for (int s = 0; s < 2; ++s) {
      push(f.fist_speed[s], glm::length(vel(body.fist[s])));
      push(f.extension[s], glm::length(world[body.fist[s]].translation - world[body.shoulder[s]].translation) /
                               std::max(1e-6, body.arm_length[s]));
      push(f.fist_height[s], world[body.fist[s]].translation.y);
      push(f.foot_height[s], world[body.foot[s]].translation.y);
      glm::dvec3 fv = k > 0 ? (world[body.foot[s]].translation - prev[body.foot[s]].translation) / dt : glm::dvec3(0.0);
      push(f.foot_speed[s], glm::length(fv));
    }
    double sum = 0;
    for (size_t i = 0; i < world.size(); ++i) sum += glm::length(vel(static_cast<int>(i)));
    push(f.body_speed, world.empty() ? 0 : sum / world.size());
    prev = world;
  }
  return f;
}

Image plot_features(const Features& f, double from, double to, int pps) {
  struct Panel {
    const char* name;
    const std::vector<double>* a;
    const std::vector<double>* b;
    double lo, hi;
  };
  const Panel panels[] = {
      {"fist speed m/s", &f.fist_speed[0], &f.fist_speed[1], 0, 10},
      {"arm extension", &f.extension[0], &f.extension[1], 0.2, 1.05},
      {"fist height m", &f.fist_height[0], &f.fist_height[1], 0, 2},
      {"foot height m", &f.foot_height[0], &f.foot_height[1], 0, 0.4},
      {"root height m", &f.root_height, nullptr, 0, 1.2},
      {"root speed m/s", &f.root_speed, nullptr, 0, 3},
      {"heading deg", &f.heading, nullptr, 0, 0},
      {"body speed m/s", &f.body_speed, nullptr, 0, 3},
  };
  const int panel_h = 90, left = 110, width = left + static_cast<int>((to - from) * pps) + 10;
  const int n_panels = static_cast<int>(std::size(panels));
  Image img(width, n_panels * (panel_h + 8) + 24);
  const size_t i0 = static_cast<size_t>(std::max(0.0, std::floor(from * f.rate)));
  const size_t i1 = std::min(f.size(), static_cast<size_t>(std::ceil(to * f.rate)) + 1);
  for (int p = 0; p < n_panels; ++p) {
    const auto& pn = panels[p];
    const int top = 4 + p * (panel_h + 8);
    double lo = pn.lo, hi = pn.hi;
    if (lo == hi && i1 > i0) {  // auto range
      lo = *std::min_element(pn.a->begin() + i0, pn.a->begin() + i1);
      hi = *std::max_element(pn.a->begin() + i0, pn.a->begin() + i1);
      if (hi - lo < 1) hi = lo + 1;
    }
    img.fill_rect(left, top, width - 10, top + panel_h, {248, 248, 248});
    img.text(4, top + 2, pn.name, {0, 0, 0});
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", hi);
    img.text(4, top + 14, b, {90, 90, 90});
    std::snprintf(b, sizeof b, "%.3g", lo);
    img.text(4, top + panel_h - 10, b, {90, 90, 90});
    for (double t = std::ceil(from * 10) / 10; t <= to; t += 0.1) {
      const double x = left + (t - from) * pps;
      const bool whole = std::abs(t - std::round(t)) < 1e-6;
      img.line(x, top, x, top + panel_h - 1, 1, whole ? Rgb{190, 190, 190} : Rgb{230, 230, 230});
      if (whole && p == n_panels - 1) {
        std::snprintf(b, sizeof b, "%.0f", t);
        img.text(static_cast<int>(x) - 4, top + panel_h + 4, b, {0, 0, 0});
      }
    }
    auto y_of = [&](double v) { return top + panel_h - 1 - (std::clamp(v, lo, hi) - lo) / (hi - lo) * (panel_h - 2); };
    for (const auto* series : {pn.a, pn.b}) {
      if (!series) continue;
      const Rgb c = series == pn.b ? Rgb{200, 40, 40} : (pn.b ? Rgb{30, 90, 200} : Rgb{20, 20, 20});
      for (size_t i = i0 + 1; i < i1; ++i)
        img.line(left + (f.time[i - 1] - from) * pps, y_of((*series)[i - 1]), left + (f.time[i] - from) * pps,
                 y_of((*series)[i]), 1.3, c);
    }
  }
  return img;
}

}  // namespace ringside::pipeline
