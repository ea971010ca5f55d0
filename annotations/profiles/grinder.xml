<?xml version="1.0" encoding="UTF-8"?>
<!-- Appendix A: "a grinder would be characterized by playing defensively and chipping away at an
     opponent ... after tiring themselves out, a grinder would finish off such a boxer."
     Defensive, skilled, modest power, frugal with energy and quick to recover. -->
<profile version="1" name="Grinder" archetype="grinder">
  <description>Plays defensively, chips away, outlasts the opponent.</description>
  <skill>0.75</skill>
  <style>0.2</style>
  <strength>0.4</strength>
  <energy max="100" start="100" moveDrainPerSecond="0.35" punchDrain="0.9" restRecoveryPerSecond="2.2"
          landBoost="2.5" tired="30"/>
  <handedness>captured</handedness>
  <colours skin="#8d5524" trunks="#1f4e9c" gloves="#c0392b" shoes="#202020"/>
  <performer>cmu13</performer>
</profile>
