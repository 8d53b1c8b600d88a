<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Navigate goal="hallway_west"/><Spin angle="6.28"/><Navigate goal="hallway_east"/></Sequence>
  </BehaviorTree>
</root>
