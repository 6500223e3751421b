<root BTCPP_format="4">
  <include/> <!-- error: <include> needs a path attribute -->
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
</root>
