<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Spin angle="1.57" speed="0.3"/>
  </BehaviorTree>
</root>
