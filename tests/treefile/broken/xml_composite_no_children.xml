<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback/> <!-- error: composite 'Fallback' has no children -->
  </BehaviorTree>
</root>
