<tree BTCPP_format="4"> <!-- error: the top-level element must be <root>, found <tree> -->
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
</tree>
