<?xml version="1.0" encoding="UTF-8"?>
<!-- The runtime tests' take: synthetic, written by make_mini_take.py (this folder), not captured. -->
<takes>
  <take id="mini" format="bvh" package="ringside" path="mini_take.bvh"
        sha256="49da78229779e2917322bc8b979778f206d83c3de8599d1e6283cd0905fdd3d2" bytes="110107">
    <source>tests/data/bout/make_mini_take.py (the Ringside project)</source>
    <licence spdx="MIT">written by the project for its tests</licence>
    <upAxis value="+Y">spine along +Y</upAxis>
    <units value="cm">rest pose about 170 units tall</units>
    <frameRate hz="30" frames="307">Frame Time 0.033333</frameRate>
    <skeleton joints="21" endSites="5" rotationOrder="ZXY"/>
    <description>A synthetic orthodox boxer performing every required action once.</description>
  </take>
</takes>
