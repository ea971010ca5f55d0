<?xml version="1.0" encoding="UTF-8"?>
<repertoire version="1" manifest="duo_takes.xml">
  <description>The two-performer tests' repertoire: the mini boxer's clips (mini_repertoire.xml) and, for the
    second performer (cmu01, CMU subject 1's playground take), one window of 01_01.bvh labelled per
    action the bout needs but block, hit_reaction, fall and get_up (pack borrows those from the mini
    boxer by retargeting), and a mirrored guard. A fixture for the plumbing, not boxing.</description>
  <clip id="guard_01" take="mini" start="0.000" end="1.000" action="guard">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="jab_01" take="mini" start="1.000" end="1.500" action="jab">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <event type="impact" time="1.250" joint="LeftHand" target="head"/>
  </clip>
  <clip id="guard_02" take="mini" start="1.500" end="2.100" action="guard">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="cross_01" take="mini" start="2.100" end="2.700" action="cross">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <event type="impact" time="2.400" joint="RightHand" target="head"/>
  </clip>
  <clip id="block_01" take="mini" start="2.700" end="3.300" action="block">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="step_forward_01" take="mini" start="3.300" end="3.800" action="step_forward">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="step_back_01" take="mini" start="3.800" end="4.300" action="step_back">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="step_left_01" take="mini" start="4.300" end="4.800" action="step_left">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="step_right_01" take="mini" start="4.800" end="5.300" action="step_right">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="turn_left_small_01" take="mini" start="5.300" end="5.800" action="turn_left_small">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="turn_right_small_01" take="mini" start="5.800" end="6.300" action="turn_right_small">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="turn_left_large_01" take="mini" start="6.300" end="7.000" action="turn_left_large">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="turn_right_large_01" take="mini" start="7.000" end="7.700" action="turn_right_large">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="hit_reaction_01" take="mini" start="7.700" end="8.200" action="hit_reaction">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="fall_01" take="mini" start="8.200" end="9.200" action="fall">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="get_up_01" take="mini" start="9.200" end="10.200" action="get_up">
    <attribute name="skilled" weight="1" source="the project's synthetic boxer: one clip per action"/>
    <attribute name="energetic" weight="1" source="the project's synthetic boxer: one clip per action"/>
  </clip>
  <clip id="cmu_guard_01" take="cmu_01_01" start="1.000" end="1.800" action="guard">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_jab_01" take="cmu_01_01" start="2.000" end="2.800" action="jab">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
    <event type="impact" time="2.400" joint="LeftHand" target="head"/>
  </clip>
  <clip id="cmu_cross_01" take="cmu_01_01" start="3.000" end="3.800" action="cross">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
    <event type="impact" time="3.400" joint="RightHand" target="head"/>
  </clip>
  <clip id="cmu_step_forward_01" take="cmu_01_01" start="5.000" end="5.800" action="step_forward">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_step_back_01" take="cmu_01_01" start="6.000" end="6.800" action="step_back">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_step_left_01" take="cmu_01_01" start="7.000" end="7.800" action="step_left">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_step_right_01" take="cmu_01_01" start="8.000" end="8.800" action="step_right">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_turn_left_small_01" take="cmu_01_01" start="9.000" end="9.800" action="turn_left_small">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_turn_right_small_01" take="cmu_01_01" start="10.000" end="10.800" action="turn_right_small">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_turn_left_large_01" take="cmu_01_01" start="11.000" end="11.800" action="turn_left_large">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <clip id="cmu_turn_right_large_01" take="cmu_01_01" start="12.000" end="12.800" action="turn_right_large">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </clip>
  <derivedClip id="cmu_guard_02" from="cmu_guard_01" action="guard" method="mirror">
    <attribute name="skilled" weight="1" source="a test fixture: one clip per action"/>
    <attribute name="energetic" weight="1" source="a test fixture: one clip per action"/>
  </derivedClip>
</repertoire>
