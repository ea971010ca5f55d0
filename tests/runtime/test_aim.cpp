#include <gtest/gtest.h>
#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"
using namespace ringside; using namespace ringside::anim;
TEST(AimProbe, Print) {
  auto a = assets::load_bout(RINGSIDE_MINI_BOUT).value();
  const auto& s = *a.performers[0].animation;
  for (size_t i = 0; i < s.skeleton.size(); ++i) printf("%zu %s parent %d\n", i, s.skeleton.names[i].c_str(), s.skeleton.parents[i]);
  for (int p = 0; p < 7; ++p) printf("part %d node %d\n", p, s.body.nodes[p]);
  for (auto& v : s.body.volumes) printf("vol part %d node %d a %.3f %.3f %.3f b %.3f %.3f %.3f r %.3f\n", int(v.part), v.node, v.a.x, v.a.y, v.a.z, v.b.x, v.b.y, v.b.z, v.radius);
  for (auto& c : s.clips) { printf("clip %s dur %.3f", c.name.c_str(), c.duration); for (auto& e : c.events) if (e.type == EventType::Impact) printf(" impact t %.3f node %d target %d", e.time, e.node, int(e.target)); printf("\n"); }
}
