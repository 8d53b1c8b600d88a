<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Spin angle="6.28"/><Navigate goal="lab_entrance"/></Sequence>
  </BehaviorTree>
</root>
