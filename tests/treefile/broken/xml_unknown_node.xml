<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <WaitSm seconds="1"/> <!-- error: unknown node type 'WaitSm' (hint: did you mean 'WaitSim'?) -->
    </Sequence>
  </BehaviorTree>
</root>
