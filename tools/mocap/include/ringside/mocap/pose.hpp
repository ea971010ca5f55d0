// Sampling tracks the way glTF LINEAR playback does (lerp for translation, shortest-arc slerp for
// rotation) and forward kinematics over a Take's hierarchy, in double precision. Offline code: the
// runtime has its own allocation-free sampler.
#pragma once

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct LocalTransform {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // glm order: w, x, y, z
};

// Samples one track at time t (clamped to its first/last key), LINEAR or CUBICSPLINE as it says.
glm::dvec3 sample_translation(const Track& track, double t);
glm::dquat sample_rotation(const Track& track, double t);
// The cubic Hermite basis at u in [0, 1]: weights of the start value, start tangent, end value and
// end tangent (tangents already scaled by the key interval), as glTF's CUBICSPLINE uses them.
void hermite_basis(double u, double h[4]);
// Slerp from a to b (either need not be unit: quantized keys) the short way round, normalized.
glm::dquat slerp_shortest(const glm::dquat& a, glm::dquat b, double u);

// Local transforms of every node at time t: rest transforms overridden by the animation's tracks.
void sample_local_pose(const Take& take, const Animation& anim, double t, std::vector<LocalTransform>& out);
// The rest (bind) pose.
void rest_local_pose(const Take& take, std::vector<LocalTransform>& out);

// World-space positions and rotations from local transforms (parents precede children).
void local_to_world(const Take& take, const std::vector<LocalTransform>& local,
                    std::vector<LocalTransform>& world);

// Extent of the rest pose along +Y (joints and end sites), in metres.
double rest_height(const Take& take);

glm::dquat to_dquat(const Quat& q);
Quat to_quat(const glm::dquat& q);

}  // namespace ringside::pipeline
