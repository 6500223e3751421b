<root BTCPP_format="4">
  <include path="../xml_include_cycle.xml"/>
  <BehaviorTree ID="X"><WaitSim seconds="1"/></BehaviorTree>
</root>
