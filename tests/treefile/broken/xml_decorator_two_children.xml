<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Inverter> <!-- error: decorator 'Inverter' must have exactly one child, found 2 -->
      <WaitSim seconds="1"/>
      <WaitSim seconds="2"/>
    </Inverter>
  </BehaviorTree>
</root>
