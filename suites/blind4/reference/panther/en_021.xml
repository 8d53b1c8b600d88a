<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
<Sequence><Navigate goal="kitchen_entrance"/><Fallback><WaitForDetection class="backpack" timeout="5"/><Navigate goal="nrg_entrance"/></Fallback></Sequence>
  </BehaviorTree>
</root>
