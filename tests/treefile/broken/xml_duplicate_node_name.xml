<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence name="s">
      <WaitSim name="w" seconds="1"/>
      <WaitSim name="w" seconds="2"/> <!-- error: duplicate node name 's.w' -->
    </Sequence>
  </BehaviorTree>
</root>
