<?xml version="1.0" encoding="UTF-8"?>
<!-- Appendix A: "The boxing style is well rounded, something of a middle ground between grinders and
     punchers." -->
<profile version="1" name="Boxer" archetype="boxer">
  <description>Well rounded: balanced offence and defence.</description>
  <skill>0.8</skill>
  <style>0.5</style>
  <strength>0.6</strength>
  <energy max="100" start="100" moveDrainPerSecond="0.5" punchDrain="1.2" restRecoveryPerSecond="2.0"
          landBoost="3.0" tired="30"/>
  <handedness>captured</handedness>
  <colours skin="#e0ac69" trunks="#c0392b" gloves="#f5f5f5" shoes="#f5f5f5"/>
  <performer>cmu13</performer>
</profile>
