<root BTCPP_format="4">
  <include path="lib/cycle_x.xml"/>
  <BehaviorTree ID="Main"><WaitSim seconds="1"/></BehaviorTree>
</root>
<!-- error-at: lib/cycle_x.xml:2: include cycle: xml_include_cycle.xml -> lib/cycle_x.xml -> xml_include_cycle.xml -->
