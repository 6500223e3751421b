<root BTCPP_format="4">
  <Sequence/> <!-- error: unexpected <Sequence> at the top level (hint: expected <BehaviorTree> or <include>) -->
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
</root>
