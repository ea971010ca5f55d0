<?xml version="1.0" encoding="UTF-8"?>
<!-- A profile whose learning bounds exclude 1 and whose adjustment lies outside them (lint test). -->
<profile version="1" name="Bad learner">
  <skill>0.5</skill>
  <style>0.5</style>
  <strength>0.5</strength>
  <energy max="100" moveDrainPerSecond="1" punchDrain="3" restRecoveryPerSecond="5" landBoost="5" tired="30"/>
  <handedness>right</handedness>
  <colours skin="#e0ac69" trunks="#c0392b" gloves="#f5f5f5" shoes="#f5f5f5"/>
  <learning rewardStep="0.01" punishStep="0.01" minAlpha="2" maxAlpha="5"/>
  <adjustments>
    <adjustment condition="opening" alpha="7"/>
  </adjustments>
</profile>
