<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Fallback><Sequence><WaitForDetection class="person" timeout="30"/><Navigate goal="lab_entrance"/></Sequence><Navigate goal="kitchen_entrance"/></Fallback>
  </BehaviorTree>
</root>
