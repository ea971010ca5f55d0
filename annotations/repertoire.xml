<?xml version="1.0" encoding="UTF-8"?>
<repertoire version="1" manifest="../assets_raw/takes.xml">
  <description>The default repertoire of Ringside: two performers (docs/annotations.md). Clips without a
    cmu_ prefix are cut from Boxing_Toes.bvh: drafted by `ringside segment --suggest`, then reviewed on
    stick-figure contact sheets (`ringside sheet`) and edited by hand: the moves just before the fall are
    block and hit_reaction, the standing after getting up is recover, and turn_left_large is derived by
    mirroring the captured large right turn. That boxer stands right side forward (southpaw): the lead
    (right) hand jabs, and punches go out about 60 degrees to the right of the hips' forward, the frame in
    which steps are named; the take holds one hook (relabelled by eye) and no uppercut or slip. The cmu_
    clips are cut from CMU subject 13's shadow boxing (trials 17 and 18, ASF/AMC), an orthodox performer
    (left foot forward: the left hand leads), drafted by suggest on the takes cleaned as pack cleans them
    and reviewed the same way: rear straights (cross), lead jabs and hooks, rear uppercuts (the hand drops,
    then rises: the impact is at the top), guard, steps and turns. Every punch says its hand (lead or
    rear). There is no slip in either take. Attribute weights are measured by `ringside segment --weigh`
    (once per take) with the formulas of docs/annotations.md.</description>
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
  <clip id="jab_01" take="boxing_toes" start="3.31" end="3.78" action="jab" hand="lead">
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
  <clip id="jab_02" take="boxing_toes" start="5.00" end="5.68" action="jab" hand="lead">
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
  <clip id="cross_01" take="boxing_toes" start="5.55" end="6.41" action="cross" hand="rear">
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
  <clip id="jab_03" take="boxing_toes" start="6.01" end="6.84" action="jab" hand="lead">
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
  <clip id="hook_01" take="boxing_toes" start="8.65" end="9.57" action="hook" hand="lead">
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
  <clip id="jab_05" take="boxing_toes" start="9.51" end="10.29" action="jab" hand="lead">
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
  <clip id="jab_06" take="boxing_toes" start="11.61" end="12.40" action="jab" hand="lead">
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
  <clip id="jab_07" take="boxing_toes" start="12.34" end="12.82" action="jab" hand="lead">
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
  <clip id="jab_08" take="boxing_toes" start="14.03" end="14.46" action="jab" hand="lead">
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
  <clip id="cmu_step_right_01" take="cmu_13_17" start="0.27" end="0.73" action="step_right">
    <attribute name="energetic" weight="0.431" source="peak root speed 0.52 m/s / 1.2"/>
    <attribute name="tired" weight="0.569" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.15 m (towards the punches -0.07, to their left -0.13)</note>
  </clip>
  <clip id="cmu_step_left_01" take="cmu_13_17" start="0.73" end="1.18" action="step_left">
    <attribute name="energetic" weight="0.707" source="peak root speed 0.85 m/s / 1.2"/>
    <attribute name="tired" weight="0.293" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.24 m (towards the punches -0.01, to their left +0.24)</note>
  </clip>
  <clip id="cmu_step_right_02" take="cmu_13_17" start="1.18" end="1.54" action="step_right">
    <attribute name="energetic" weight="0.441" source="peak root speed 0.53 m/s / 1.2"/>
    <attribute name="tired" weight="0.559" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.12 m (towards the punches -0.08, to their left -0.09)</note>
  </clip>
  <clip id="cmu_step_forward_01" take="cmu_13_17" start="1.54" end="1.91" action="step_forward">
    <attribute name="energetic" weight="0.666" source="peak root speed 0.80 m/s / 1.2"/>
    <attribute name="tired" weight="0.334" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="1.83" joint="ltoes"/>
    <note>root travel 0.17 m (towards the punches +0.16, to their left +0.07)</note>
  </clip>
  <clip id="cmu_cross_01" take="cmu_13_17" start="1.82" end="2.52" action="cross" hand="rear">
    <attribute name="energetic" weight="0.941" source="peak fist speed 7.53 m/s / 8"/>
    <attribute name="tired" weight="0.059" source="1 - energetic"/>
    <attribute name="defensive" weight="0.859" source="guard fraction 0.86"/>
    <attribute name="offensive" weight="0.975" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.705" source="peak fist speed 7.53 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.859" source="guard kept by the other hand(s): 0.86"/>
    <attribute name="amateur" weight="0.141" source="1 - skilled"/>
    <event type="impact" time="1.98" joint="rfingers" target="head"/>
    <event type="contact" time="2.23" joint="rtoes"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.32 -&gt; 0.99, fist rise 0.17 m, hip turn 34 deg</note>
  </clip>
  <clip id="cmu_jab_01" take="cmu_13_17" start="2.70" end="3.65" action="jab" hand="lead">
    <attribute name="energetic" weight="0.771" source="peak fist speed 6.16 m/s / 8"/>
    <attribute name="tired" weight="0.229" source="1 - energetic"/>
    <attribute name="defensive" weight="0.47" source="guard fraction 0.47"/>
    <attribute name="offensive" weight="0.916" source="arm extension 0.97: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.433" source="peak fist speed 6.16 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.47" source="guard kept by the other hand(s): 0.47"/>
    <attribute name="amateur" weight="0.53" source="1 - skilled"/>
    <event type="impact" time="3.03" joint="lfingers" target="body"/>
    <event type="contact" time="3.29" joint="rtoes"/>
    <event type="contact" time="3.62" joint="rtoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.28 -&gt; 0.90, fist rise -0.22 m, hip turn 6 deg</note>
  </clip>
  <clip id="cmu_step_forward_02" take="cmu_13_17" start="3.68" end="4.14" action="step_forward">
    <attribute name="energetic" weight="0.717" source="peak root speed 0.86 m/s / 1.2"/>
    <attribute name="tired" weight="0.283" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="4.06" joint="ltoes"/>
    <note>root travel 0.20 m (towards the punches +0.19, to their left -0.06)</note>
  </clip>
  <clip id="cmu_step_back_01" take="cmu_13_17" start="4.14" end="4.51" action="step_back">
    <attribute name="energetic" weight="0.663" source="peak root speed 0.80 m/s / 1.2"/>
    <attribute name="tired" weight="0.337" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.15 m (towards the punches -0.15, to their left +0.01)</note>
  </clip>
  <clip id="cmu_step_forward_03" take="cmu_13_17" start="4.51" end="4.77" action="step_forward">
    <attribute name="energetic" weight="0.53" source="peak root speed 0.64 m/s / 1.2"/>
    <attribute name="tired" weight="0.47" source="1 - energetic"/>
    <attribute name="defensive" weight="0.188" source="guard fraction 0.19"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.188" source="guard kept by the other hand(s): 0.19"/>
    <attribute name="amateur" weight="0.813" source="1 - skilled"/>
    <event type="contact" time="4.68" joint="ltoes"/>
    <note>root travel 0.11 m (towards the punches +0.08, to their left +0.08)</note>
  </clip>
  <clip id="cmu_cross_02" take="cmu_13_17" start="4.98" end="5.82" action="cross" hand="rear">
    <attribute name="energetic" weight="0.705" source="peak fist speed 5.64 m/s / 8"/>
    <attribute name="tired" weight="0.295" source="1 - energetic"/>
    <attribute name="defensive" weight="0.812" source="guard fraction 0.81"/>
    <attribute name="offensive" weight="0.943" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.328" source="peak fist speed 5.64 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.812" source="guard kept by the other hand(s): 0.81"/>
    <attribute name="amateur" weight="0.188" source="1 - skilled"/>
    <event type="impact" time="5.19" joint="rfingers" target="head"/>
    <event type="contact" time="5.81" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.34 -&gt; 0.97, fist rise 0.15 m, hip turn 30 deg</note>
  </clip>
  <clip id="cmu_turn_right_large_01" take="cmu_13_17" start="6.05" end="6.43" action="turn_right_large">
    <attribute name="energetic" weight="0.677" source="peak root speed 0.81 m/s / 1.2"/>
    <attribute name="tired" weight="0.323" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change -77 deg</note>
  </clip>
  <clip id="cmu_cross_03" take="cmu_13_17" start="8.73" end="9.50" action="cross" hand="rear">
    <attribute name="energetic" weight="0.844" source="peak fist speed 6.75 m/s / 8"/>
    <attribute name="tired" weight="0.156" source="1 - energetic"/>
    <attribute name="defensive" weight="0.763" source="guard fraction 0.76"/>
    <attribute name="offensive" weight="0.958" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.55" source="peak fist speed 6.75 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.763" source="guard kept by the other hand(s): 0.76"/>
    <attribute name="amateur" weight="0.237" source="1 - skilled"/>
    <event type="impact" time="8.93" joint="rfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.41 -&gt; 0.98, fist rise 0.16 m, hip turn 42 deg</note>
  </clip>
  <clip id="cmu_jab_02" take="cmu_13_17" start="9.89" end="10.64" action="jab" hand="lead">
    <attribute name="energetic" weight="0.585" source="peak fist speed 4.68 m/s / 8"/>
    <attribute name="tired" weight="0.415" source="1 - energetic"/>
    <attribute name="defensive" weight="0.527" source="guard fraction 0.53"/>
    <attribute name="offensive" weight="0.755" source="arm extension 0.90: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.136" source="peak fist speed 4.68 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.527" source="guard kept by the other hand(s): 0.53"/>
    <attribute name="amateur" weight="0.473" source="1 - skilled"/>
    <event type="impact" time="10.08" joint="lfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.30 -&gt; 0.89, fist rise 0.10 m, hip turn 19 deg</note>
  </clip>
  <clip id="cmu_uppercut_01" take="cmu_13_17" start="10.77" end="11.33" action="uppercut" hand="rear">
    <attribute name="energetic" weight="1" source="peak fist speed 9.18 m/s / 8"/>
    <attribute name="tired" weight="0" source="1 - energetic"/>
    <attribute name="defensive" weight="0.913" source="guard fraction 0.91"/>
    <attribute name="offensive" weight="0.612" source="arm extension 0.84: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="1" source="peak fist speed 9.18 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.913" source="guard kept by the other hand(s): 0.91"/>
    <attribute name="amateur" weight="0.087" source="1 - skilled"/>
    <event type="impact" time="11.08" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 10.82 s and rises to the top of the uppercut at 11.08 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_cross_04" take="cmu_13_17" start="14.08" end="15.14" action="cross" hand="rear">
    <attribute name="energetic" weight="0.842" source="peak fist speed 6.74 m/s / 8"/>
    <attribute name="tired" weight="0.158" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.889" source="arm extension 0.96: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.548" source="peak fist speed 6.74 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="14.39" joint="rtoes"/>
    <event type="contact" time="14.40" joint="ltoes"/>
    <event type="impact" time="14.61" joint="rfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.36 -&gt; 0.95, fist rise 0.17 m, hip turn 73 deg</note>
  </clip>
  <clip id="cmu_turn_right_small_01" take="cmu_13_17" start="15.73" end="16.09" action="turn_right_small">
    <attribute name="energetic" weight="0.881" source="peak root speed 1.06 m/s / 1.2"/>
    <attribute name="tired" weight="0.119" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="15.96" joint="ltoes"/>
    <note>heading change -46 deg</note>
  </clip>
  <clip id="cmu_step_forward_04" take="cmu_13_17" start="16.33" end="16.59" action="step_forward">
    <attribute name="energetic" weight="0.702" source="peak root speed 0.84 m/s / 1.2"/>
    <attribute name="tired" weight="0.298" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.17 m (towards the punches +0.12, to their left +0.12)</note>
  </clip>
  <clip id="cmu_step_left_02" take="cmu_13_17" start="16.59" end="16.86" action="step_left">
    <attribute name="energetic" weight="0.757" source="peak root speed 0.91 m/s / 1.2"/>
    <attribute name="tired" weight="0.243" source="1 - energetic"/>
    <attribute name="defensive" weight="0.97" source="guard fraction 0.97"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.97" source="guard kept by the other hand(s): 0.97"/>
    <attribute name="amateur" weight="0.03" source="1 - skilled"/>
    <note>root travel 0.20 m (towards the punches +0.08, to their left +0.18)</note>
  </clip>
  <clip id="cmu_hook_01" take="cmu_13_17" start="16.78" end="17.77" action="hook" hand="lead">
    <attribute name="energetic" weight="0.982" source="peak fist speed 7.86 m/s / 8"/>
    <attribute name="tired" weight="0.018" source="1 - energetic"/>
    <attribute name="defensive" weight="0.378" source="guard fraction 0.38"/>
    <attribute name="offensive" weight="0.841" source="arm extension 0.94: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.772" source="peak fist speed 7.86 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.378" source="guard kept by the other hand(s): 0.38"/>
    <attribute name="amateur" weight="0.622" source="1 - skilled"/>
    <event type="contact" time="17.13" joint="rtoes"/>
    <event type="impact" time="17.14" joint="lfingers" target="head"/>
    <event type="contact" time="17.30" joint="ltoes"/>
    <event type="contact" time="17.39" joint="rtoes"/>
    <note>suggest said jab; a hook on the contact sheet (bent lead arm sweeping round); suggest: left hand: extension 0.28 -&gt; 0.80, fist rise -0.27 m, hip turn 17 deg</note>
  </clip>
  <clip id="cmu_step_left_03" take="cmu_13_17" start="17.98" end="18.48" action="step_left">
    <attribute name="energetic" weight="0.776" source="peak root speed 0.93 m/s / 1.2"/>
    <attribute name="tired" weight="0.224" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <event type="contact" time="18.22" joint="rtoes"/>
    <note>root travel 0.21 m (towards the punches +0.15, to their left +0.16)</note>
  </clip>
  <clip id="cmu_turn_left_large_01" take="cmu_13_17" start="19.68" end="20.06" action="turn_left_large">
    <attribute name="energetic" weight="0.714" source="peak root speed 0.86 m/s / 1.2"/>
    <attribute name="tired" weight="0.286" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <event type="contact" time="19.88" joint="ltoes"/>
    <event type="contact" time="19.99" joint="rtoes"/>
    <note>heading change +74 deg</note>
  </clip>
  <clip id="cmu_turn_right_small_02" take="cmu_13_17" start="20.06" end="20.40" action="turn_right_small">
    <attribute name="energetic" weight="0.697" source="peak root speed 0.84 m/s / 1.2"/>
    <attribute name="tired" weight="0.303" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>heading change -58 deg</note>
  </clip>
  <clip id="cmu_step_back_02" take="cmu_13_17" start="20.55" end="20.78" action="step_back">
    <attribute name="energetic" weight="0.523" source="peak root speed 0.63 m/s / 1.2"/>
    <attribute name="tired" weight="0.477" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root travel 0.09 m (towards the punches -0.07, to their left -0.05)</note>
  </clip>
  <clip id="cmu_hook_02" take="cmu_13_17" start="21.28" end="22.26" action="hook" hand="lead">
    <attribute name="energetic" weight="0.909" source="peak fist speed 7.27 m/s / 8"/>
    <attribute name="tired" weight="0.091" source="1 - energetic"/>
    <attribute name="defensive" weight="0.458" source="guard fraction 0.46"/>
    <attribute name="offensive" weight="0.972" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.654" source="peak fist speed 7.27 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.458" source="guard kept by the other hand(s): 0.46"/>
    <attribute name="amateur" weight="0.542" source="1 - skilled"/>
    <event type="contact" time="21.60" joint="rtoes"/>
    <event type="impact" time="21.63" joint="lfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.31 -&gt; 0.85, fist rise -0.01 m, hip turn 35 deg</note>
  </clip>
  <clip id="cmu_turn_left_small_01" take="cmu_13_17" start="22.82" end="23.15" action="turn_left_small">
    <attribute name="energetic" weight="0.549" source="peak root speed 0.66 m/s / 1.2"/>
    <attribute name="tired" weight="0.451" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="22.96" joint="ltoes"/>
    <note>heading change +54 deg</note>
  </clip>
  <clip id="cmu_turn_right_small_03" take="cmu_13_17" start="23.26" end="23.52" action="turn_right_small">
    <attribute name="energetic" weight="0.565" source="peak root speed 0.68 m/s / 1.2"/>
    <attribute name="tired" weight="0.435" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change -52 deg</note>
  </clip>
  <clip id="cmu_step_back_03" take="cmu_13_17" start="23.57" end="23.87" action="step_back">
    <attribute name="energetic" weight="0.495" source="peak root speed 0.59 m/s / 1.2"/>
    <attribute name="tired" weight="0.505" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.13 m (towards the punches -0.12, to their left +0.01)</note>
  </clip>
  <clip id="cmu_turn_left_small_02" take="cmu_13_17" start="23.87" end="24.23" action="turn_left_small">
    <attribute name="energetic" weight="0.479" source="peak root speed 0.57 m/s / 1.2"/>
    <attribute name="tired" weight="0.521" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change +49 deg</note>
  </clip>
  <clip id="cmu_step_left_04" take="cmu_13_17" start="25.04" end="25.32" action="step_left">
    <attribute name="energetic" weight="0.637" source="peak root speed 0.76 m/s / 1.2"/>
    <attribute name="tired" weight="0.363" source="1 - energetic"/>
    <attribute name="defensive" weight="0.294" source="guard fraction 0.29"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.294" source="guard kept by the other hand(s): 0.29"/>
    <attribute name="amateur" weight="0.706" source="1 - skilled"/>
    <note>root travel 0.13 m (towards the punches +0.07, to their left +0.10)</note>
  </clip>
  <clip id="cmu_step_forward_05" take="cmu_13_17" start="25.32" end="25.63" action="step_forward">
    <attribute name="energetic" weight="0.7" source="peak root speed 0.84 m/s / 1.2"/>
    <attribute name="tired" weight="0.3" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="25.57" joint="ltoes"/>
    <note>root travel 0.18 m (towards the punches +0.15, to their left +0.11)</note>
  </clip>
  <clip id="cmu_step_back_04" take="cmu_13_17" start="25.63" end="25.90" action="step_back">
    <attribute name="energetic" weight="0.553" source="peak root speed 0.66 m/s / 1.2"/>
    <attribute name="tired" weight="0.447" source="1 - energetic"/>
    <attribute name="defensive" weight="0.909" source="guard fraction 0.91"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.909" source="guard kept by the other hand(s): 0.91"/>
    <attribute name="amateur" weight="0.091" source="1 - skilled"/>
    <note>root travel 0.11 m (towards the punches -0.11, to their left +0.00)</note>
  </clip>
  <clip id="cmu_step_right_03" take="cmu_13_17" start="25.90" end="26.23" action="step_right">
    <attribute name="energetic" weight="0.293" source="peak root speed 0.35 m/s / 1.2"/>
    <attribute name="tired" weight="0.707" source="1 - energetic"/>
    <attribute name="defensive" weight="0.805" source="guard fraction 0.80"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.805" source="guard kept by the other hand(s): 0.80"/>
    <attribute name="amateur" weight="0.195" source="1 - skilled"/>
    <note>root travel 0.09 m (towards the punches +0.01, to their left -0.09)</note>
  </clip>
  <clip id="cmu_step_left_05" take="cmu_13_17" start="26.88" end="27.38" action="step_left">
    <attribute name="energetic" weight="0.45" source="peak root speed 0.54 m/s / 1.2"/>
    <attribute name="tired" weight="0.55" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.12 m (towards the punches -0.05, to their left +0.10)</note>
  </clip>
  <clip id="cmu_cross_05" take="cmu_13_17" start="27.89" end="28.64" action="cross" hand="rear">
    <attribute name="energetic" weight="0.878" source="peak fist speed 7.02 m/s / 8"/>
    <attribute name="tired" weight="0.122" source="1 - energetic"/>
    <attribute name="defensive" weight="0.703" source="guard fraction 0.70"/>
    <attribute name="offensive" weight="0.934" source="arm extension 0.97: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.604" source="peak fist speed 7.02 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.703" source="guard kept by the other hand(s): 0.70"/>
    <attribute name="amateur" weight="0.297" source="1 - skilled"/>
    <event type="contact" time="27.98" joint="ltoes"/>
    <event type="impact" time="28.06" joint="rfingers" target="head"/>
    <event type="contact" time="28.38" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.44 -&gt; 0.97, fist rise 0.15 m, hip turn 20 deg</note>
  </clip>
  <clip id="cmu_uppercut_02" take="cmu_13_17" start="28.80" end="29.30" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.862" source="peak fist speed 6.90 m/s / 8"/>
    <attribute name="tired" weight="0.138" source="1 - energetic"/>
    <attribute name="defensive" weight="0.344" source="guard fraction 0.34"/>
    <attribute name="offensive" weight="0.623" source="arm extension 0.85: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.579" source="peak fist speed 6.90 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.344" source="guard kept by the other hand(s): 0.34"/>
    <attribute name="amateur" weight="0.656" source="1 - skilled"/>
    <event type="impact" time="29.05" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 28.85 s and rises to the top of the uppercut at 29.05 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_turn_left_large_02" take="cmu_13_17" start="30.69" end="31.12" action="turn_left_large">
    <attribute name="energetic" weight="0.484" source="peak root speed 0.58 m/s / 1.2"/>
    <attribute name="tired" weight="0.516" source="1 - energetic"/>
    <attribute name="defensive" weight="0.231" source="guard fraction 0.23"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.231" source="guard kept by the other hand(s): 0.23"/>
    <attribute name="amateur" weight="0.769" source="1 - skilled"/>
    <event type="contact" time="30.74" joint="ltoes"/>
    <note>heading change +82 deg</note>
  </clip>
  <clip id="cmu_turn_right_small_04" take="cmu_13_17" start="31.12" end="31.48" action="turn_right_small">
    <attribute name="energetic" weight="0.436" source="peak root speed 0.52 m/s / 1.2"/>
    <attribute name="tired" weight="0.564" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change -50 deg</note>
  </clip>
  <clip id="cmu_turn_right_small_05" take="cmu_13_17" start="31.71" end="32.06" action="turn_right_small">
    <attribute name="energetic" weight="0.381" source="peak root speed 0.46 m/s / 1.2"/>
    <attribute name="tired" weight="0.619" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change -51 deg</note>
  </clip>
  <clip id="cmu_jab_03" take="cmu_13_17" start="32.44" end="33.04" action="jab" hand="lead">
    <attribute name="energetic" weight="0.497" source="peak fist speed 3.98 m/s / 8"/>
    <attribute name="tired" weight="0.503" source="1 - energetic"/>
    <attribute name="defensive" weight="0.219" source="guard fraction 0.22"/>
    <attribute name="offensive" weight="0.526" source="arm extension 0.81: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0" source="peak fist speed 3.98 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.219" source="guard kept by the other hand(s): 0.22"/>
    <attribute name="amateur" weight="0.781" source="1 - skilled"/>
    <event type="impact" time="32.68" joint="lfingers" target="body"/>
    <event type="contact" time="32.93" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.33 -&gt; 0.80, fist rise -0.11 m, hip turn 19 deg</note>
  </clip>
  <clip id="cmu_uppercut_03" take="cmu_13_17" start="32.70" end="33.19" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.961" source="peak fist speed 7.69 m/s / 8"/>
    <attribute name="tired" weight="0.039" source="1 - energetic"/>
    <attribute name="defensive" weight="0.233" source="guard fraction 0.23"/>
    <attribute name="offensive" weight="0.525" source="arm extension 0.81: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.738" source="peak fist speed 7.69 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.233" source="guard kept by the other hand(s): 0.23"/>
    <attribute name="amateur" weight="0.767" source="1 - skilled"/>
    <event type="impact" time="32.94" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 32.75 s and rises to the top of the uppercut at 32.94 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_guard_01" take="cmu_13_17" start="33.95" end="34.97" action="guard">
    <attribute name="energetic" weight="0.599" source="peak body speed 0.60 m/s / 1.0"/>
    <attribute name="tired" weight="0.401" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>suggest</note>
  </clip>
  <clip id="cmu_step_forward_06" take="cmu_13_17" start="34.97" end="35.28" action="step_forward">
    <attribute name="energetic" weight="0.648" source="peak root speed 0.78 m/s / 1.2"/>
    <attribute name="tired" weight="0.352" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.14 m (towards the punches +0.14, to their left +0.03)</note>
  </clip>
  <clip id="cmu_turn_left_large_03" take="cmu_13_17" start="35.81" end="36.30" action="turn_left_large">
    <attribute name="energetic" weight="0.285" source="peak root speed 0.34 m/s / 1.2"/>
    <attribute name="tired" weight="0.715" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="36.16" joint="ltoes"/>
    <note>heading change +75 deg</note>
  </clip>
  <clip id="cmu_hook_03" take="cmu_13_17" start="36.80" end="37.63" action="hook" hand="lead">
    <attribute name="energetic" weight="0.829" source="peak fist speed 6.63 m/s / 8"/>
    <attribute name="tired" weight="0.171" source="1 - energetic"/>
    <attribute name="defensive" weight="0.653" source="guard fraction 0.65"/>
    <attribute name="offensive" weight="0.919" source="arm extension 0.97: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.527" source="peak fist speed 6.63 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.653" source="guard kept by the other hand(s): 0.65"/>
    <attribute name="amateur" weight="0.347" source="1 - skilled"/>
    <event type="impact" time="37.05" joint="lfingers" target="head"/>
    <event type="contact" time="37.06" joint="rtoes"/>
    <event type="contact" time="37.09" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.29 -&gt; 0.89, fist rise -0.04 m, hip turn 31 deg</note>
  </clip>
  <clip id="cmu_uppercut_04" take="cmu_13_17" start="38.51" end="39.02" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.991" source="peak fist speed 7.93 m/s / 8"/>
    <attribute name="tired" weight="0.009" source="1 - energetic"/>
    <attribute name="defensive" weight="0.129" source="guard fraction 0.13"/>
    <attribute name="offensive" weight="0.604" source="arm extension 0.84: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.785" source="peak fist speed 7.93 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.129" source="guard kept by the other hand(s): 0.13"/>
    <attribute name="amateur" weight="0.871" source="1 - skilled"/>
    <event type="impact" time="38.77" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 38.56 s and rises to the top of the uppercut at 38.77 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_step_back_05" take="cmu_13_17" start="39.28" end="39.58" action="step_back">
    <attribute name="energetic" weight="0.461" source="peak root speed 0.55 m/s / 1.2"/>
    <attribute name="tired" weight="0.539" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.08 m (towards the punches -0.06, to their left -0.06)</note>
  </clip>
  <clip id="cmu_step_left_06" take="cmu_13_17" start="39.58" end="40.22" action="step_left">
    <attribute name="energetic" weight="0.289" source="peak root speed 0.35 m/s / 1.2"/>
    <attribute name="tired" weight="0.711" source="1 - energetic"/>
    <attribute name="defensive" weight="0.104" source="guard fraction 0.10"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.104" source="guard kept by the other hand(s): 0.10"/>
    <attribute name="amateur" weight="0.896" source="1 - skilled"/>
    <note>root travel 0.12 m (towards the punches +0.04, to their left +0.11)</note>
  </clip>
  <clip id="cmu_hook_04" take="cmu_13_18" start="0.43" end="1.35" action="hook" hand="lead">
    <attribute name="energetic" weight="0.531" source="peak fist speed 4.25 m/s / 8"/>
    <attribute name="tired" weight="0.469" source="1 - energetic"/>
    <attribute name="defensive" weight="0.667" source="guard fraction 0.67"/>
    <attribute name="offensive" weight="0.843" source="arm extension 0.94: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.049" source="peak fist speed 4.25 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.667" source="guard kept by the other hand(s): 0.67"/>
    <attribute name="amateur" weight="0.333" source="1 - skilled"/>
    <event type="impact" time="0.73" joint="lfingers" target="head"/>
    <event type="contact" time="0.75" joint="rtoes"/>
    <event type="contact" time="0.88" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.31 -&gt; 0.87, fist rise 0.02 m, hip turn 26 deg</note>
  </clip>
  <clip id="cmu_uppercut_05" take="cmu_13_18" start="2.24" end="2.74" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.833" source="peak fist speed 6.66 m/s / 8"/>
    <attribute name="tired" weight="0.167" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0.563" source="arm extension 0.83: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.532" source="peak fist speed 6.66 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="impact" time="2.49" joint="rfingers" target="body"/>
    <note>rear (right) hand drops to 2.29 s and rises to the top of the uppercut at 2.49 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_jab_04" take="cmu_13_18" start="3.09" end="3.60" action="jab" hand="lead">
    <attribute name="energetic" weight="0.517" source="peak fist speed 4.14 m/s / 8"/>
    <attribute name="tired" weight="0.483" source="1 - energetic"/>
    <attribute name="defensive" weight="0.661" source="guard fraction 0.66"/>
    <attribute name="offensive" weight="0.756" source="arm extension 0.90: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.028" source="peak fist speed 4.14 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.661" source="guard kept by the other hand(s): 0.66"/>
    <attribute name="amateur" weight="0.339" source="1 - skilled"/>
    <event type="impact" time="3.33" joint="lfingers" target="head"/>
    <event type="contact" time="3.48" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.29 -&gt; 0.90, fist rise 0.14 m, hip turn 6 deg</note>
  </clip>
  <clip id="cmu_guard_02" take="cmu_13_18" start="4.00" end="4.80" action="guard">
    <attribute name="energetic" weight="0.569" source="peak body speed 0.57 m/s / 1.0"/>
    <attribute name="tired" weight="0.431" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>both fists 0.30 m or more above the hips, arms bent (extension under 0.75), mean body speed 0.33 m/s</note>
  </clip>
  <clip id="cmu_turn_left_large_04" take="cmu_13_18" start="4.66" end="5.21" action="turn_left_large">
    <attribute name="energetic" weight="0.405" source="peak root speed 0.49 m/s / 1.2"/>
    <attribute name="tired" weight="0.595" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <event type="contact" time="5.15" joint="rtoes"/>
    <note>heading change +60 deg</note>
  </clip>
  <clip id="cmu_step_forward_07" take="cmu_13_18" start="6.14" end="6.57" action="step_forward">
    <attribute name="energetic" weight="0.48" source="peak root speed 0.58 m/s / 1.2"/>
    <attribute name="tired" weight="0.52" source="1 - energetic"/>
    <attribute name="defensive" weight="0.596" source="guard fraction 0.60"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.596" source="guard kept by the other hand(s): 0.60"/>
    <attribute name="amateur" weight="0.404" source="1 - skilled"/>
    <note>root travel 0.11 m (towards the punches +0.10, to their left +0.03)</note>
  </clip>
  <clip id="cmu_step_right_04" take="cmu_13_18" start="6.96" end="7.49" action="step_right">
    <attribute name="energetic" weight="0.309" source="peak root speed 0.37 m/s / 1.2"/>
    <attribute name="tired" weight="0.691" source="1 - energetic"/>
    <attribute name="defensive" weight="0.4" source="guard fraction 0.40"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.4" source="guard kept by the other hand(s): 0.40"/>
    <attribute name="amateur" weight="0.6" source="1 - skilled"/>
    <note>root travel 0.09 m (towards the punches -0.04, to their left -0.07)</note>
  </clip>
  <clip id="cmu_jab_05" take="cmu_13_18" start="7.42" end="8.29" action="jab" hand="lead">
    <attribute name="energetic" weight="0.466" source="peak fist speed 3.73 m/s / 8"/>
    <attribute name="tired" weight="0.534" source="1 - energetic"/>
    <attribute name="defensive" weight="0.585" source="guard fraction 0.58"/>
    <attribute name="offensive" weight="0.765" source="arm extension 0.91: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0" source="peak fist speed 3.73 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.585" source="guard kept by the other hand(s): 0.58"/>
    <attribute name="amateur" weight="0.415" source="1 - skilled"/>
    <event type="contact" time="7.79" joint="rtoes"/>
    <event type="impact" time="7.82" joint="lfingers" target="body"/>
    <event type="contact" time="7.91" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.32 -&gt; 0.90, fist rise -0.20 m, hip turn 24 deg</note>
  </clip>
  <clip id="cmu_step_back_06" take="cmu_13_18" start="8.27" end="8.78" action="step_back">
    <attribute name="energetic" weight="0.477" source="peak root speed 0.57 m/s / 1.2"/>
    <attribute name="tired" weight="0.523" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <note>root travel 0.18 m (towards the punches -0.18, to their left -0.00)</note>
  </clip>
  <clip id="cmu_uppercut_06" take="cmu_13_18" start="8.73" end="9.38" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.617" source="peak fist speed 4.94 m/s / 8"/>
    <attribute name="tired" weight="0.383" source="1 - energetic"/>
    <attribute name="defensive" weight="0.139" source="guard fraction 0.14"/>
    <attribute name="offensive" weight="0.634" source="arm extension 0.85: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.188" source="peak fist speed 4.94 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.139" source="guard kept by the other hand(s): 0.14"/>
    <attribute name="amateur" weight="0.861" source="1 - skilled"/>
    <event type="impact" time="9.13" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 8.78 s and rises to the top of the uppercut at 9.13 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_turn_left_small_03" take="cmu_13_18" start="9.88" end="10.18" action="turn_left_small">
    <attribute name="energetic" weight="0.784" source="peak root speed 0.94 m/s / 1.2"/>
    <attribute name="tired" weight="0.216" source="1 - energetic"/>
    <attribute name="defensive" weight="0.351" source="guard fraction 0.35"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.351" source="guard kept by the other hand(s): 0.35"/>
    <attribute name="amateur" weight="0.649" source="1 - skilled"/>
    <note>heading change +50 deg</note>
  </clip>
  <clip id="cmu_cross_06" take="cmu_13_18" start="10.11" end="10.88" action="cross" hand="rear">
    <attribute name="energetic" weight="0.719" source="peak fist speed 5.75 m/s / 8"/>
    <attribute name="tired" weight="0.281" source="1 - energetic"/>
    <attribute name="defensive" weight="0.468" source="guard fraction 0.47"/>
    <attribute name="offensive" weight="0.963" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.351" source="peak fist speed 5.75 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.468" source="guard kept by the other hand(s): 0.47"/>
    <attribute name="amateur" weight="0.532" source="1 - skilled"/>
    <event type="impact" time="10.28" joint="rfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.35 -&gt; 0.98, fist rise 0.26 m, hip turn 8 deg</note>
  </clip>
  <clip id="cmu_turn_right_large_02" take="cmu_13_18" start="11.26" end="11.64" action="turn_right_large">
    <attribute name="energetic" weight="0.174" source="peak root speed 0.21 m/s / 1.2"/>
    <attribute name="tired" weight="0.826" source="1 - energetic"/>
    <attribute name="defensive" weight="0" source="guard fraction 0.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0" source="guard kept by the other hand(s): 0.00"/>
    <attribute name="amateur" weight="1" source="1 - skilled"/>
    <event type="contact" time="11.63" joint="rtoes"/>
    <note>heading change -64 deg</note>
  </clip>
  <clip id="cmu_step_forward_08" take="cmu_13_18" start="11.62" end="11.94" action="step_forward">
    <attribute name="energetic" weight="0.588" source="peak root speed 0.71 m/s / 1.2"/>
    <attribute name="tired" weight="0.412" source="1 - energetic"/>
    <attribute name="defensive" weight="0.075" source="guard fraction 0.07"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.075" source="guard kept by the other hand(s): 0.07"/>
    <attribute name="amateur" weight="0.925" source="1 - skilled"/>
    <note>root travel 0.13 m (towards the punches +0.11, to their left -0.06)</note>
  </clip>
  <clip id="cmu_cross_07" take="cmu_13_18" start="11.86" end="12.48" action="cross" hand="rear">
    <attribute name="energetic" weight="0.805" source="peak fist speed 6.44 m/s / 8"/>
    <attribute name="tired" weight="0.195" source="1 - energetic"/>
    <attribute name="defensive" weight="0.895" source="guard fraction 0.89"/>
    <attribute name="offensive" weight="0.969" source="arm extension 0.99: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.488" source="peak fist speed 6.44 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.895" source="guard kept by the other hand(s): 0.89"/>
    <attribute name="amateur" weight="0.105" source="1 - skilled"/>
    <event type="impact" time="12.03" joint="rfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.44 -&gt; 0.98, fist rise 0.18 m, hip turn 10 deg</note>
  </clip>
  <clip id="cmu_cross_08" take="cmu_13_18" start="12.43" end="13.14" action="cross" hand="rear">
    <attribute name="energetic" weight="0.681" source="peak fist speed 5.45 m/s / 8"/>
    <attribute name="tired" weight="0.319" source="1 - energetic"/>
    <attribute name="defensive" weight="0.779" source="guard fraction 0.78"/>
    <attribute name="offensive" weight="0.897" source="arm extension 0.96: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.289" source="peak fist speed 5.45 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.779" source="guard kept by the other hand(s): 0.78"/>
    <attribute name="amateur" weight="0.221" source="1 - skilled"/>
    <event type="contact" time="12.72" joint="ltoes"/>
    <event type="impact" time="12.94" joint="rfingers" target="head"/>
    <event type="contact" time="13.08" joint="rtoes"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.33 -&gt; 0.95, fist rise 0.25 m, hip turn 17 deg</note>
  </clip>
  <clip id="cmu_uppercut_07" take="cmu_13_18" start="15.23" end="15.77" action="uppercut" hand="rear">
    <attribute name="energetic" weight="0.57" source="peak fist speed 4.56 m/s / 8"/>
    <attribute name="tired" weight="0.43" source="1 - energetic"/>
    <attribute name="defensive" weight="0.677" source="guard fraction 0.68"/>
    <attribute name="offensive" weight="0.579" source="arm extension 0.83: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.111" source="peak fist speed 4.56 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.677" source="guard kept by the other hand(s): 0.68"/>
    <attribute name="amateur" weight="0.323" source="1 - skilled"/>
    <event type="impact" time="15.52" joint="rfingers" target="head"/>
    <note>rear (right) hand drops to 15.28 s and rises to the top of the uppercut at 15.52 s (impact at the fist's highest point)</note>
  </clip>
  <clip id="cmu_step_back_07" take="cmu_13_18" start="16.15" end="16.57" action="step_back">
    <attribute name="energetic" weight="0.419" source="peak root speed 0.50 m/s / 1.2"/>
    <attribute name="tired" weight="0.581" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>root travel 0.15 m (towards the punches -0.14, to their left -0.07)</note>
  </clip>
  <clip id="cmu_jab_06" take="cmu_13_18" start="17.37" end="18.26" action="jab" hand="lead">
    <attribute name="energetic" weight="0.718" source="peak fist speed 5.75 m/s / 8"/>
    <attribute name="tired" weight="0.282" source="1 - energetic"/>
    <attribute name="defensive" weight="0.343" source="guard fraction 0.34"/>
    <attribute name="offensive" weight="0.933" source="arm extension 0.97: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.349" source="peak fist speed 5.75 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.343" source="guard kept by the other hand(s): 0.34"/>
    <attribute name="amateur" weight="0.657" source="1 - skilled"/>
    <event type="contact" time="17.60" joint="rtoes"/>
    <event type="impact" time="17.63" joint="lfingers" target="head"/>
    <event type="contact" time="17.91" joint="ltoes"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.33 -&gt; 0.92, fist rise 0.02 m, hip turn 23 deg</note>
  </clip>
  <clip id="cmu_step_right_05" take="cmu_13_18" start="18.36" end="18.79" action="step_right">
    <attribute name="energetic" weight="0.63" source="peak root speed 0.76 m/s / 1.2"/>
    <attribute name="tired" weight="0.37" source="1 - energetic"/>
    <attribute name="defensive" weight="0.981" source="guard fraction 0.98"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.981" source="guard kept by the other hand(s): 0.98"/>
    <attribute name="amateur" weight="0.019" source="1 - skilled"/>
    <note>root travel 0.17 m (towards the punches -0.06, to their left -0.16)</note>
  </clip>
  <clip id="cmu_cross_09" take="cmu_13_18" start="19.45" end="20.45" action="cross" hand="rear">
    <attribute name="energetic" weight="0.676" source="peak fist speed 5.41 m/s / 8"/>
    <attribute name="tired" weight="0.324" source="1 - energetic"/>
    <attribute name="defensive" weight="0.471" source="guard fraction 0.47"/>
    <attribute name="offensive" weight="0.932" source="arm extension 0.97: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.282" source="peak fist speed 5.41 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.471" source="guard kept by the other hand(s): 0.47"/>
    <attribute name="amateur" weight="0.529" source="1 - skilled"/>
    <event type="contact" time="19.63" joint="ltoes"/>
    <event type="impact" time="19.90" joint="rfingers" target="head"/>
    <event type="contact" time="20.16" joint="rtoes"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.29 -&gt; 0.97, fist rise 0.24 m, hip turn 80 deg</note>
  </clip>
  <clip id="cmu_step_forward_09" take="cmu_13_18" start="21.62" end="21.88" action="step_forward">
    <attribute name="energetic" weight="0.598" source="peak root speed 0.72 m/s / 1.2"/>
    <attribute name="tired" weight="0.402" source="1 - energetic"/>
    <attribute name="defensive" weight="0.788" source="guard fraction 0.79"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.788" source="guard kept by the other hand(s): 0.79"/>
    <attribute name="amateur" weight="0.212" source="1 - skilled"/>
    <note>root travel 0.11 m (towards the punches +0.11, to their left +0.02)</note>
  </clip>
  <clip id="cmu_turn_right_small_06" take="cmu_13_18" start="22.32" end="22.71" action="turn_right_small">
    <attribute name="energetic" weight="0.334" source="peak root speed 0.40 m/s / 1.2"/>
    <attribute name="tired" weight="0.666" source="1 - energetic"/>
    <attribute name="defensive" weight="0.25" source="guard fraction 0.25"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.25" source="guard kept by the other hand(s): 0.25"/>
    <attribute name="amateur" weight="0.75" source="1 - skilled"/>
    <note>heading change -57 deg</note>
  </clip>
  <clip id="cmu_turn_right_large_03" take="cmu_13_18" start="22.71" end="23.17" action="turn_right_large">
    <attribute name="energetic" weight="0.534" source="peak root speed 0.64 m/s / 1.2"/>
    <attribute name="tired" weight="0.466" source="1 - energetic"/>
    <attribute name="defensive" weight="1" source="guard fraction 1.00"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="1" source="guard kept by the other hand(s): 1.00"/>
    <attribute name="amateur" weight="0" source="1 - skilled"/>
    <note>heading change -75 deg</note>
  </clip>
  <clip id="cmu_step_right_06" take="cmu_13_18" start="23.13" end="23.40" action="step_right">
    <attribute name="energetic" weight="0.396" source="peak root speed 0.47 m/s / 1.2"/>
    <attribute name="tired" weight="0.604" source="1 - energetic"/>
    <attribute name="defensive" weight="0.697" source="guard fraction 0.70"/>
    <attribute name="offensive" weight="0" source="not a punch"/>
    <attribute name="skilled" weight="0.697" source="guard kept by the other hand(s): 0.70"/>
    <attribute name="amateur" weight="0.303" source="1 - skilled"/>
    <note>root travel 0.10 m (towards the punches -0.06, to their left -0.08)</note>
  </clip>
  <clip id="cmu_hook_05" take="cmu_13_18" start="23.81" end="24.40" action="hook" hand="lead">
    <attribute name="energetic" weight="0.787" source="peak fist speed 6.30 m/s / 8"/>
    <attribute name="tired" weight="0.213" source="1 - energetic"/>
    <attribute name="defensive" weight="0.472" source="guard fraction 0.47"/>
    <attribute name="offensive" weight="0.949" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.459" source="peak fist speed 6.30 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.472" source="guard kept by the other hand(s): 0.47"/>
    <attribute name="amateur" weight="0.528" source="1 - skilled"/>
    <event type="contact" time="23.97" joint="rtoes"/>
    <event type="contact" time="23.98" joint="ltoes"/>
    <event type="impact" time="23.99" joint="lfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: left hand: extension 0.32 -&gt; 0.90, fist rise 0.04 m, hip turn 37 deg</note>
  </clip>
  <clip id="cmu_cross_10" take="cmu_13_18" start="23.99" end="24.83" action="cross" hand="rear">
    <attribute name="energetic" weight="0.787" source="peak fist speed 6.30 m/s / 8"/>
    <attribute name="tired" weight="0.213" source="1 - energetic"/>
    <attribute name="defensive" weight="0.118" source="guard fraction 0.12"/>
    <attribute name="offensive" weight="0.949" source="arm extension 0.98: (e - 0.6) / 0.4"/>
    <attribute name="powerful" weight="0.459" source="peak fist speed 6.30 m/s: (v - 4) / 5"/>
    <attribute name="skilled" weight="0.118" source="guard kept by the other hand(s): 0.12"/>
    <attribute name="amateur" weight="0.882" source="1 - skilled"/>
    <event type="impact" time="24.21" joint="rfingers" target="head"/>
    <note>reviewed on a contact sheet; suggest: right hand: extension 0.31 -&gt; 0.98, fist rise 0.08 m, hip turn 18 deg</note>
  </clip>
</repertoire>
