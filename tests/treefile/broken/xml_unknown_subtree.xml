<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Wroker" name="w"/> <!-- error: unknown SubTree ID 'Wroker' (hint: did you mean 'Worker'?) -->
  </BehaviorTree>
  <BehaviorTree ID="Worker"><WaitSim seconds="1"/></BehaviorTree>
</root>
