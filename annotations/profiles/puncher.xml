<?xml version="1.0" encoding="UTF-8"?>
<!-- Appendix A: "Punchers, on the other hand, rely on their power to throw big punches. While this
     approach may be careless ... it can take only one good hit to end a match."
     Offensive, powerful, less skilled, spends energy freely and feeds on landed punches. -->
<profile version="1" name="Puncher" archetype="puncher">
  <description>Relies on power: big punches, careless defence.</description>
  <skill>0.5</skill>
  <style>0.9</style>
  <strength>0.95</strength>
  <energy max="100" start="100" moveDrainPerSecond="0.45" punchDrain="1.5" restRecoveryPerSecond="2.0"
          landBoost="4.0" tired="30"/>
  <handedness>captured</handedness>
  <colours skin="#c68642" trunks="#111111" gloves="#d4ac0d" shoes="#111111"/>
  <performer>boxing_toes</performer>
</profile>
