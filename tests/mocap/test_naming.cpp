// Joint naming: sides and mirror partners.
#include <gtest/gtest.h>

#include "ringside/mocap/naming.hpp"

using namespace ringside::pipeline;

TEST(Naming, SidesAndMirrors) {
  std::string key;
  EXPECT_EQ(side_of("LeftWrist", key), 1);
  EXPECT_EQ(key, "Wrist");
  EXPECT_EQ(side_of("RThumb", key), -1);
  EXPECT_EQ(side_of("hand_l", key), 1);
  EXPECT_EQ(side_of("Hips", key), 0);
  EXPECT_EQ(side_of("LowerBack", key), 0);  // 'L' followed by a lower-case letter is not a side
  EXPECT_EQ(mirror_name("LeftToes_End"), "RightToes_End");
  EXPECT_EQ(mirror_name("RHipJoint"), "LHipJoint");
  EXPECT_EQ(mirror_name("arm.R"), "arm.L");
  EXPECT_EQ(mirror_name("Chest"), "Chest");
}
