<?xml version="1.0" encoding="UTF-8"?>
<intentionTree version="1">
  <if condition="facing">
    <then><intention name="attack"/></then>
    <else><intention name="moonwalk"/></else>
  </if>
</intentionTree>
