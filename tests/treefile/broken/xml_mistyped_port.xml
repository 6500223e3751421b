<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <WaitSim seconds="a while"/> <!-- error: input port 'seconds' of 'WaitSim': 'a while' is not a valid float -->
  </BehaviorTree>
</root>
