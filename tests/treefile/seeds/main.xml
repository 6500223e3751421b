<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="library.yaml"/>
  <BehaviorTree ID="Main" pause="0.5">
    <Sequence name="main" memory="true">
      <SubTree ID="Worker" name="ur10_1" robot="ur10_1" pause="{pause}"/>
      <Repeat name="loop" num_success="2">
        <FailureIsSuccess name="soft">
          <Drop name="drop" robot="ur10_1" target="{t}"/>
        </FailureIsSuccess>
      </Repeat>
      <Fallback name="fb" memory="false">
        <Holding name="held" robot="ur10_2"/>
        <WaitSim name="w" seconds="{pause}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
