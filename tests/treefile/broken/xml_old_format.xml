<root BTCPP_format="3"> <!-- error: BTCPP_format="3" is not supported -->
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
</root>
