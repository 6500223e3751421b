<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Worker" name="w" robt="ur10_1"/> <!-- error: SubTree attribute 'robt' is not a port of tree 'Worker' -->
  </BehaviorTree>
  <BehaviorTree ID="Worker" robot=""><Perceive robot="{robot}"/></BehaviorTree>
</root>
