<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <WaitSim seconds="1"/>
  </BehaviorTree>  <!-- error: XML syntax error: mismatched tag -->
</root>
