<?xml version="1.0" encoding="UTF-8"?>
<!-- A small repertoire over Boxing_Toes.bvh for the segment tests (not the default repertoire). -->
<repertoire version="1" manifest="../../../assets_raw/takes.xml">
  <clip id="guard_a" take="boxing_toes" start="3.0" end="4.5" action="guard">
    <attribute name="skilled" weight="0.5" source="judgement"/>
  </clip>
  <clip id="guard_b" take="boxing_toes" start="450f" end="600f" action="guard"/>
  <clip id="punch_a" take="boxing_toes" start="5.0" end="6.0" action="cross">
    <attribute name="powerful" weight="0.8" source="judgement"/>
    <event type="impact" time="5.45" joint="RightWrist" target="head"/>
  </clip>
  <clip id="turn_a" take="boxing_toes" start="16.0" end="17.6" action="turn_right_large"/>
  <clip id="fall_a" take="boxing_toes" start="22.8" end="24.4" action="fall"/>
  <derivedClip id="punch_a_mirror" from="punch_a" action="jab" method="mirror"/>
  <derivedClip id="punch_a_mirror_mirror" from="punch_a_mirror" action="cross" method="mirror"/>
  <derivedClip id="turn_a_warped" from="turn_a" action="turn_right_large" method="yawWarp" angle="-30"/>
  <derivedClip id="punch_a_slow" from="punch_a" action="cross" method="retime" factor="1.5"/>
</repertoire>
