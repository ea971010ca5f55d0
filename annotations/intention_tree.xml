<?xml version="1.0" encoding="UTF-8"?>
<!-- The boxers' intention generator (paper 2.2.2). The paper's Figure 1 is lost; this tree is
     reconstructed from its text (docs/annotations.md, "The intention tree"): six conditions, seven
     intentions, the facing condition at the root ("the facing condition will always receive a
     modification since it is at the root of the tree"), threats handled before strategy, recovery
     only when tired, and attack gated by range and an opening ("raised the adjustment on the opening
     condition"). Schema: schemas/intention_tree.xsd. -->
<intentionTree version="1">
  <if condition="facing">
    <then>
      <if condition="threatened">
        <then>
          <if condition="tired">
            <then><intention name="defend"/></then>
            <else><intention name="evade"/></else>
          </if>
        </then>
        <else>
          <if condition="near_ropes">
            <then><intention name="escape_ropes"/></then>
            <else>
              <if condition="tired">
                <then><intention name="recover"/></then>
                <else>
                  <if condition="in_range">
                    <then>
                      <if condition="opening">
                        <then><intention name="attack"/></then>
                        <else><intention name="defend"/></else>
                      </if>
                    </then>
                    <else><intention name="approach"/></else>
                  </if>
                </else>
              </if>
            </else>
          </if>
        </else>
      </if>
    </then>
    <else><intention name="face_opponent"/></else>
  </if>
</intentionTree>
