<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <RankTargets robot="ur10_1" target="7"/> <!-- error: output port 'target' of 'RankTargets' must be bound to a blackboard key -->
  </BehaviorTree>
</root>
