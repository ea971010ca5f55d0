<?xml version="1.0" encoding="UTF-8"?>
<!-- Raw motion-capture takes Ringside uses. The BVH takes are installed by the Debian package
     named, at the path given; the CMU ASF/AMC takes are committed beside this file (cmu/, paths
     relative to it, with CMU's acknowledgement in cmu/README.md). Each is checked against its sha256
     (scripts/check-takes, lint, and the test suite). Schema: annotations/schemas/takes.xsd. What is "known" below was read from the
     files' headers and confirmed by `ringside ingest` auto-detection (docs/ingest.md). -->
<takes>
  <take id="boxing_toes" performer="boxing_toes" format="bvh" package="assimp-testmodels" packageVersion="5.2.5~ds0-1"
        path="/usr/share/assimp/models/BVH/Boxing_Toes.bvh"
        sha256="ad81c1e3bb2349cb8ea5ac5d753b8a199fce9182bf9015bcc45c2f0414bc99af" bytes="2655671">
    <source>assimp test models (test/models/BVH/Boxing_Toes.bvh), as packaged by Debian</source>
    <licence spdx="BSD-3-Clause">Debian's copyright file for assimp-testmodels covers it under "Files: *" (ASSIMP Development Team, BSD-3-clause).</licence>
    <upAxis value="+Y">hierarchy offsets: spine along +Y, legs along -Y</upAxis>
    <units value="cm">rest pose 173.3 units from toe to head tip</units>
    <frameRate hz="100" frames="3069">Frame Time 0.010000; the file holds one motion line more than its Frames header (3070), and readers keep the declared 3069</frameRate>
    <skeleton joints="21" endSites="5" rotationOrder="ZXY"/>
    <description>A boxer warming up, throwing punches, getting hit, going down and getting up: the default take of the bout.</description>
    <clean lockFeet="true">Trimmed, filtered at the cutoff its noise gives, foot contacts found and the feet locked (docs/clean.md).</clean>
  </take>
  <take id="cmu_01_01" format="bvh" package="assimp-testmodels" packageVersion="5.2.5~ds0-1"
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
  <take id="cmu_01_03" format="bvh" package="assimp-testmodels" packageVersion="5.2.5~ds0-1"
        path="/usr/share/assimp/models/BVH/01_03.bvh"
        sha256="72d3f37de5af9adfc228dda72422cadb8cfc58d1cd8336076241ba115715c87c" bytes="3415609">
    <source>CMU Graphics Lab Motion Capture Database, subject 1 trial 3, BVH conversion by B. Hahne (cgspeed), as shipped in assimp's test models</source>
    <licence spdx="LicenseRef-CMU-mocap">as cmu_01_01</licence>
    <upAxis value="+Y">hierarchy offsets</upAxis>
    <units value="cmu">as cmu_01_01</units>
    <frameRate hz="120" frames="4511">Frame Time .0083333</frameRate>
    <skeleton joints="31" endSites="7" rotationOrder="ZYX"/>
    <description>Playground: climbing and walking on a jungle gym.</description>
  </take>
  <take id="cmu_13_17" format="asf" performer="cmu13" path="cmu/13_17.amc" sha256="f024bfe30728fb01debc868c011df16be5d8cca95e8a734dfe00c59722c4cfd1" bytes="3848500"
        skeleton="cmu/13.asf" skeletonSha256="eb33390bcbccb739d7622bd583fd9be55020868f68689aa6f2060ad688df10dc">
    <source>CMU Graphics Lab Motion Capture Database, subject 13 trial 17 ("boxing"), ASF/AMC as CMU publishes them</source>
    <licence spdx="LicenseRef-CMU-mocap">"free for use in research projects. You may include this data in commercially-sold products, but you may not resell this data directly, even in converted form." Acknowledgement: "The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217."</licence>
    <upAxis value="+Y">the ASF's rest directions: legs along -Y, spine along +Y</upAxis>
    <units value="asf">:units length 0.45 (1 unit = 1/0.45 inch = 0.05644 m): the rest pose is 1.63 m tall</units>
    <frameRate hz="120" frames="4840">AMC files store no rate; CMU captured at 120 Hz</frameRate>
    <skeleton joints="31" endSites="7" rotationOrder="XYZ"/>
    <description>Shadow boxing, orthodox guard (left foot forward): footwork, rear straights, lead hooks, uppercuts, a few jabs.</description>
    <clean/>
  </take>
  <take id="cmu_13_18" format="asf" performer="cmu13" path="cmu/13_18.amc" sha256="46f4cddbc8e7a3585d4e887bec6ccc5dc7e71382ad41e28607ff4ebd9b115cb8" bytes="2388498"
        skeleton="cmu/13.asf" skeletonSha256="eb33390bcbccb739d7622bd583fd9be55020868f68689aa6f2060ad688df10dc">
    <source>CMU Graphics Lab Motion Capture Database, subject 13 trial 18 ("boxing"), ASF/AMC as CMU publishes them</source>
    <licence spdx="LicenseRef-CMU-mocap">"free for use in research projects. You may include this data in commercially-sold products, but you may not resell this data directly, even in converted form." Acknowledgement: "The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217."</licence>
    <upAxis value="+Y">the ASF's rest directions: legs along -Y, spine along +Y</upAxis>
    <units value="asf">:units length 0.45 (1 unit = 1/0.45 inch = 0.05644 m): the rest pose is 1.63 m tall</units>
    <frameRate hz="120" frames="3000">AMC files store no rate; CMU captured at 120 Hz</frameRate>
    <skeleton joints="31" endSites="7" rotationOrder="XYZ"/>
    <description>Shadow boxing, the same performer: similar content.</description>
    <clean/>
  </take>
</takes>
