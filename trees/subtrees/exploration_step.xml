<?xml version="1.0" encoding="UTF-8"?>
<!-- One exploration step: with the object still in hand, bring the chosen section under the
     rollers (not before the first step, which explores the section of the initial grasp), roll
     it one full turn, refit the shape belief to every point sensed so far and score every
     candidate orientation. A lost object fails every further step at once, with no motion. -->
<root BTCPP_format="4">
  <BehaviorTree ID="ExplorationStep">
    <Sequence>
      <GraspHeld reason="{reason}"/>
      <SubTree ID="ReorientToTarget" target="{section}" reason="{reason}" _skipIf="!has_section"/>
      <ExploreSection points="{points}" reason="{reason}"/>
      <UpdateBelief points="{points}" previous="{belief}" belief="{belief}" reason="{reason}"/>
      <ScoreOrientations belief="{belief}" samples="64" scores="{scores}" best="{best}"
                         best_fit_probability="{best_fit_probability}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
