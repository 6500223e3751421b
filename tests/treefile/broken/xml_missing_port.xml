<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <PlanMove robot="ur10_1"/> <!-- error: required input port 'goal' of 'PlanMove' is not set -->
  </BehaviorTree>
</root>
