<?xml version="1.0" encoding="UTF-8"?>
<!-- The two-performer tests' takes: the project's synthetic boxer (performer "mini", the take's id)
     and CMU subject 1 (performer "cmu01", the CMU 31-joint skeleton) from Debian's assimp test
     models, until the CMU boxing takes are ingested. Repertoire: duo_repertoire.xml. -->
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
  <take id="cmu_01_01" performer="cmu01" format="bvh" package="assimp-testmodels" packageVersion="5.2.5~ds0-1"
        path="/usr/share/assimp/models/BVH/01_01.bvh"
        sha256="1d9ee909452ee62784306545cf1fcd634243db1173e0c90cecbed793e50361a8" bytes="2070355">
    <source>CMU Graphics Lab Motion Capture Database, subject 1 trial 1, BVH conversion by B. Hahne (cgspeed), as shipped in assimp's test models</source>
    <licence spdx="LicenseRef-CMU-mocap">"free for use in research and commercial projects worldwide" (01_nn.bvh.source.txt beside the file); acknowledgement requested: "The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217."</licence>
    <upAxis value="+Y">hierarchy offsets</upAxis>
    <units value="cmu">CMU ASF length units (1/0.45 inch = 0.05644 m): the rest pose is 25.65 units = 1.45 m tall</units>
    <frameRate hz="120" frames="2752">Frame Time .0083333</frameRate>
    <skeleton joints="31" endSites="7" rotationOrder="ZYX"/>
    <description>Playground: climbing, hanging and swinging on bars.</description>
  </take>
</takes>
