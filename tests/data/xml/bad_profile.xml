<?xml version="1.0" encoding="UTF-8"?>
<profile version="1" name="Broken">
  <skill>1.5</skill>
  <style>0.5</style>
  <strength>0.5</strength>
  <energy max="100" moveDrainPerSecond="1" punchDrain="4" restRecoveryPerSecond="6" landBoost="8" tired="30"/>
  <handedness>right</handedness>
  <colours skin="#e0ac69" trunks="#c0392b" gloves="#f5f5f5" shoes="#f5f5f5"/>
</profile>
