<?xml version="1.0" encoding="UTF-8"?>
<repertoire version="1" manifest="../assets_raw/takes.xml">
  <description>The default repertoire of Ringside, cut from Boxing_Toes.bvh (docs/annotations.md). Drafted by
    `ringside segment --suggest`, then reviewed on stick-figure contact sheets (`ringside sheet`) and
    edited by hand: the moves just before the fall are block and hit_reaction, the standing after
    getting up is recover, and turn_left_large is derived by mirroring the captured large right turn.
    The boxer stands right side forward (southpaw): the lead (right) hand jabs, and punches go out
    about 60 degrees to the right of the hips' forward, the frame in which steps are named. The take
    holds one hook (relabelled by eye) and no uppercut or slip: those fall back (lint warns). Attribute weights
    are measured by `ringside segment --weigh` with the formulas of docs/annotations.md.</description>
  <clip id="step_back_01" take="boxing_toes" start="2.31" end="2.68" action="step_back">
    <attribute name="energetic" weight="0.393" source="peak root speed 0.47 m/s / 1.2"/>
    <attribute name="tired" weight="0.607" source="1 - energetic"/>
    <attribute name="defensive" weight="0.132" source="guard fraction 0.13"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.132" source="guard kept by the other hand(s): 0.13"/>
    <attribute name="amateur" weight="0.868" source="1 - skilled"/>
    <note>root travel 0.10 m (towards the punches -0.09, to their left -0.05)</note>
  </clip>
  <clip id="step_forward_01" take="boxing_toes" start="2.68" end="3.17" action="step_forward">
    <attribute name="energetic" weight="0.337" source="peak root speed 0.40 m/s / 1.2"/>
    <attribute name="tired" weight="0.663" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="2.86" joint="RightToes"/>
    <note>root travel 0.12 m (towards the punches +0.12, to their left -0.02)</note>
  </clip>
  <clip id="jab_01" take="boxing_toes" start="3.31" end="3.78" action="jab">
    <attribute name="energetic" weight="0.681" source="peak fist speed 5.45 m/s / 8"/>
    <attribute name="tired" weight="0.319" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.976" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.29" source="peak fist speed 5.45 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="3.50" joint="RightWrist" target="head"/>
    <note>impact by eye at 3.50 s on a 0.04 s contact sheet; suggest: right hand: extension 0.44 -&gt; 0.99, fist rise 0.31 m, hip turn 17 deg</note>
  </clip>
  <clip id="step_back_02" take="boxing_toes" start="3.74" end="4.23" action="step_back">
    <attribute name="energetic" weight="0.516" source="peak root speed 0.62 m/s / 1.2"/>
    <attribute name="tired" weight="0.484" source="1 - energetic"/>
    <attribute name="defensive" weight="0.96" source="guard fraction 0.96"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.96" source="guard kept by the other hand(s): 0.96"/>
    <attribute name="amateur" weight="0.04" source="1 - skilled"/>
    <note>root travel 0.18 m (towards the punches -0.15, to their left +0.10)</note>
  </clip>
  <clip id="step_left_01" take="boxing_toes" start="4.23" end="4.57" action="step_left">
    <attribute name="energetic" weight="0.413" source="peak root speed 0.50 m/s / 1.2"/>
    <attribute name="tired" weight="0.587" source="1 - energetic"/>
    <attribute name="defensive" weight="0.8" source="guard fraction 0.80"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.8" source="guard kept by the other hand(s): 0.80"/>
    <attribute name="amateur" weight="0.2" source="1 - skilled"/>
    <note>root travel 0.13 m (towards the punches +0.02, to their left +0.13)</note>
  </clip>
  <clip id="step_left_02" take="boxing_toes" start="4.57" end="4.97" action="step_left">
    <attribute name="energetic" weight="0.433" source="peak root speed 0.52 m/s / 1.2"/>
    <attribute name="tired" weight="0.567" source="1 - energetic"/>
    <attribute name="defensive" weight="0.902" source="guard fraction 0.90"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.902" source="guard kept by the other hand(s): 0.90"/>
    <attribute name="amateur" weight="0.098" source="1 - skilled"/>
    <note>root travel 0.16 m (towards the punches -0.05, to their left +0.15)</note>
  </clip>
  <clip id="jab_02" take="boxing_toes" start="5.00" end="5.68" action="jab">
    <attribute name="energetic" weight="0.779" source="peak fist speed 6.23 m/s / 8"/>
    <attribute name="tired" weight="0.221" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.992" source="arm extension 1.00: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.446" source="peak fist speed 6.23 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="5.19" joint="RightWrist" target="head"/>
    <event type="contact" time="5.40" joint="RightToes"/>
    <note>impact by eye at 5.19 s on a 0.04 s contact sheet; suggest: right hand: extension 0.37 -&gt; 0.98, fist rise 0.15 m, hip turn 11 deg</note>
  </clip>
  <clip id="cross_01" take="boxing_toes" start="5.55" end="6.41" action="cross">
    <attribute name="energetic" weight="0.92" source="peak fist speed 7.36 m/s / 8"/>
    <attribute name="tired" weight="0.08" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.956" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.673" source="peak fist speed 7.36 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="5.80" joint="LeftWrist" target="head"/>
    <note>impact by eye at 5.80 s on a 0.04 s contact sheet; suggest: left hand: extension 0.40 -&gt; 0.97, fist rise -0.06 m, hip turn 71 deg</note>
  </clip>
  <clip id="jab_03" take="boxing_toes" start="6.01" end="6.84" action="jab">
    <attribute name="energetic" weight="0.683" source="peak fist speed 5.47 m/s / 8"/>
    <attribute name="tired" weight="0.317" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.983" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.293" source="peak fist speed 5.47 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="6.44" joint="RightToes"/>
    <event type="impact" time="6.54" joint="RightWrist" target="head"/>
    <note>impact by eye at 6.54 s on a 0.04 s contact sheet; suggest: right hand: extension 0.33 -&gt; 0.99, fist rise 0.21 m, hip turn 91 deg</note>
  </clip>
  <clip id="turn_left_small_01" take="boxing_toes" start="6.95" end="7.31" action="turn_left_small">
    <attribute name="energetic" weight="0.26" source="peak root speed 0.31 m/s / 1.2"/>
    <attribute name="tired" weight="0.74" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change +54 deg</note>
  </clip>
  <clip id="turn_right_small_01" take="boxing_toes" start="7.53" end="8.08" action="turn_right_small">
    <attribute name="energetic" weight="0.796" source="peak root speed 0.95 m/s / 1.2"/>
    <attribute name="tired" weight="0.204" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="7.88" joint="RightToes"/>
    <note>heading change -32 deg</note>
  </clip>
  <clip id="step_back_03" take="boxing_toes" start="8.15" end="8.67" action="step_back">
    <attribute name="energetic" weight="0.509" source="peak root speed 0.61 m/s / 1.2"/>
    <attribute name="tired" weight="0.491" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.22 m (towards the punches -0.21, to their left +0.08)</note>
  </clip>
  <clip id="hook_01" take="boxing_toes" start="8.65" end="9.57" action="hook">
    <attribute name="energetic" weight="0.905" source="peak fist speed 7.24 m/s / 8"/>
    <attribute name="tired" weight="0.095" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.954" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.648" source="peak fist speed 7.24 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="9.00" joint="RightWrist" target="head"/>
    <note>relabelled hook by eye: the lead arm stays bent (extension 0.83) and sweeps round in the top view; impact by eye at 9.00 s on a 0.04 s contact sheet; suggest: right hand: extension 0.36 -&gt; 0.83, fist rise -0.12 m, hip turn 13 deg</note>
  </clip>
  <clip id="jab_05" take="boxing_toes" start="9.51" end="10.29" action="jab">
    <attribute name="energetic" weight="0.658" source="peak fist speed 5.27 m/s / 8"/>
    <attribute name="tired" weight="0.342" source="1 - energetic"/>
    <attribute name="defensive" weight="0.975" source="guard fraction 0.97"/>
    <attribute name="offensive" weight="0.978" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.253" source="peak fist speed 5.27 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.975" source="guard kept by the other hand(s): 0.97"/>
    <attribute name="amateur" weight="0.025" source="1 - skilled"/>
    <event type="contact" time="9.86" joint="RightToes"/>
    <event type="impact" time="10.00" joint="RightWrist" target="head"/>
    <note>impact by eye at 10.00 s on a 0.04 s contact sheet; suggest: right hand: extension 0.34 -&gt; 0.99, fist rise 0.36 m, hip turn 81 deg</note>
  </clip>
  <clip id="step_back_04" take="boxing_toes" start="10.26" end="10.82" action="step_back">
    <attribute name="energetic" weight="0.322" source="peak root speed 0.39 m/s / 1.2"/>
    <attribute name="tired" weight="0.678" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.15 m (towards the punches -0.15, to their left -0.03)</note>
  </clip>
  <clip id="step_right_01" take="boxing_toes" start="10.82" end="11.34" action="step_right">
    <attribute name="energetic" weight="0.268" source="peak root speed 0.32 m/s / 1.2"/>
    <attribute name="tired" weight="0.732" source="1 - energetic"/>
    <attribute name="defensive" weight="0.245" source="guard fraction 0.25"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.245" source="guard kept by the other hand(s): 0.25"/>
    <attribute name="amateur" weight="0.755" source="1 - skilled"/>
    <note>root travel 0.10 m (towards the punches +0.01, to their left -0.10)</note>
  </clip>
  <clip id="jab_06" take="boxing_toes" start="11.61" end="12.40" action="jab">
    <attribute name="energetic" weight="0.692" source="peak fist speed 5.54 m/s / 8"/>
    <attribute name="tired" weight="0.308" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.674" source="arm extension 0.87: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.308" source="peak fist speed 5.54 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="11.96" joint="RightWrist" target="body"/>
    <note>impact by eye at 11.96 s on a 0.04 s contact sheet; suggest: right hand: extension 0.39 -&gt; 0.84, fist rise -0.48 m, hip turn 10 deg</note>
  </clip>
  <clip id="jab_07" take="boxing_toes" start="12.34" end="12.82" action="jab">
    <attribute name="energetic" weight="0.712" source="peak fist speed 5.69 m/s / 8"/>
    <attribute name="tired" weight="0.288" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.974" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.339" source="peak fist speed 5.69 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="12.54" joint="RightWrist" target="head"/>
    <note>impact by eye at 12.54 s on a 0.04 s contact sheet; suggest: right hand: extension 0.48 -&gt; 0.99, fist rise 0.34 m, hip turn 1 deg</note>
  </clip>
  <clip id="guard_01" take="boxing_toes" start="12.82" end="14.03" action="guard">
    <attribute name="energetic" weight="0.776" source="peak body speed 0.78 m/s / 1.0"/>
    <attribute name="tired" weight="0.224" source="1 - energetic"/>
    <attribute name="defensive" weight="0.213" source="guard fraction 0.21"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.213" source="guard kept by the other hand(s): 0.21"/>
    <attribute name="amateur" weight="0.787" source="1 - skilled"/>
    <note>mean body speed 0.39 m/s</note>
  </clip>
  <clip id="jab_08" take="boxing_toes" start="14.03" end="14.46" action="jab">
    <attribute name="energetic" weight="0.578" source="peak fist speed 4.63 m/s / 8"/>
    <attribute name="tired" weight="0.422" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.985" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.125" source="peak fist speed 4.63 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="14.24" joint="RightWrist" target="head"/>
    <note>impact by eye at 14.24 s on a 0.04 s contact sheet; suggest: right hand: extension 0.50 -&gt; 0.99, fist rise 0.36 m, hip turn 14 deg</note>
  </clip>
  <clip id="turn_right_small_02" take="boxing_toes" start="14.41" end="14.86" action="turn_right_small">
    <attribute name="energetic" weight="0.346" source="peak root speed 0.42 m/s / 1.2"/>
    <attribute name="tired" weight="0.654" source="1 - energetic"/>
    <attribute name="defensive" weight="0.087" source="guard fraction 0.09"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.087" source="guard kept by the other hand(s): 0.09"/>
    <attribute name="amateur" weight="0.913" source="1 - skilled"/>
    <note>heading change -31 deg</note>
  </clip>
  <clip id="step_back_05" take="boxing_toes" start="14.87" end="15.18" action="step_back">
    <attribute name="energetic" weight="0.304" source="peak root speed 0.37 m/s / 1.2"/>
    <attribute name="tired" weight="0.696" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root travel 0.08 m (towards the punches -0.08, to their left -0.03)</note>
  </clip>
  <clip id="step_forward_02" take="boxing_toes" start="15.33" end="15.79" action="step_forward">
    <attribute name="energetic" weight="0.284" source="peak root speed 0.34 m/s / 1.2"/>
    <attribute name="tired" weight="0.716" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root travel 0.12 m (towards the punches +0.12, to their left -0.03)</note>
  </clip>
  <clip id="turn_left_small_02" take="boxing_toes" start="15.87" end="16.47" action="turn_left_small">
    <attribute name="energetic" weight="0.416" source="peak root speed 0.50 m/s / 1.2"/>
    <attribute name="tired" weight="0.584" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>heading change +52 deg</note>
  </clip>
  <clip id="turn_right_large_01" take="boxing_toes" start="16.92" end="17.82" action="turn_right_large">
    <attribute name="energetic" weight="0.642" source="peak root speed 0.77 m/s / 1.2"/>
    <attribute name="tired" weight="0.358" source="1 - energetic"/>
    <attribute name="defensive" weight="0.099" source="guard fraction 0.10"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.099" source="guard kept by the other hand(s): 0.10"/>
    <attribute name="amateur" weight="0.901" source="1 - skilled"/>
    <note>heading change -92 deg</note>
  </clip>
  <clip id="turn_right_small_03" take="boxing_toes" start="18.19" end="18.63" action="turn_right_small">
    <attribute name="energetic" weight="0.59" source="peak root speed 0.71 m/s / 1.2"/>
    <attribute name="tired" weight="0.41" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>heading change -27 deg</note>
  </clip>
  <clip id="turn_left_small_03" take="boxing_toes" start="18.63" end="19.42" action="turn_left_small">
    <attribute name="energetic" weight="0.626" source="peak root speed 0.75 m/s / 1.2"/>
    <attribute name="tired" weight="0.374" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>heading change +50 deg</note>
  </clip>
  <clip id="turn_left_small_04" take="boxing_toes" start="19.57" end="20.03" action="turn_left_small">
    <attribute name="energetic" weight="1" source="peak root speed 1.38 m/s / 1.2"/>
    <attribute name="tired" weight="0" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>heading change +38 deg</note>
  </clip>
  <clip id="step_left_03" take="boxing_toes" start="20.31" end="21.22" action="step_left">
    <attribute name="energetic" weight="0.993" source="peak root speed 1.19 m/s / 1.2"/>
    <attribute name="tired" weight="0.007" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root travel 0.41 m (towards the punches -0.13, to their left +0.39)</note>
  </clip>
  <clip id="step_forward_03" take="boxing_toes" start="21.44" end="21.91" action="step_forward">
    <attribute name="energetic" weight="0.563" source="peak root speed 0.68 m/s / 1.2"/>
    <attribute name="tired" weight="0.437" source="1 - energetic"/>
    <attribute name="defensive" weight="0.146" source="guard fraction 0.15"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.146" source="guard kept by the other hand(s): 0.15"/>
    <attribute name="amateur" weight="0.854" source="1 - skilled"/>
    <event type="contact" time="21.76" joint="RightToes"/>
    <note>root travel 0.18 m (towards the punches +0.18, to their left +0.01)</note>
  </clip>
  <clip id="block_01" take="boxing_toes" start="21.91" end="22.35" action="block">
    <attribute name="energetic" weight="0.856" source="peak body speed 0.86 m/s / 1.0"/>
    <attribute name="tired" weight="0.144" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>hand-annotated: both gloves held at the face, elbows in, while turning (contact sheet 21.6-22.4 s)</note>
  </clip>
  <clip id="hit_reaction_01" take="boxing_toes" start="22.35" end="22.93" action="hit_reaction">
    <attribute name="energetic" weight="0.826" source="peak body speed 0.83 m/s / 1.0"/>
    <attribute name="tired" weight="0.174" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>hand-annotated: the head and torso snap back and the guard opens just before the fall (contact sheet 22.3-23.0 s)</note>
  </clip>
  <clip id="fall_01" take="boxing_toes" start="22.93" end="24.13" action="fall">
    <attribute name="energetic" weight="1" source="peak body speed 1.62 m/s / 1.0"/>
    <attribute name="tired" weight="0" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root height 0.80 m -&gt; 0.12 m</note>
  </clip>
  <clip id="get_up_01" take="boxing_toes" start="27.81" end="29.57" action="get_up">
    <attribute name="energetic" weight="1" source="peak body speed 1.05 m/s / 1.0"/>
    <attribute name="tired" weight="0" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <event type="contact" time="28.07" joint="LeftToes"/>
    <note>root height 0.13 m -&gt; 0.80 m</note>
  </clip>
  <clip id="recover_01" take="boxing_toes" start="29.57" end="30.68" action="recover">
    <attribute name="energetic" weight="0.668" source="peak body speed 0.67 m/s / 1.0"/>
    <attribute name="tired" weight="0.332" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>hand-annotated: standing after getting up, gloves low and rising slowly (fist height 0.6 to 1.0 m)</note>
  </clip>
  <derivedClip id="turn_left_large_01" from="turn_right_large_01" action="turn_left_large" method="mirror">
    <note>the take has no large left turn: the captured large right turn, mirrored</note>
  </derivedClip>
</repertoire>
