<?xml version="1.0" encoding="UTF-8"?>
<!-- The bout's numbers as data (docs/behaviour.md, "Tuning"): how the boxers decide and move
     (behaviour::BehaviourTuning) and how the bout scores and stops (sim::BoutRules). `ringside sim`
     and `ringside bout` read this file (or the one named by the tuning option); the values here equal the C++
     defaults. Check a change with `ringside lint annotations/tuning.xml`. Schema: schemas/tuning.xsd.
     Every number is required: a missing one is a lint error, not a silent default. Keep each element
     on one line: a schema error is reported at the line where its element's tag ends. -->
<tuning version="1">
  <behaviour>
    <!-- The conditions' confidences (docs/behaviour.md, "Conditions"): each falls linearly from 1 at
         `full` to 0 at `zero` (either order; the two must differ). -->
    <ramps>
      <!-- |angle| in degrees from the line of punches to the opponent: facing him -->
      <facingDeg full="10" zero="40"/>
      <!-- metres from the incoming fist to the head: threatened -->
      <threatM full="0.6" zero="1.2"/>
      <!-- energy over the profile's tired threshold: tired -->
      <tiredFraction full="0.75" zero="1.25"/>
      <!-- metres from the nearest rope, beyond the body radius: near the ropes -->
      <ropesM full="0.1" zero="0.5"/>
      <!-- metres beyond the boxer's longest strike distance where a step-in still lands: in range -->
      <rangeBeyondM full="0.05" zero="0.3"/>
    </ramps>
    <!-- Opening: how open the opponent looks, in [0, 1], by what he plays (reacting to a hit, a punch
         before or after its impact, recovering, moving, blocking, in guard); a tired one looks
         tiredBonus more open. -->
    <openness reaction="1.0" punchBeforeImpact="0.4" punchAfterImpact="0.8" recover="0.8" moving="0.4" block="0.05" guard="0.35" tiredBonus="0.2"/>
    <!-- Footwork, in metres of hips distance relative to the strike distances measured on the clips:
         standOffM: a boxer not attacking stands this far outside his longest strike distance,
         bandM: give or take this much before he steps in or out,
         tooClose: closer than this share of his longest strike he steps back (brief clinches),
         stepInM: a punch may begin with a step in from this far outside its distance,
         circleShare: in his band with nothing to do, how often he circles (0..1),
         cutOffM: an opponent this near the ropes is cut off (circled towards his escape). -->
    <footwork standOffM="0.12" bandM="0.25" tooClose="0.85" stepInM="0.3" circleShare="0.5" cutOffM="1.0"/>
    <!-- The attack's punch choice: each type's weight is base + strength x power + style x aggression;
         a light hitter throws more jabs (the jab's weight x (1 + lightJab x (1 - strength))).
         combinationShare: how often a punch is followed by a second (jab-cross, double jab, hook off
         the jab); stepOutShare: how often an out-fighter (1 - style) steps out after an attack.
         combinationShare x 1.5 + stepOutShare may not exceed 1.5 (shares, for any style). -->
    <punches lightJab="1.0" combinationShare="0.45" stepOutShare="0.6">
      <jab base="1.0" power="0.0"/>
      <cross base="0.5" power="0.6"/>
      <hook base="0.25" power="0.5"/>
      <uppercut base="0.15" power="0.5"/>
    </punches>
  </behaviour>
  <rules>
    <!-- decisionPeriodS: a boxer who can act re-decides at most this often (his reaction time);
         impactWindowS: a punch connects within this of its clip's impact event, either side;
         contactPeriodS: body contact and the ropes are resolved this often (0.03: 30 Hz). -->
    <timing decisionPeriodS="0.1" impactWindowS="0.06" contactPeriodS="0.03"/>
    <!-- A landed punch drains `damage` (by type) x the attacker's strength factor (0.5 + strength)
         x headFactor to the head, and scores `points`; energyPerDamage of the damage also drains the
         target's energy. knockdownChance: the chance a landed head punch drops the target (before
         the factors of <knockdowns>). A punch of at least heavyReactionDamage plays the hit reaction
         whole; a block stops punches coming from within blockConeDeg of its gaze. -->
    <punches headFactor="1.25" energyPerDamage="0.5" heavyReactionDamage="2.8" blockConeDeg="60">
      <jab damage="1" points="1" knockdownChance="0.001" headShare="0.8" accuracy="0.46"/>
      <cross damage="2" points="2" knockdownChance="0.004" headShare="0.7" accuracy="0.62"/>
      <hook damage="2.3" points="2" knockdownChance="0.006" headShare="0.6" accuracy="0.6"/>
      <uppercut damage="2.6" points="3" knockdownChance="0.007" headShare="0.55" accuracy="0.58"/>
    </punches>
    <!-- Knockdowns: the chance above x the strength factor x (1 + hurtGain x hurt / max energy),
         where hurt is the damage taken (a rest heals hurtRestHealing of it, 0..1), x bodyFactor to
         the body, x tiredFactor when the target is tired. A knockdown scores `points`; `stop`
         knockdowns in one round stop the bout (TKO; 0: no such rule). -->
    <!-- Aiming: a punch goes to the head with its type's headShare, else to the body, and is on target
         with its accuracy x (1 - skillSpread/2 + skillSpread x the attacker's skill) x (1 - defence x
         the defender's skill); off target it passes beside, missClearanceM outside the surface. A
         glove within contactToleranceM of a surface touches it. -->
    <aim skillSpread="0.4" defence="0.35" missClearanceM="0.04" contactToleranceM="0.015"/>
    <knockdowns points="5" hurtGain="1.5" hurtRestHealing="0.3" bodyFactor="0.35" tiredFactor="1.5" stop="3"/>
    <!-- The count of countS seconds: a boxer who beats it rises at a count drawn in
         [riseMinS, riseMaxS] (riseMinS <= riseMaxS < countS); he stays down (counted out) with chance
         countedOutBase + countedOutPerKnockdown x his earlier knockdowns + countedOutHurt x hurt / max
         energy. On the canvas energy recovers at downRecovery of the rest rate; the other boxer waits
         in a neutral corner, neutralCornerInsetM inside the ropes. -->
    <count countS="10" riseMinS="3" riseMaxS="8" countedOutBase="0.05" countedOutPerKnockdown="0.2" countedOutHurt="0.3" downRecovery="0.5" neutralCornerInsetM="0.7"/>
  </rules>
</tuning>
