<?xml version="1.0"?>
<!--
  A self-contained demonstration of the executive with built-in nodes only: an insertion
  cell that explores a part until its fit estimate is good enough, retries a failed insertion,
  and gives up after a budget. The numbers are made up by scripts; the mission trees in
  trees/ drive the real estimation and control nodes.
  Run it:  build/bin/tactex exec examples/trees/insertion_cell.xml
-->
<root BTCPP_format="4" main_tree_to_execute="InsertionCell">
  <include path="subtrees/explore_until_confident.xml"/>

  <BehaviorTree ID="InsertionCell">
    <Sequence>
      <Script code="budget := 10; steps := 0; attempts := 0; inserted := false; log := ''"/>
      <SubTree ID="ExploreUntilConfident" max_steps="{budget}" steps="{steps}"
               confidence="{fit_probability}"/>
      <Fallback name="InsertOrGiveUp">
        <RetryUntilSuccessful num_attempts="3">
          <Sequence name="Attempt">
            <Script code="attempts += 1; log := log .. 'try' .. attempts .. ' '"/>
            <!-- the first attempt jams; the second one goes in -->
            <ScriptCondition code="attempts >= 2"/>
            <Script code="inserted = true"/>
          </Sequence>
        </RetryUntilSuccessful>
        <Script code="log := log .. 'gave up'"/>
      </Fallback>
      <ScriptCondition code="inserted == true"/>
    </Sequence>
  </BehaviorTree>
</root>
