<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
  <BehaviorTree><WaitSim seconds="1"/></BehaviorTree> <!-- error: <BehaviorTree> needs an ID -->
</root>
